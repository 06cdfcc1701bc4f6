//! Ukrainian translations of the layouts: the theme, the presentation mode, the narrow
//! (phone) layout with its drawer and plot selector, embeds: see `super`.

/// (English, Ukrainian) pairs.
pub static UK: &[(&str, &str)] = &[
    // Theme.
    ("◐ System theme", "◐ Тема системи"),
    ("☀ Light theme", "☀ Світла тема"),
    ("☾ Dark theme", "☾ Темна тема"),
    (
        "Light for a lit room or print, dark for a dim one, or as the system says",
        "Світла — для освітленої зали чи друку, темна — для затемненої, або як у системі",
    ),
    // Presentation.
    ("▣ Present", "▣ Показ"),
    (
        "One plot fills the window, large text for the back row (F5 or P; Esc leaves)",
        "Один графік на все вікно, великий текст для задніх рядів (F5 або P; Esc — вихід)",
    ),
    ("Controls", "Керування"),
    ("Previous / next step of the tour (or preset): ← →", "Попередній / наступний крок екскурсії (або набір): ← →"),
    ("Larger text and lines", "Більші текст і лінії"),
    ("Smaller text and lines", "Менші текст і лінії"),
    ("Leave the presentation (Esc)", "Вийти з показу (Esc)"),
    // Narrow layout.
    ("☰ Controls", "☰ Керування"),
    ("View", "Вигляд"),
    ("Values at the cursor", "Значення на момент курсора"),
    ("Radar settings and the spreads at the cursor", "Параметри РЛС і розсіювання на момент курсора"),
    ("Sweep settings", "Параметри розгортки"),
    ("What Fig. 3 shows", "Що показує рис. 3"),
    ("× Close the controls", "× Закрити керування"),
    // The plots shown one at a time.
    ("Errors of this run", "Похибки цієї реалізації"),
    ("Position now", "Поточна координата"),
    ("Velocity", "Швидкість"),
    ("Position at epoch 0", "Координата на момент 0"),
    ("Cross term", "Змішаний момент"),
    ("NEES", "NEES"),
    ("Map", "Карта"),
    ("Overview (km)", "Огляд (км)"),
    ("Zoom (m)", "Збільшення (м)"),
    ("Fig. 3", "Рис. 3"),
    // Embeds.
    ("open in SVME Lab ↗", "відкрити в SVME Lab ↗"),
    ("SVME Lab", "SVME Lab"),
    ("{name}:", "{name}:"),
    ("total 1σ, 2σ", "сумарна 1σ, 2σ"),
    ("SVME 1σ, 2σ", "ПВПЗ 1σ, 2σ"),
    ("noise 1σ, 2σ", "шум 1σ, 2σ"),
    ("±1σ, ±2σ of the exact total covariance", "±1σ, ±2σ точної сумарної коваріації"),
    // The phone's menus.
    ("Curves ▾", "Криві ▾"),
    (
        "Which parts are drawn (SVME, noise, total, the paper's curve) and the normalised units",
        "Які складові показано (ПВПЗ, шум, сумарна, крива статті) і нормовані одиниці",
    ),
    (
        "Reset view, guided tour, presentation, link, theme, language",
        "Скинути вигляд, екскурсія, показ, посилання, тема, мова",
    ),
];
