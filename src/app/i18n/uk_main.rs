//! Ukrainian translations of the frame (tabs, status bar, files, links) and the guided
//! tour: see `super` for how the tables are used.

/// (English, Ukrainian) pairs.
pub static UK: &[(&str, &str)] = &[
    // Tabs and top bar.
    ("Tracks", "Траєкторії"),
    ("Truth, measurements and estimates over time", "Істина, вимірювання та оцінки в часі"),
    ("Error components", "Складові похибок"),
    ("SVME, noise and total errors over tracking time", "Похибки від ПВПЗ, від шуму та сумарні за час супроводу"),
    ("Sweep", "Простір параметрів"),
    (
        "A metric at the end of tracking over two parameters: heatmap and contours",
        "Показник наприкінці супроводу на сітці двох параметрів: теплова карта та ізолінії",
    ),
    ("Radar plan", "План РЛС"),
    (
        "Range and azimuth channels of a radar: tracks and error ellipses in the plane",
        "Канали дальності та азимута РЛС: траєкторії та еліпси похибок на площині",
    ),
    ("Paper", "Стаття"),
    (
        "The paper's equations as printed and as corrected, its Fig. 3 and conclusion computed live",
        "Рівняння статті — надруковані й виправлені, рис. 3 і висновки, обчислені наживо",
    ),
    ("⟲ Reset view", "⟲ Скинути масштаб"),
    (
        "Fit every plot to its data (or double-click a plot)",
        "Вписати кожен графік у його дані (або подвійне клацання на графіку)",
    ),
    ("Guided tour", "Екскурсія"),
    (
        "Seven steps through the paper's points, each setting up a scenario",
        "Сім кроків через основні положення статті; кожен налаштовує свій сценарій",
    ),
    ("Interface language", "Мова інтерфейсу"),
    ("Copy link", "Копіювати посилання"),
    ("A link that opens exactly this scenario", "Посилання, що відкриває саме цей сценарій"),
    ("Link copied", "Посилання скопійовано"),
    ("error = estimate − truth", "похибка = оцінка − істина"),
    (
        "Sign convention of every error, curve and CSV column; u is the unit of the coordinate (m, mrad, …)",
        "Знак кожної похибки, кривої та стовпця CSV; u — одиниця координати (м, мрад, …)",
    ),
    // Status bar.
    ("computed in {compute} ms · frame {frame} ms", "обчислено за {compute} мс · кадр {frame} мс"),
    ("{n} samples at {rate} Hz", "{n} відліків при {rate} Гц"),
    ("Monte Carlo:", "Монте-Карло:"),
    ("Cancel", "Скасувати"),
    ("Monte Carlo cancelled", "Монте-Карло скасовано"),
    ("Monte Carlo: {n} runs", "Монте-Карло: {n} реалізацій"),
    (
        "Saved settings could not be loaded ({e}); defaults restored",
        "Збережені налаштування не завантажено ({e}); відновлено типові",
    ),
    (
        "Loaded from the sweep: {x} = {x_value}, {y} = {y_value}",
        "Узято з простору параметрів: {x} = {x_value}, {y} = {y_value}",
    ),
    (
        "Opened a radar channel as the scenario (its unit u: m or mrad)",
        "Канал РЛС відкрито як сценарій (його одиниця u: м або мрад)",
    ),
    // Files.
    ("Files", "Файли"),
    ("Export folder", "Тека експорту"),
    ("Export curves CSV", "Експорт кривих у CSV"),
    ("One file per estimator, the CLI's columns", "Окремий файл для кожного алгоритму, стовпці як у CLI"),
    ("Wrote {n} CSV files to {dir}", "Записано файлів CSV: {n} у {dir}"),
    ("Export failed: {e}", "Експорт не вдався: {e}"),
    ("Save PNG", "Зберегти PNG"),
    ("A picture of the window", "Зображення вікна"),
    ("Saved {path}", "Збережено {path}"),
    ("PNG failed: {e}", "PNG не збережено: {e}"),
    ("Scenario file", "Файл сценарію"),
    ("Save scenario", "Зберегти сценарій"),
    ("Save failed: {e}", "Не збережено: {e}"),
    ("Open scenario", "Відкрити сценарій"),
    ("Or drop a JSON file on the window", "Або перетягніть файл JSON у вікно"),
    ("Files are available in the desktop app.", "Файли доступні в настільній версії."),
    ("Opened {path}", "Відкрито {path}"),
    ("Not loaded: {e}", "Не завантажено: {e}"),
    // Links.
    ("{key} = '{v}' is not a finite number", "{key} = '{v}' не є скінченним числом"),
    ("{key} = '{v}' is not a whole number ≥ 0", "{key} = '{v}' не є цілим числом ≥ 0"),
    (
        "shape = '{value}': one of sine, linear, constant, gauss-markov",
        "shape = '{value}': одне з sine, linear, constant, gauss-markov",
    ),
    ("cal = '{value}': rate,noise (Hz,u)", "cal = '{value}': темп,шум (Гц,u)"),
    ("runs = {runs}: must be between 0 and 10,000", "runs = {runs}: має бути від 0 до 10 000"),
    (
        "est: unknown estimator '{name}' (ls, recursive, memory, kalman, augmented, consider)",
        "est: невідомий алгоритм '{name}' (ls, recursive, memory, kalman, augmented, consider)",
    ),
    ("lang = '{value}': en or uk", "lang = '{value}': en або uk"),
    ("unknown key '{key}'", "невідомий ключ '{key}'"),
    ("SVME Lab — {shape}, Tn {tn} s, σ_am {sam}, {rate} Hz", "SVME Lab — {shape}, Tn {tn} с, σ_ам {sam}, {rate} Гц"),
    ("Link not loaded ({e}): defaults shown", "Посилання не завантажено ({e}): показано типові налаштування"),
    // The tour's window.
    ("Look at:", "Дивіться:"),
    ("◀ Back", "◀ Назад"),
    ("step {i} of {n}", "крок {i} з {n}"),
    ("Next ▶", "Далі ▶"),
    ("Finish", "Завершити"),
    ("Set up again", "Налаштувати знову"),
    ("Restore this step's scenario", "Відновити сценарій цього кроку"),
    // The tour's steps.
    ("1. A linear drift cannot be seen", "1. Лінійний дрейф не видно"),
    (
        "The SVME here is a linear drift ΔUmax·(1 − 2t/Tn): itself a straight line. Truth plus drift is just another straight trajectory, so every line tracker (fixed sample, memory-limited, Kalman) follows it, whatever its gains.",
        "Тут ПВПЗ — лінійний дрейф ΔUmax·(1 − 2t/Tn), тобто сама пряма. Істина плюс дрейф — просто інша прямолінійна траєкторія, тож кожен фільтр прямої (фіксована вибірка, з обмеженою пам'яттю, Калмана) іде за нею за будь-яких коефіцієнтів.",
    ),
    (
        "The errors of the highlighted run: the estimate error sits on the drift itself (the dashed SVME curve), and more samples never remove it.",
        "Похибки показаної реалізації: похибка оцінки лежить на самому дрейфі (штрихова крива ПВПЗ), і жодна кількість відліків її не усуває.",
    ),
    ("2. Fixed sample and recursive smoothing", "2. Фіксована вибірка і рекурентне згладжування"),
    (
        "A sinusoidal SVME over one Tn. The growing-memory recursive filter is the fixed-sample least-squares fit computed sample by sample: its curves lie on the fixed-sample ones. The memory-limited filter freezes its gains after n_max samples and forgets the start of the track.",
        "Синусоїдальна ПВПЗ на одному Tn. Рекурентний фільтр зі зростаючою пам'яттю — це МНК за фіксованою вибіркою, обчислений відлік за відліком: його криві лежать на кривих фіксованої вибірки. Фільтр з обмеженою пам'яттю заморожує коефіцієнти після n_max відліків і забуває початок траєкторії.",
    ),
    (
        "Current position error: blue and orange coincide; green departs after n_max = 100 samples (10 s), its noise part stops falling.",
        "Похибка поточної координати: синя й помаранчева збігаються; зелена відходить після n_max = 100 відліків (10 с), її шумова складова перестає спадати.",
    ),
    ("3. Sample rate, part 1: 1 Hz", "3. Темп зондування, частина 1: 1 Гц"),
    (
        "The fixed sample at 1 Hz with white noise σn = 1 u. Note the two parts of the velocity error at the end of tracking: dashed is the SVME part, dotted the noise part.",
        "Фіксована вибірка при 1 Гц з білим шумом σn = 1 u. Зверніть увагу на дві складові похибки швидкості наприкінці супроводу: штрихова — складова ПВПЗ, пунктирна — шумова.",
    ),
    (
        "Velocity error: read the dashed and the dotted curve at t = 60 s, then go to the next step (100 Hz).",
        "Похибка швидкості: прочитайте штрихову й пунктирну криві при t = 60 с, потім перейдіть до наступного кроку (100 Гц).",
    ),
    ("4. Sample rate, part 2: 100 Hz", "4. Темп зондування, частина 2: 100 Гц"),
    (
        "The same at 100 Hz. The SVME part is the fit of one smooth curve: more samples of the same curve give almost the same line, so it barely moves. The noise part is averaged down: 100 times the samples, 10 times (√100) less error.",
        "Те саме при 100 Гц. Складова ПВПЗ — це підгонка однієї гладкої кривої: більше відліків тієї самої кривої дають майже ту саму пряму, тож вона майже не змінюється. Шумова складова усереднюється: у 100 разів більше відліків — у 10 (√100) разів менша похибка.",
    ),
    (
        "Velocity error: the dashed curve is where it was at 1 Hz, the dotted one is ten times lower. Past a modest rate only the SVME matters.",
        "Похибка швидкості: штрихова крива там само, де була при 1 Гц, пунктирна — вдесятеро нижча. Понад помірний темп важить лише ПВПЗ.",
    ),
    ("5. Processing the SVME in the filter", "5. Обробка ПВПЗ у фільтрі"),
    (
        "The paper's proposal: estimate the SVME along with the trajectory. The bias-augmented Kalman filter carries the SVME amplitude as a third state, helped by calibration measurements of a reference target. The plain recursive filter treats the SVME as part of the track.",
        "Пропозиція статті: оцінювати ПВПЗ разом із траєкторією. Фільтр Калмана з оцінюванням ПВПЗ має амплітуду ПВПЗ третьою змінною стану, а допомагають йому калібрувальні вимірювання еталонної цілі. Звичайний рекурентний фільтр вважає ПВПЗ частиною траєкторії.",
    ),
    (
        "Current position error: purple (augmented) falls well below orange (recursive) once the track covers a good part of Tn.",
        "Похибка поточної координати: фіолетова (з оцінюванням ПВПЗ) опускається значно нижче помаранчевої (рекурентний), щойно супровід охоплює помітну частину Tn.",
    ),
    ("6. The plain filter is over-confident", "6. Звичайний фільтр надто впевнений"),
    (
        "NEES compares each run's error with the estimator's own covariance; a consistent estimator of (U, U̇) has mean NEES 2, inside the grey χ² band. The plain recursive filter's covariance knows only the white noise, not the SVME. The augmented and the consider (Schmidt) filters account for it.",
        "NEES порівнює похибку кожної реалізації з власною кореляційною матрицею алгоритму; в узгодженої оцінки (U, U̇) середній NEES дорівнює 2 і лежить у сірій смузі χ². Матриця звичайного рекурентного фільтра знає лише білий шум, а не ПВПЗ. Фільтр з оцінюванням ПВПЗ і фільтр Шмідта (consider) її враховують.",
    ),
    (
        "Mean NEES (log scale): orange climbs far above the band, purple and brown stay in it.",
        "Середній NEES (логарифмічна шкала): помаранчева крива здіймається високо над смугою, фіолетова й коричнева лишаються в ній.",
    ),
    ("7. The paper's Fig. 3 and its conclusion", "7. Рис. 3 статті та її висновки"),
    (
        "Fig. 3 for Tn = 50 s: the rate error, the current-coordinate error and the mixed moment of the fixed sample. The table below it checks the conclusion's numbers on these curves: 1.2·ΔUmax holds; 0.13 holds only read per second and for Tn ≥ 48.3 s.",
        "Рис. 3 для Tn = 50 с: похибка швидкості, похибка поточної координати і змішаний момент для фіксованої вибірки. Таблиця під ним перевіряє числа висновків на цих кривих: 1.2·ΔUmax виконується; 0.13 — лише якщо читати «за секунду» і для Tn ≥ 48.3 с.",
    ),
    (
        "Fig. 3 and the table under it; then try another Tn in the side panel and watch the verdicts change.",
        "Рис. 3 і таблиця під ним; потім змініть Tn на бічній панелі й подивіться, як змінюються висновки.",
    ),
];
