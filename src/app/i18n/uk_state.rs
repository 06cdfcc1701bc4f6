//! Ukrainian translations of the parameter controls (typed fields, refusals), the
//! status-bar messages and the plots' states (updating, cancelled): see `super`.

/// (English, Ukrainian) pairs.
pub static UK: &[(&str, &str)] = &[
    // Parameter controls.
    (
        "SVME correlation interval Tn (the paper takes it equal to the tracking interval)",
        "Інтервал кореляції ПВПЗ Tn (у статті він дорівнює інтервалу супроводу)",
    ),
    (
        "RMS of the SVME amplitude ΔUmax (u: the unit of the coordinate, e.g. m)",
        "СКВ амплітуди ПВПЗ ΔUmax (u — одиниця координати, напр. м)",
    ),
    ("Measurement (revisit) rate", "Темп зондування (оновлення вимірювань)"),
    ("RMS of the fast white measurement noise", "СКВ швидкого білого шуму вимірювань"),
    ("Time of the last sample", "Час останнього вимірювання"),
    ("True coordinate at t = 0", "Істинна координата на момент t = 0"),
    ("True rate of the coordinate", "Істинна швидкість зміни координати"),
    (
        "Memory-limited filter: gains freeze after this many samples",
        "Фільтр з обмеженою пам'яттю: коефіцієнти підсилення фіксуються після стількох вимірювань",
    ),
    (
        "White-acceleration density of the Kalman, augmented and consider filters",
        "Спектральна щільність білого шуму прискорення у фільтрі Калмана, фільтрі з оцінюванням ПВПЗ і фільтрі Шмідта",
    ),
    ("Calibration measurement rate", "Темп калібрувальних вимірювань"),
    ("RMS noise of a calibration measurement", "СКВ шуму калібрувального вимірювання"),
    (
        "Simulated tracks for the statistics (large runs go to the background)",
        "Змодельовані траєкторії для статистики (великі обсяги обчислюються у фоні)",
    ),
    (
        "{hint}\nValid: {range}. Type any value in the field; drag with Shift for fine steps.",
        "{hint}\nДопустимо: {range}. Будь-яке значення можна ввести в поле; з Shift повзунок рухається точніше.",
    ),
    ("{label}: type a value ({range})", "{label}: введіть значення ({range})"),
    ("{label} = '{value}': {range}", "{label} = '{value}': {range}"),
    ("must be a whole number between 0 and 10,000", "має бути цілим числом від 0 до 10 000"),
    ("must be a whole number between 0 and 1,000,000", "має бути цілим числом від 0 до 1 000 000"),
    // Components named in the hover readouts.
    ("total", "сумарна"),
    ("noise part", "складова шуму"),
    ("Monte Carlo RMS", "СКВ за Монте-Карло"),
    // Stale and cancelled Monte Carlo.
    (
        "Monte Carlo: faded points and NEES are of earlier settings (see the status bar)",
        "Монте-Карло: бліді точки та NEES — для попередніх налаштувань (див. рядок стану)",
    ),
    ("earlier settings", "попередніх налаштувань"),
    (
        "Monte Carlo cancelled: the faded points are of before the change of {what}",
        "Монте-Карло скасовано: бліді точки — до зміни параметрів: {what}",
    ),
    (
        "Updating…: the curves shown are of before the change of {what}",
        "Оновлення…: показані криві — до зміни параметрів: {what}",
    ),
    (
        "Monte Carlo updating…: the faded points are of before the change of {what}",
        "Монте-Карло оновлюється…: бліді точки — до зміни параметрів: {what}",
    ),
    ("Tn", "Tn"),
    ("σ_am", "σ_ам"),
    ("rate", "темп"),
    ("σ_n", "σ_n"),
    ("tracking time", "час супроводу"),
    ("n_max", "n_max"),
    ("q", "q"),
    ("calibration", "калібрування"),
    ("seed", "зерно"),
    ("{text}", "{text}"),
    (
        "Eight steps through the paper's points, each setting up a scenario",
        "Вісім кроків через положення статті, кожен налаштовує сценарій",
    ),
    (
        "The scenario and every view's settings (estimators, Monte Carlo, radar plan, sweep), as the CLI's --scenario and the Python package read it",
        "Сценарій і налаштування всіх виглядів (алгоритми, Монте-Карло, план РЛС, простір параметрів) — так, як їх читають --scenario у CLI і пакет Python",
    ),
    ("rounding decides this part", "цю частину визначає округлення"),
    (
        "⚠ rounding decides the shaded part of the {name} curve (σ_am/σ_n = {ratio}): a change of 1e-11 in an input moves it visibly",
        "⚠ заштриховану частину кривої «{name}» визначає округлення (σ_ам/σ_n = {ratio}): зміна вхідних даних на 1e-11 помітно її зсуває",
    ),
    ("Why? (Paper view)", "Чому? (вигляд «Стаття»)"),
    ("When rounding decides a curve", "Коли криву визначає округлення"),
    (
        "Why the consider filter's curve is decided by rounding when σ_am ≫ σ_n, with two scenarios to compare",
        "Чому криву фільтра Шмідта визначає округлення, коли σ_ам ≫ σ_n, — з двома сценаріями для порівняння",
    ),
    ("Show σ_am/σ_n = {ratio} in Error components", "Показати σ_ам/σ_n = {ratio} у «Складових похибок»"),
    (
        "The shaded stretches of a curve are where its conditioning monitor finds it decided by rounding; docs/conditioning.md derives the monitor.",
        "Заштриховані ділянки кривої — там, де монітор обумовленості знаходить, що її визначає округлення; виведення монітора — у docs/conditioning.md.",
    ),
    ("8. When rounding decides the curve", "8. Коли криву визначає округлення"),
    (
        "The consider (Schmidt) filter at σ_am/σ_n = 300: it knows the SVME is there but does not estimate it, and its gains grow until the recursion amplifies any rounding. The shaded stretch is where a change of 1e-11 in an input moves its curve visibly: no precision makes that part meaningful. The plain Kalman filter beside it, which ignores the SVME, stays well-conditioned: only its error is large.",
        "Фільтр Шмідта (consider) за σ_ам/σ_n = 300: він знає про ПВПЗ, але не оцінює її, і його коефіцієнти підсилення зростають, доки рекурсія не підсилює будь-яке округлення. Заштрихована ділянка — там, де зміна вхідних даних на 1e-11 помітно зсуває криву: жодна точність не робить цю частину змістовною. Звичайний фільтр Калмана поруч, який ігнорує ПВПЗ, лишається добре обумовленим: велика лише його похибка.",
    ),
    (
        "Current position error: the shaded stretch of the brown curve and the warning above the plots; the Paper view's note has the same scenario at σ_am/σ_n = 3, where nothing is shaded.",
        "Поточна похибка координати: заштрихована ділянка коричневої кривої та попередження над графіками; у примітці вигляду «Стаття» — той самий сценарій за σ_ам/σ_n = 3, де нічого не заштриховано.",
    ),
    (
        "must be 0 or between 1e-100 and 1e9 u (smaller σ² underflow double precision)",
        "має бути 0 або від 1e-100 до 1e9 u (менші σ² виходять за межі подвійної точності)",
    ),
    (
        "must be ≤ 1e12 × sigma_n (≤ 1e12 when sigma_n = 0): beyond that the filters' square-root covariances exceed double precision",
        "має бути ≤ 1e12 × sigma_n (≤ 1e12, якщо sigma_n = 0): за цією межею квадратно-кореневі коваріації фільтрів виходять за межі подвійної точності",
    ),
    ("must be between 0 and 1e12 u²/s³ and ≤ 1e100 × sigma_n²", "має бути від 0 до 1e12 u²/с³ і ≤ 1e100 × sigma_n²"),
    (
        "must be between 1e-100 and 1e9 u, ≥ sigma_am / 1e12 and ≤ 1e100 × sigma_n",
        "має бути від 1e-100 до 1e9 u, ≥ sigma_am / 1e12 і ≤ 1e100 × sigma_n",
    ),
    ("{a} = {b} (rings)", "{a} = {b} (кільця)"),
    (
        "Click to hide or show this estimator's curves in every plot",
        "Клацніть, щоб сховати або показати криві цього алгоритму на всіх графіках",
    ),
    ("Monte Carlo RMS with its 95 % band", "СКВ за Монте-Карло з 95 % смугою"),
    ("the paper's continuous formula (SVME part)", "неперервна формула статті (складова ПВПЗ)"),
    (
        "The saved settings could not be read; defaults restored",
        "Збережені налаштування не вдалося прочитати; відновлено типові",
    ),
    (
        "calibration.rate_hz × t_max_s must be at most 100,000 measurements in the live views (the CLI computes more)",
        "calibration.rate_hz × t_max_s має бути не більше 100 000 вимірювань у живих виглядах (CLI обчислює більше)",
    ),
    ("must be ≥ 0 s", "має бути ≥ 0 с"),
    ("must be > 0 s and ≤ the radar's tracking time", "має бути > 0 с і ≤ часу супроводу РЛС"),
    ("must be a whole number between 0 and 5,000", "має бути цілим числом від 0 до 5 000"),
    ("must be a valid sweep (axes, points)", "має бути допустимий розрахунок (осі, точки)"),
    (
        "The radar plan view uses its own settings (above its plots); these apply to the other views.",
        "Вигляд «План РЛС» має власні налаштування (над графіками); ці стосуються інших виглядів.",
    ),
    ("updating…: the map shown is of the previous sweep", "оновлюється…: на карті — попередній розрахунок"),
    (
        "Preview: {cx} × {cy} grid points while you drag; the full {nx} × {ny} follows when you let go",
        "Попередній перегляд: {cx} × {cy} точок сітки під час перетягування; повна сітка {nx} × {ny} — коли відпустите",
    ),
    (
        "Sweep cancelled: the map shown is of the previous sweep settings",
        "Розрахунок скасовано: на карті — результат попередніх налаштувань",
    ),
    ("The preset switched to the {view} view", "Набір перемкнув вигляд на «{view}»"),
];
