//! Ukrainian translations of "Save figure" and of the exported figures' titles: see `super`.

/// (English, Ukrainian) pairs.
pub static UK: &[(&str, &str)] = &[
    // The controls.
    ("Figure of one plot", "Рисунок одного графіка"),
    ("Plot", "Графік"),
    (
        "Vector: sharp at any size, for slides and papers",
        "Векторний: чіткий за будь-якого розміру, для слайдів і статей",
    ),
    ("Pixels, at the size below", "Растровий, розміру нижче"),
    ("Figure width (px)", "Ширина рисунка (px)"),
    ("Figure height (px)", "Висота рисунка (px)"),
    ("The figure's size; the text scales with it", "Розмір рисунка; текст масштабується разом із ним"),
    ("Save figure", "Зберегти рисунок"),
    ("Download figure", "Завантажити рисунок"),
    (
        "The plot as the screen shows it (zoom included), with its title, axis titles, units and legend, on white",
        "Графік, як його показано на екрані (з масштабом), з назвою, підписами осей, одиницями й легендою, на білому тлі",
    ),
    (
        "Curves, scenarios and window pictures are saved in the desktop app; figures download here.",
        "Криві, сценарії та знімки вікна зберігає настільна версія; рисунки завантажуються тут.",
    ),
    ("must be a whole number between 16 and 16,384 px", "має бути цілим числом від 16 до 16 384 px"),
    ("No figure: the {plot} plot has nothing to draw yet", "Рисунка немає: графік «{plot}» ще не має даних"),
    (
        "No figure: a PNG is at most {n} megapixels in the app (use SVG, or the command line's figure)",
        "Рисунка немає: PNG у застосунку — щонайбільше {n} мегапікселів (виберіть SVG або команду figure)",
    ),
    ("Figure failed: {e}", "Рисунок не вдався: {e}"),
    // The figures' titles and axes.
    ("RMS position error at epoch 0 (u)", "СКВ похибки положення в епоху 0 (u)"),
    ("RMS position error (u)", "СКВ похибки положення (u)"),
    ("RMS velocity error (u/s)", "СКВ похибки швидкості (u/с)"),
    ("cross term ψ0₁₂ (u²/s)", "змішаний момент ψ0₁₂ (u²/с)"),
    ("normalised error (per unit, see the title)", "нормована похибка (у частках, див. назву)"),
    ("rounding decides the shaded part ({name})", "заштриховану частину визначає округлення ({name})"),
    ("mean NEES", "середній NEES"),
    ("The highlighted run, with the estimates up to t = {t} s", "Виділена реалізація з оцінками до t = {t} с"),
    ("time cursor", "курсор часу"),
    ("Radar plan: the tracks in the horizontal plane", "План РЛС: траєкторії в горизонтальній площині"),
    (
        "The errors at the cursor: ellipses of the exact covariance and the Monte Carlo estimates",
        "Похибки в момент курсора: еліпси точної коваріації та оцінки Монте-Карло",
    ),
    (
        "{metric} of the {estimator} estimator at the end of tracking",
        "{metric}, оцінювач «{estimator}», наприкінці супроводу",
    ),
    (
        "Fig. 3: sine SVME, fixed sample, per unit ΔUmax (Tn = {tn} s, {rate} Hz)",
        "Рис. 3: синусоїдна ПВПЗ, фіксована вибірка, у частках ΔUmax (Tn = {tn} с, {rate} Гц)",
    ),
    ("Error budget: position", "Бюджет похибок: положення"),
    ("Error budget: velocity", "Бюджет похибок: швидкість"),
    ("error source", "джерело похибки"),
    ("Rounding: below 1e-7 of the total RMS", "Округлення: менше 1e-7 від сумарного СКВ"),
    (
        "The browser saves SVG; PNG figures come from the desktop app or svme-lab figure",
        "Браузер зберігає SVG; рисунки PNG — у настільній версії або через svme-lab figure",
    ),
    ("{label} of source 1 “{name}”", "{label} джерела 1 «{name}»"),
];
