//! Ukrainian translations of the Paper view's frame (the equations carry their own, in
//! `paper::errata`): see `super` for how the tables are used.

/// (English, Ukrainian) pairs.
pub static UK: &[(&str, &str)] = &[
    ("Equations and errata", "Рівняння та виправлення"),
    (
        "Equations 1–13 and the ψn lines: as printed, as corrected, what was wrong",
        "Рівняння 1–13 і рядки ψn: як надруковано, як виправлено, що було хибним",
    ),
    ("Fig. 3 and the conclusion", "Рис. 3 і висновки"),
    (
        "The three curves of Fig. 3 and the conclusion's figures, computed for the current Tn and rate",
        "Три криві рис. 3 і числа висновків, обчислені для поточних Tn і темпу",
    ),
    (
        "I.O. Kovalenko, A.I. Kovalenko, O.M. Mykhailutin, S.M. Pyskunov, “The influence of measurement errors on the estimates of target trajectory parameters”. Every correction is derived in docs/errata.md.",
        "І.О. Коваленко, А.І. Коваленко, О.М. Михайлутін, С.М. Пискунов, «Вплив похибок вимірювань на оцінки параметрів траєкторій цілей». Кожне виправлення виведено в docs/errata.md.",
    ),
    (
        "Symbols: error = estimate − truth; ΔUₘₐₓ is the random SVME amplitude, M[ΔUₘₐₓ²] = σₐₘ² (M: expectation); Tₙ the correlation interval = tracking interval; ω = 2π/Tₙ; t, tₙ the tracking time; index 0: at the start (t = 0), n: now.",
        "Позначення: похибка = оцінка − істина; ΔUₘₐₓ — випадкова амплітуда ПВПЗ, M[ΔUₘₐₓ²] = σₐₘ² (M — математичне сподівання); Tₙ — інтервал кореляції, що дорівнює інтервалу супроводу; ω = 2π/Tₙ; t, tₙ — час супроводу; індекс 0 — на момент t = 0, n — поточний момент.",
    ),
    (
        "{wrong} of {all} items are misprinted; what each correction changes is underlined, and derived in docs/errata.md.",
        "Хибно надруковано {wrong} з {all} виразів; те, що змінює кожне виправлення, підкреслено й виведено в docs/errata.md.",
    ),
    ("✔ correct as printed", "✔ надруковано правильно"),
    ("✘ misprinted: corrected", "✘ надруковано хибно: виправлено"),
    ("As printed", "Як надруковано"),
    ("As corrected", "Як виправлено"),
    ("(as printed)", "(як надруковано)"),
    ("What was wrong:", "Що було хибним:"),
    ("Meaning:", "Зміст:"),
    (
        "Fig. 3 needs a valid scenario: at least two samples within one Tn.",
        "Для рис. 3 потрібен коректний сценарій: щонайменше два відліки протягом одного Tn.",
    ),
    (
        "⚠ Fig. 3 (sine SVME over one Tn) is not drawn for these settings: {e}",
        "⚠ Рис. 3 (синусоїдальна ПВПЗ на одному Tn) для цих налаштувань не побудовано: {e}",
    ),
    (
        "Sine SVME, fixed sample, 0 < t ≤ Tn, per unit ΔUmax, at Tn = {tn} s and {rate} Hz (Tn and the rate come from the side panel). Solid: the discrete least-squares solve at the actual samples; dashed white/black: the paper's continuous formulas (corrected).",
        "Синусоїдальна ПВПЗ, фіксована вибірка, 0 < t ≤ Tn, на одиницю ΔUmax, при Tn = {tn} с і {rate} Гц (Tn і темп — з бічної панелі). Суцільні: дискретний розв'язок МНК за фактичними відліками; штрихові білі/чорні: неперервні формули статті (виправлені).",
    ),
    (
        "The paper prints curve 1 “normalised by ΔUmax” and curve 3 without units: the conclusion's numbers fit rates in ΔUmax per second with Tn of about 50 s, so curves 1 and 3 are in 1/s here.",
        "У статті крива 1 «нормована до ΔUmax», а крива 3 — без одиниць: числа висновків відповідають швидкостям у ΔUmax за секунду при Tn близько 50 с, тому криві 1 і 3 тут у 1/с.",
    ),
    ("1: rate error ΔU̇₀/ΔUₘₐₓ (1/s)", "1: похибка швидкості ΔU̇₀/ΔUₘₐₓ (1/с)"),
    ("2: current coordinate ΔÛₙ/ΔUₘₐₓ", "2: поточна координата ΔÛₙ/ΔUₘₐₓ"),
    ("3: mixed moment 10·ΔÛ₀·ΔU̇₀/ΔUₘₐₓ² (1/s)", "3: змішаний момент 10·ΔÛ₀·ΔU̇₀/ΔUₘₐₓ² (1/с)"),
    ("paper's formulas (continuous, corrected)", "формули статті (неперервні, виправлені)"),
    ("per unit ΔUmax", "на одиницю ΔUmax"),
    ("✔ holds", "✔ виконується"),
    ("✘ does not hold", "✘ не виконується"),
    ("remark", "зауваження"),
    ("The paper says:", "У статті:"),
    ("Computed now:", "Обчислено зараз:"),
    ("(continuous formula: {v})", "(неперервна формула: {v})"),
    ("The conclusion, checked on these curves", "Висновки статті, перевірені на цих кривих"),
    ("coordinate error ≤ {v}·ΔUmax", "похибка координати ≤ {v}·ΔUmax"),
    ("max |ΔÛn|/ΔUmax = {v} at t = {at}·Tn", "max |ΔÛn|/ΔUmax = {v} при t = {at}·Tn"),
    (
        "Holds to the two digits printed (curve 2, the current coordinate).",
        "Виконується з точністю до двох надрукованих цифр (крива 2, поточна координата).",
    ),
    ("rate error ≤ {v}·ΔUmax/Tn (as printed)", "похибка швидкості ≤ {v}·ΔUmax/Tn (як надруковано)"),
    ("max |ΔU̇0|·Tn/ΔUmax = {v} at t = {at}·Tn", "max |ΔU̇0|·Tn/ΔUmax = {v} при t = {at}·Tn"),
    (
        "In units of ΔUmax/Tn the rate error starts at 2π for any Tn: the bound cannot hold as printed.",
        "В одиницях ΔUmax/Tn похибка швидкості починається з 2π за будь-якого Tn: надрукована межа виконуватися не може.",
    ),
    ("rate error ≤ {v}·ΔUmax per second", "похибка швидкості ≤ {v}·ΔUmax за секунду"),
    ("max |ΔU̇0|/ΔUmax = {v} 1/s", "max |ΔU̇0|/ΔUmax = {v} 1/с"),
    (
        "Read per second it holds exactly when Tn ≥ 2π/0.13 = {tn} s (now Tn = {now} s).",
        "Якщо читати «за секунду», виконується саме тоді, коли Tn ≥ 2π/0.13 = {tn} с (зараз Tn = {now} с).",
    ),
    (
        "after {s} s of tracking, rate error < {v}·ΔUmax per second",
        "після {s} с супроводу похибка швидкості < {v}·ΔUmax за секунду",
    ),
    ("max |ΔU̇0|/ΔUmax for t ≥ 40 s = {v} 1/s", "max |ΔU̇0|/ΔUmax при t ≥ 40 с = {v} 1/с"),
    (
        "Holds for every Tn ≥ 40 s, but the bound is never tight (at most 0.054 1/s, at Tn = 45 s).",
        "Виконується для кожного Tn ≥ 40 с, але межа ніколи не досягається (щонайбільше 0.054 1/с, при Tn = 45 с).",
    ),
    ("tracking ends before 40 s", "супровід закінчується раніше 40 с"),
    ("not applicable", "не застосовно"),
    ("Set Tn ≥ 40 s: the figure tracks over one Tn.", "Задайте Tn ≥ 40 с: рисунок охоплює один Tn."),
    ("curve 3 drawn without units", "крива 3 без одиниць"),
    ("10·ΔÛ0·ΔU̇0/ΔUmax² from {lo} to {hi} 1/s", "10·ΔÛ0·ΔU̇0/ΔUmax² від {lo} до {hi} 1/с"),
    (
        "Its unit is 1/s; on the scale of curves 1 and 2 only for Tn of some tens of seconds.",
        "Її одиниця — 1/с; у масштабі кривих 1 і 2 вона лише при Tn у кілька десятків секунд.",
    ),
];
