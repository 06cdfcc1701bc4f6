//! Ukrainian translations: see `super` for how the tables are used.
//!
//! The side panel (controls, presets), the tracks and error-components views, the
//! estimator and SVME-model names they show, and the status-bar notices of the results.

/// (English, Ukrainian) pairs.
pub static UK: &[(&str, &str)] = &[
    // controls.rs
    ("Scenario", "Сценарій"),
    ("Presets:", "Шаблони:"),
    ("Reset to defaults", "Усе за замовчуванням"),
    ("Every parameter back to its default", "Повернути всім параметрам значення за замовчуванням"),
    ("SVME model", "Модель ПВПЗ"),
    (
        "Shape of the slowly varying error ΔU(t) = ΔUmax·s(t), or a random Gauss–Markov process",
        "Форма похибки, що повільно змінюється, ΔU(t) = ΔUmax·s(t), або випадковий гаус-марковський процес",
    ),
    ("Tn (s)", "Tn (с)"),
    (
        "SVME correlation interval Tn, 1 s to 10 h (the paper takes it equal to the tracking interval)",
        "Інтервал кореляції ПВПЗ Tn, від 1 с до 10 год (у статті його взято рівним інтервалу супроводу)",
    ),
    ("σ_am (u)", "σ_ам (u)"),
    (
        "RMS of the SVME amplitude ΔUmax, 0 to 100 u (u: the unit of the coordinate, e.g. m)",
        "СКВ амплітуди ПВПЗ ΔUmax, від 0 до 100 u (u — одиниця координати, наприклад м)",
    ),
    ("Sample rate (Hz)", "Темп зондування (Гц)"),
    ("Measurement (revisit) rate, 0.1 Hz to 1 kHz", "Темп зондування (оновлення вимірювань), від 0.1 Гц до 1 кГц"),
    ("White noise σ_n (u)", "Білий шум σ_n (u)"),
    ("RMS of the fast white measurement noise, 0 to 100 u", "СКВ швидкого білого шуму вимірювань, від 0 до 100 u"),
    ("Tracking time (s)", "Час супроводу (с)"),
    ("Time of the last sample, 0.1 s to 10 h", "Час останнього вимірювання, від 0.1 с до 10 год"),
    ("= Tn", "= Tn"),
    (
        "Track over one correlation interval, as in the paper",
        "Супровід протягом одного інтервалу кореляції, як у статті",
    ),
    ("True start U0 (u)", "Істинна початкова координата U0 (u)"),
    ("True coordinate at t = 0, −1e6 … 1e6 u", "Істинна координата на момент t = 0, −1e6 … 1e6 u"),
    ("True rate U̇ (u/s)", "Істинна швидкість U̇ (u/с)"),
    ("True rate of the coordinate, −1e4 … 1e4 u/s", "Істинна швидкість зміни координати, −1e4 … 1e4 u/с"),
    ("Estimators", "Алгоритми оцінювання"),
    ("Memory n_max (samples)", "Пам'ять n_max (вимірювань)"),
    (
        "Memory-limited filter: gains freeze after this many samples, 2 … 10 000",
        "Фільтр з обмеженою пам'яттю: коефіцієнти підсилення фіксуються після стількох вимірювань, 2 … 10 000",
    ),
    ("Process noise q (u²/s³)", "Шум процесу q (u²/с³)"),
    (
        "White-acceleration density of the Kalman, augmented and consider filters, 0 … 100 u²/s³",
        "Спектральна щільність білого шуму прискорення у фільтрі Калмана, фільтрі з оцінюванням ПВПЗ і фільтрі Шмідта, 0 … 100 u²/с³",
    ),
    ("Calibration measurements", "Калібрувальні вимірювання"),
    (
        "A reference target of known position, measured at its own rate: it sees the SVME alone",
        "Еталонна ціль із відомим положенням, яку вимірюють із власним темпом: її вимірювання містять лише ПВПЗ (і шум)",
    ),
    ("Calibration rate (Hz)", "Темп калібрування (Гц)"),
    ("0.001 … 10 Hz", "0.001 … 10 Гц"),
    ("Calibration noise (u)", "Шум калібрування (u)"),
    ("RMS noise of a calibration measurement, 0.001 … 10 u", "СКВ шуму калібрувального вимірювання, 0.001 … 10 u"),
    ("Monte Carlo", "Монте-Карло"),
    ("Runs", "Реалізації"),
    (
        "Simulated tracks for the statistics, 0 … 10 000 (large runs go to the background)",
        "Змодельовані траєкторії для статистики, 0 … 10 000 (великі обсяги обчислюються у фоні)",
    ),
    ("Seed", "Зерно генератора"),
    ("Seed of the random stream", "Зерно генератора випадкових чисел"),
    ("Re-roll", "Нове зерно"),
    ("A new seed", "Вибрати нове зерно генератора"),
    ("Highlighted run", "Показана реалізація"),
    ("Which simulated track the tracks view shows", "Яку змодельовану траєкторію показано на вкладці траєкторій"),
    // controls::model_label
    ("Sinusoidal (eq. 2)", "Синусоїдальна (формула 2)"),
    ("Linear drift (eq. 1)", "Лінійний дрейф (формула 1)"),
    ("Constant offset", "Стале зміщення"),
    ("Gauss–Markov process", "Гаус-марковський процес"),
    // EstimatorKind::label (core/src/estimate/mod.rs)
    ("Fixed sample (LS)", "Фіксована вибірка (МНК)"),
    ("Recursive, growing memory", "Рекурентне згладжування, зростаюча пам'ять"),
    ("Recursive, memory-limited", "Рекурентне згладжування з обмеженою пам'яттю"),
    ("Kalman, process noise q", "Фільтр Калмана, шум процесу q"),
    ("Bias-augmented Kalman", "Фільтр Калмана з оцінюванням ПВПЗ"),
    ("Consider (Schmidt) filter", "Фільтр Шмідта (consider)"),
    // controls::estimator_hint
    (
        "Least-squares line over all samples in [0, t] (the paper's fixed sample)",
        "Пряма за методом найменших квадратів за всіма вимірюваннями на [0, t] (фіксована вибірка зі статті)",
    ),
    (
        "Growing-memory α-β filter: Kalman with no process noise; equals the fixed sample",
        "α-β-фільтр зі зростаючою пам'яттю: фільтр Калмана без шуму процесу; збігається з фіксованою вибіркою",
    ),
    (
        "The growing-memory filter with its gains frozen after n_max samples",
        "Фільтр зі зростаючою пам'яттю, коефіцієнти підсилення якого фіксуються після n_max вимірювань",
    ),
    (
        "Kalman filter with white-acceleration process noise q",
        "Фільтр Калмана з шумом процесу q (білий шум прискорення)",
    ),
    (
        "Kalman filter that estimates the SVME amplitude too: the SVME processed in the filter",
        "Фільтр Калмана, що оцінює також амплітуду ПВПЗ (розширений вектор стану): обробка ПВПЗ у самому фільтрі",
    ),
    (
        "Schmidt (consider) filter: carries the SVME in its covariance without estimating it",
        "Фільтр Шмідта (consider): враховує ПВПЗ у коваріаційній матриці, не оцінюючи її",
    ),
    // presets.rs
    ("Paper, Fig. 3", "Стаття, рис. 3"),
    (
        "Sinusoidal SVME, Tn = 60 s, no white noise: the normalised fixed-sample errors of Fig. 3.",
        "Синусоїдальна ПВПЗ, Tn = 60 с, без білого шуму: нормовані похибки фіксованої вибірки, як на рис. 3.",
    ),
    ("Linear drift: the filter cannot see it", "Лінійний дрейф: фільтр його не бачить"),
    (
        "A linear SVME is itself a straight line: every line tracker returns it exactly, whatever its gains.",
        "Лінійна ПВПЗ сама є прямою: будь-який фільтр прямолінійної траєкторії відтворює її точно, хоч би які були його коефіцієнти підсилення.",
    ),
    ("Bias-augmented filter", "Фільтр з оцінюванням ПВПЗ"),
    (
        "The SVME processed inside the filter, with calibration measurements of a reference target.",
        "ПВПЗ обробляються в самому фільтрі, з калібрувальними вимірюваннями еталонної цілі.",
    ),
    ("Fast radar", "Високий темп зондування"),
    (
        "1 kHz instead of 10 Hz: the noise part falls as 1/√rate, the SVME part hardly moves.",
        "1 кГц замість 10 Гц: шумова складова спадає як 1/√темп, складова ПВПЗ майже не змінюється.",
    ),
    // style::short
    ("fixed sample", "фіксована вибірка"),
    ("recursive", "рекурентне"),
    ("memory-limited", "з обмеженою пам'яттю"),
    ("Kalman q", "Калман q"),
    ("augmented", "з оцінюванням ПВПЗ"),
    ("consider", "Шмідт"),
    // tracks_view.rs
    ("■ Pause", "■ Пауза"),
    ("▶ Play", "▶ Відтворити"),
    (
        "Watch the filters track, sample by sample (whole track in 12 s)",
        "Показати, як фільтри супроводжують ціль, вимірювання за вимірюванням (уся траєкторія за 12 с)",
    ),
    ("Time cursor (s)", "Курсор часу (с)"),
    ("Drag to move through the track", "Перетягніть, щоб рухатися вздовж траєкторії"),
    ("time t (s)", "час t (с)"),
    ("coordinate U (u)", "координата U (u)"),
    ("other Monte Carlo runs", "інші реалізації Монте-Карло"),
    ("measurements z", "вимірювання z"),
    ("truth U(t)", "істина U(t)"),
    ("truth + SVME", "істина + ПВПЗ"),
    (
        "Position error of this run (estimate − truth), with ±1σ and ±2σ bands of the exact total covariance",
        "Похибка координати в цій реалізації (оцінка − істина) зі смугами ±1σ і ±2σ за точною сумарною коваріацією",
    ),
    (
        "The fixed-sample line is fitted over [0, t cursor]; the recursive estimates are drawn up to the cursor. Click an estimator above the plots to hide it.",
        "Пряму фіксованої вибірки побудовано на [0, t курсора]; рекурентні оцінки показано до курсора. Клацніть алгоритм над графіками, щоб його сховати.",
    ),
    ("position error (u)", "похибка координати (u)"),
    ("SVME ΔU(t)", "ПВПЗ ΔU(t)"),
    ("at t = {t} s", "на момент t = {t} с"),
    ("Û (u)", "Û (u)"),
    ("error (u)", "похибка (u)"),
    ("±1σ exact (u)", "±1σ точне (u)"),
    ("U̇̂ (u/s)", "U̇̂ (u/с)"),
    ("error (u/s)", "похибка (u/с)"),
    ("truth", "істина"),
    ("{name}\nt = {t} s\n{y} u", "{name}\nt = {t} с\n{y} u"),
    // errors_view.rs
    ("Position error at epoch 0, RMS", "Похибка координати на момент t = 0, СКВ"),
    ("Position error now, RMS", "Похибка поточної координати, СКВ"),
    ("Velocity error, RMS", "Похибка швидкості, СКВ"),
    ("Cross term ψ0₁₂ (position at 0 × velocity)", "Змішаний момент ψ0₁₂ (координата на момент 0 × швидкість)"),
    (
        "Position error at epoch 0 (SVME: ΔU0/ΔUmax; noise, total: RMS/σ_am)",
        "Похибка координати на момент t = 0 (ПВПЗ: ΔU0/ΔUmax; шумова, сумарна: СКВ/σ_ам)",
    ),
    ("Current position error (Fig. 3 curve 2: ΔÛn/ΔUmax)", "Похибка поточної координати (рис. 3, крива 2: ΔÛn/ΔUmax)"),
    ("Velocity error (Fig. 3 curve 1: ΔU̇0·Tn/ΔUmax)", "Похибка швидкості (рис. 3, крива 1: ΔU̇0·Tn/ΔUmax)"),
    ("Mixed moment (Fig. 3 curve 3: 10·ψ0₁₂·Tn/σ_am²)", "Змішаний момент (рис. 3, крива 3: 10·ψ0₁₂·Tn/σ_ам²)"),
    ("u", "u"),
    ("u/s", "u/с"),
    ("u²/s", "u²/с"),
    ("per unit", "відн. од."),
    ("SVME part", "Складова ПВПЗ"),
    (
        "Dashed: the error caused by the slowly varying error",
        "Штрихова: похибка, спричинена похибками вимірювань, що повільно змінюються",
    ),
    ("Noise part", "Шумова складова"),
    ("Dotted: the error caused by the white noise", "Пунктирна: похибка, спричинена білим шумом"),
    ("Total", "Сумарна"),
    ("Solid: SVME and noise together", "Суцільна: ПВПЗ і шум разом"),
    ("Paper (continuous)", "Стаття (неперервна)"),
    (
        "Black: the paper's continuous fixed-sample formula (corrected), SVME part",
        "Чорна: неперервна формула статті для фіксованої вибірки (виправлена), складова ПВПЗ",
    ),
    ("Normalised (Fig. 3)", "Нормовані (рис. 3)"),
    (
        "Divide by σ_am, σ_am/Tn; time as t/Tn; the SVME part signed per unit ΔUmax",
        "Ділення на σ_ам, σ_ам/Tn; час як t/Tn; складова ПВПЗ зі знаком, у частках ΔUmax",
    ),
    (
        "Solid: total · dashed: SVME part · dotted: noise part · dots and band: Monte Carlo RMS with 95 % limits · white/black: the paper's continuous formula. Click a legend entry to hide an estimator.",
        "Суцільна: сумарна · штрихова: складова ПВПЗ · пунктирна: шумова складова · точки та смуга: СКВ за Монте-Карло з 95 % межами · біла/чорна: неперервна формула статті. Клацніть елемент легенди, щоб сховати алгоритм.",
    ),
    ("t / Tn", "t / Tn"),
    ("tracking time t (s)", "час супроводу t (с)"),
    ("paper (continuous, SVME)", "стаття (неперервна, ПВПЗ)"),
    (
        "Mean NEES of [U, U̇] against each estimator's own covariance (Monte Carlo), with the 95 % χ² band of a consistent estimator",
        "Середній NEES для [U, U̇] відносно власної коваріації кожного алгоритму (Монте-Карло) зі смугою χ² 95 % для узгодженого оцінювача",
    ),
    ("mean NEES (log)", "середній NEES (лог.)"),
    ("χ² 95 % band", "смуга χ² 95 %"),
    (
        "Set Monte Carlo runs above 0 for the Monte Carlo points and NEES.",
        "Задайте більше 0 реалізацій Монте-Карло, щоб побачити точки Монте-Карло та NEES.",
    ),
    ("{name}\n{x} = {x_value}\n{y} {unit}", "{name}\n{x} = {x_value}\n{y} {unit}"),
    ("{name}\n{x} = {x_value}\nmean NEES = {nees}", "{name}\n{x} = {x_value}\nсередній NEES = {nees}"),
    // results.rs notices
    (
        "{rate} Hz × {t_max} s would be {n} samples: live views use {live_rate} Hz (CLI computes any size)",
        "За {rate} Гц × {t_max} с кількість вимірювань була б {n}: інтерактивні види використовують {live_rate} Гц (CLI обчислює задачі будь-якого розміру)",
    ),
    (
        "Monte Carlo capped: {runs} runs × {n} samples × {k} estimators exceeds {max} steps; runs reduced to {capped}",
        "Монте-Карло обмежено: реалізації × вимірювання × алгоритми = {runs} × {n} × {k} — понад {max} кроків; кількість реалізацій зменшено до {capped}",
    ),
];
