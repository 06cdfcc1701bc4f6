//! Ukrainian translations: see `super` for how the tables are used.
//!
//! The error sources in the side panel, the budget view, the error view's "by source"
//! mode, the sources of a link and the sweep's share metrics.

/// (English, Ukrainian) pairs.
pub static UK: &[(&str, &str)] = &[
    // sources_ui.rs
    ("Error sources", "Джерела похибок"),
    ("Source {i}", "Джерело {i}"),
    ("Name", "Назва"),
    ("The source's name, as in the budget and the legends", "Назва джерела, як у бюджеті та легендах"),
    ("Remove", "Вилучити"),
    ("Remove this error source", "Вилучити це джерело похибки"),
    ("+ Add error source", "+ Додати джерело похибки"),
    (
        "Another slowly varying error of the same channel, independent of the others",
        "Ще одна повільно змінна похибка того самого каналу, незалежна від інших",
    ),
    ("Sinusoidal, random phase", "Синусоїдальна, випадкова фаза"),
    ("Modelled by the augmented filter", "Моделюється фільтром з оцінюванням ПВПЗ"),
    (
        "The bias-augmented filter estimates this source (the consider filter considers it); off: both ignore it",
        "Фільтр з оцінюванням ПВПЗ оцінює це джерело (фільтр Шмідта його враховує); вимкнено: обидва його ігнорують",
    ),
    ("source “{name}”: {why}", "джерело «{name}»: {why}"),
    ("source “{name}”: name '{text}' {why}", "джерело «{name}»: назва '{text}' {why}"),
    ("must be 1 to 40 characters", "має містити від 1 до 40 символів"),
    (
        "must not contain a comma, a double quote, a colon or a control character",
        "не може містити кому, подвійні лапки, двокрапку чи керівний символ",
    ),
    ("'noise' and 'total' are the budget's own rows", "'noise' і 'total' — власні рядки бюджету"),
    ("each source needs its own name", "кожне джерело має мати власну назву"),
    ("at most 16 error sources", "не більше 16 джерел похибок"),
    // results.rs: what changed since a stale Monte Carlo
    ("error sources", "джерела похибок"),
    // controls.rs: the error-budget presets
    ("Error budgets:", "Бюджети похибок:"),
    ("Typical radar range channel", "Типовий канал дальності РЛС"),
    ("Typical azimuth channel", "Типовий канал азимута"),
    (
        "Several error sources of one radar channel at once (values and references in README)",
        "Кілька джерел похибок одного каналу РЛС разом (значення та джерела — у README)",
    ),
    (
        "Preset “{preset}”: {n} error sources, with its rate, noise and track (see the Budget view)",
        "Шаблон «{preset}»: джерел похибок — {n}, з його темпом, шумом і траєкторією (див. вкладку «Бюджет»)",
    ),
    // The budget view
    ("Budget", "Бюджет"),
    (
        "Each error source's share of the error variance: which source to fix first",
        "Частка кожного джерела в дисперсії похибки: яке джерело усувати першим",
    ),
    ("Position shares", "Частки: положення"),
    ("Velocity shares", "Частки: швидкість"),
    ("Estimators:", "Алгоритми:"),
    ("At:", "Момент:"),
    ("the end of tracking", "кінець супроводу"),
    ("the tracks view's cursor (t = {t} s)", "курсор вкладки траєкторій (t = {t} с)"),
    ("Highlighted: {name}", "Виділено: {name}"),
    ("Show its curves (Error components, by source)", "Показати його криві (складові похибки, за джерелами)"),
    ("Clear", "Зняти"),
    ("Choose at least one estimator for the budget.", "Виберіть для бюджету хоча б один алгоритм."),
    (
        "At t = {t} s: each part's share of the estimate's error variance. Independent sources add in variance, so the shares add up to 100 %.",
        "У момент t = {t} с: частка кожної складової в дисперсії похибки оцінки. Дисперсії незалежних джерел додаються, тож частки в сумі дають 100 %.",
    ),
    (
        "Updating…: the budget shown is of before the last change",
        "Оновлення…: показано бюджет, обчислений до останньої зміни",
    ),
    ("Computing the budget…", "Обчислення бюджету…"),
    ("Position error variance", "Дисперсія похибки положення"),
    ("Velocity error variance", "Дисперсія похибки швидкості"),
    ("share of the position error variance (%)", "частка дисперсії похибки положення (%)"),
    ("share of the velocity error variance (%)", "частка дисперсії похибки швидкості (%)"),
    ("white noise", "білий шум"),
    ("{row} · {estimator}: {share} %", "{row} · {estimator}: {share} %"),
    ("Source", "Джерело"),
    ("Position RMS (u)", "СКВ положення (u)"),
    ("Position share", "Частка: положення"),
    ("Velocity RMS (u/s)", "СКВ швидкості (u/с)"),
    ("Velocity share", "Частка: швидкість"),
    ("Total without it: position (u)", "Сумарна без нього: положення (u)"),
    ("Total without it: velocity (u/s)", "Сумарна без нього: швидкість (u/с)"),
    (
        "Click to highlight this source's curves in the Error components view",
        "Клацніть, щоб виділити криві цього джерела на вкладці складових похибки",
    ),
    // The error view's "by source" mode
    ("By source", "За джерелами"),
    (
        "A curve per error source (with the noise and the total) instead of the SVME part",
        "Крива для кожного джерела похибки (разом із шумом і сумарною) замість складової ПВПЗ",
    ),
    ("each source alone (its colour)", "кожне джерело окремо (своїм кольором)"),
    (
        "Error sources, each alone (click one in the Budget view to highlight it):",
        "Джерела похибок, кожне окремо (клацніть джерело на вкладці «Бюджет», щоб виділити його):",
    ),
    ("{source} · {estimator}", "{source} · {estimator}"),
    ("noise · {estimator}", "шум · {estimator}"),
    ("total · {estimator}", "сумарна · {estimator}"),
    // link_sources.rs
    ("src = '{value}': NAME:MODEL:TN:SIGMA_AM[:unmodelled]", "src = '{value}': НАЗВА:МОДЕЛЬ:TN:SIGMA_AM[:unmodelled]"),
    (
        "src “{name}”: model '{model}' is not one of linear, sine, sine-phase, constant, gauss-markov",
        "src «{name}»: модель '{model}' не є жодною з linear, sine, sine-phase, constant, gauss-markov",
    ),
    (
        "src “{name}”: '{other}' must be 'unmodelled' (or absent)",
        "src «{name}»: '{other}' має бути 'unmodelled' (або відсутнім)",
    ),
    (
        "view = '{value}': tracks, errors, sweep, plan, paper or budget",
        "view = '{value}': tracks, errors, sweep, plan, paper або budget",
    ),
    // The sweep's share metrics
    (
        "share of source “{name}” in the position error variance (fraction)",
        "частка джерела «{name}» у дисперсії похибки положення (частка одиниці)",
    ),
    (
        "share of source “{name}” in the velocity error variance (fraction)",
        "частка джерела «{name}» у дисперсії похибки швидкості (частка одиниці)",
    ),
    (
        "share of the source in the position error variance (fraction)",
        "частка джерела в дисперсії похибки положення (частка одиниці)",
    ),
    (
        "share of the source in the velocity error variance (fraction)",
        "частка джерела в дисперсії похибки швидкості (частка одиниці)",
    ),
];
