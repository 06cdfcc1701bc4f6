//! The paper's equations 1–13 and its unnumbered lines, as printed and as corrected.
//!
//! Sign convention: error = estimate − truth. Symbols as in the paper: `ΔUₘₐₓ` the SVME
//! amplitude with `E[ΔUₘₐₓ²] = σₐₘ²`, `Tₙ` the correlation (= tracking) interval,
//! `ω = 2π/Tₙ`, `t`/`tₙ` the tracking time. Every correction is derived and checked in
//! `docs/derive_errata.py`; the closed forms are in `analysis::closed_form`.

/// A text in English and Ukrainian.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bilingual {
    /// English.
    pub en: &'static str,
    /// Ukrainian (the paper's terms).
    pub uk: &'static str,
}

impl Bilingual {
    /// The text in Ukrainian (`true`) or English.
    pub fn get(&self, ukrainian: bool) -> &'static str {
        if ukrainian { self.uk } else { self.en }
    }
}

/// One equation or line of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Equation {
    /// Short id (`eq3`, `psin`).
    pub id: &'static str,
    /// Its name: "Eq. 3", "ΔÛₙ line", ….
    pub label: Bilingual,
    /// As printed (clean Unicode; lines separated by `\n`).
    pub printed: &'static str,
    /// As corrected; `None` when the printed form is right.
    pub corrected: Option<&'static str>,
    /// What is wrong with the printed form (or why it is right).
    pub wrong: Bilingual,
    /// What the equation means, in one line.
    pub meaning: Bilingual,
}

impl Equation {
    /// Is the printed form right?
    pub fn is_correct(&self) -> bool {
        self.corrected.is_none()
    }
}

const fn b(en: &'static str, uk: &'static str) -> Bilingual {
    Bilingual { en, uk }
}

/// The paper's equations in the paper's order.
pub const EQUATIONS: &[Equation] = &[
    Equation {
        id: "eq1",
        label: b("Eq. 1: linear SVME", "Рівняння (1): лінійна ПВПЗ"),
        printed: "ΔU(t) = ΔUₘₐₓ·(1 − 2t/Tₙ)",
        corrected: None,
        wrong: b(
            "Correct (the subscripts “мм”, “амм” in eqs. 1–12 are only labels).",
            "Правильно (індекси «мм», «амм» у рівняннях 1–12 — лише позначки).",
        ),
        meaning: b(
            "The linear drift: ±ΔUₘₐₓ at the ends of the tracking interval, zero in its middle.",
            "Лінійний дрейф: ±ΔUₘₐₓ на краях інтервалу супроводу, нуль у його середині.",
        ),
    },
    Equation {
        id: "eq2",
        label: b("Eq. 2: sinusoidal SVME", "Рівняння (2): синусоїдальна ПВПЗ"),
        printed: "ΔU(t) = ΔUₘₐₓ·sin(2πt/Tₙ),   M[ΔUₘₐₓ] = 0,   M[ΔUₘₐₓ²] = σₐₘ²",
        corrected: None,
        wrong: b("Correct.", "Правильно."),
        meaning: b(
            "One period of a sine over Tₙ with a random amplitude of RMS σₐₘ and unknown sign.",
            "Один період синусоїди на Tₙ з випадковою амплітудою (СКВ σₐₘ) невідомого знака.",
        ),
    },
    Equation {
        id: "eq3",
        label: b("Eq. 3: covariance, linear SVME", "Рівняння (3): кореляційна матриця, лінійна ПВПЗ"),
        printed: "Ψ₁₁ = σₐₘ²·(1 − 2t/Tₙ)²\nΨ₁₂ = Ψ₂₁ = 2σₐₘ²·(1 − 2t/Tₙ)²/Tₙ\nΨ₂₂ = 4σₐₘ²/Tₙ²",
        corrected: Some("Ψ₁₁ = σₐₘ²·(1 − 2t/Tₙ)²\nΨ₁₂ = Ψ₂₁ = −2σₐₘ²·(1 − 2t/Tₙ)/Tₙ\nΨ₂₂ = 4σₐₘ²/Tₙ²"),
        wrong: b(
            "Ψ₁₂ has the wrong sign and the wrong power of (1 − 2t/Tₙ): the printed matrix is not of rank 1, which one random amplitude cannot give.",
            "У Ψ₁₂ хибні знак і степінь (1 − 2t/Tₙ): надрукована матриця не має рангу 1, а одна випадкова амплітуда іншої не дає.",
        ),
        meaning: b(
            "The line fit reproduces a linear drift exactly: position and rate errors are fully correlated, of opposite signs before Tₙ/2.",
            "Пряма за МНК точно відтворює лінійний дрейф: похибки координати й швидкості повністю корельовані, до Tₙ/2 — протилежних знаків.",
        ),
    },
    Equation {
        id: "rate-line",
        label: b("Line after eq. 3: rate error", "Рядок після (3): похибка швидкості"),
        printed: "ΔU_ам(t) = −2ΔUₘₐₓ/Tₙ = const",
        corrected: Some("ΔU̇(t) = −2ΔUₘₐₓ/Tₙ = const"),
        wrong: b(
            "The value is right; the symbol lacks its dot (it is the rate error, the slope of eq. 1).",
            "Значення правильне; символу бракує крапки (це похибка швидкості, нахил рівняння 1).",
        ),
        meaning: b(
            "The rate error of a linear drift depends neither on t nor on the number of observations.",
            "Похибка швидкості від лінійного дрейфу не залежить ні від t, ні від кількості спостережень.",
        ),
    },
    Equation {
        id: "eq4",
        label: b("Eq. 4: covariance at t = Tₙ, linear SVME", "Рівняння (4): матриця при t = Tₙ, лінійна ПВПЗ"),
        printed: "Ψ₁₁(Tₙ) = σₐₘ²\nΨ₁₂(Tₙ) = Ψ₂₁(Tₙ) = 2σₐₘ²/Tₙ\nΨ₂₂(Tₙ) = 4σₐₘ²/Tₙ²",
        corrected: None,
        wrong: b(
            "Correct: eq. 3 at t = Tₙ, where the printed and the corrected eq. 3 happen to agree.",
            "Правильно: це (3) при t = Tₙ, де надрукована й виправлена (3) випадково збігаються.",
        ),
        meaning: b(
            "At the end of tracking a linear drift leaves its whole amplitude in the position and 2ΔUₘₐₓ/Tₙ in the rate.",
            "Наприкінці супроводу лінійний дрейф лишає всю амплітуду в координаті і 2ΔUₘₐₓ/Tₙ у швидкості.",
        ),
    },
    Equation {
        id: "eq5",
        label: b("Eq. 5: least-squares functional", "Рівняння (5): функціонал МНК"),
        printed: "F = min ∫₀ᵗ (ΔU₀ + ΔU̇₀·t + ΔUₘₐₓ·sin ωt)² dt",
        corrected: Some("F(ΔU₀, ΔU̇₀) = ∫₀ᵗ (ΔU₀ + ΔU̇₀·τ − ΔUₘₐₓ·sin ωτ)² dτ → min"),
        wrong: b(
            "Sign: with “+” the minimiser is minus the fit (truth − estimate), contrary to eqs. 6, 7 and 9; t is also both the variable and the limit.",
            "Знак: з «+» мінімум дає мінус підгонку (істина − оцінка), що суперечить (6), (7) і (9); до того ж t — і змінна, і межа інтегрування.",
        ),
        meaning: b(
            "The SVME part of the error (ΔU₀, ΔU̇₀) is the straight line that best fits the SVME over [0, t].",
            "Складова похибки від ПВПЗ (ΔU₀, ΔU̇₀) — це пряма, що найкраще наближає ПВПЗ на [0, t].",
        ),
    },
    Equation {
        id: "eq6",
        label: b("Eq. 6: the functional written out", "Рівняння (6): функціонал у розгорнутому вигляді"),
        printed: "ΔU₀²·t² + ΔU₀ΔU̇₀·t² + ΔU̇₀²·t³/3 + 2ΔU₀ΔUₘₐₓ·(cos ωt − 1)/ω\n   − 2ΔU̇₀ΔUₘₐₓ·(sin ωt/ω² − t·cos ωt/ω) + ΔUₘₐₓ²·(t/2 − t·sin ωt/(4ω))",
        corrected: Some(
            "F = ΔU₀²·t + ΔU₀ΔU̇₀·t² + ΔU̇₀²·t³/3 + 2ΔU₀ΔUₘₐₓ·(cos ωt − 1)/ω\n   − 2ΔU̇₀ΔUₘₐₓ·(sin ωt/ω² − t·cos ωt/ω) + ΔUₘₐₓ²·(t/2 − sin 2ωt/(4ω))",
        ),
        wrong: b(
            "Two terms: ΔU₀²·t (printed t²) and ΔUₘₐₓ²·(t/2 − sin 2ωt/(4ω)) (printed t·sin ωt).",
            "Два доданки: ΔU₀²·t (надруковано t²) і ΔUₘₐₓ²·(t/2 − sin 2ωt/(4ω)) (надруковано t·sin ωt).",
        ),
        meaning: b(
            "The integral of eq. 5; the ΔU₀² term shapes the minimum (eq. 7 in fact uses t, not t²).",
            "Інтеграл (5); доданок з ΔU₀² впливає на мінімум (у (7) фактично стоїть t, а не t²).",
        ),
    },
    Equation {
        id: "eq7",
        label: b("Eq. 7: first normal equation", "Рівняння (7): перше нормальне рівняння"),
        printed: "∂F/∂ΔU₀ = 2ΔU₀·t + ΔU̇₀·t² + 2ΔUₘₐₓ·(cos ωt − 1)/ω = 0",
        corrected: None,
        wrong: b(
            "Correct; the printed “|ΔU̇₀=0” after eqs. 7 and 8 means “= 0”.",
            "Правильно; надруковане «|ΔU̇₀=0» після (7) і (8) означає «= 0».",
        ),
        meaning: b(
            "The derivative of F in the intercept vanishes at the best-fitting line.",
            "Похідна F за початковою координатою дорівнює нулю на найкращій прямій.",
        ),
    },
    Equation {
        id: "eq8",
        label: b("Eq. 8: second normal equation", "Рівняння (8): друге нормальне рівняння"),
        printed: "ΔU₀·t + (2/3)·ΔU̇₀·t³ + 2ΔUₘₐₓ·(sin ωt/ω − t·cos ωt/ω²)",
        corrected: Some("∂F/∂ΔU̇₀ = ΔU₀·t² + (2/3)·ΔU̇₀·t³ − 2ΔUₘₐₓ·(sin ωt/ω² − t·cos ωt/ω) = 0"),
        wrong: b(
            "Three errors: ΔU₀·t² (printed t), the powers of ω swapped, the sign of the ΔUₘₐₓ term; the printed eqs. 7–8 do not give eq. 9.",
            "Три помилки: ΔU₀·t² (надруковано t), переставлені степені ω, знак доданка з ΔUₘₐₓ; надруковані (7)–(8) не дають (9).",
        ),
        meaning: b(
            "With eq. 7, the 2 × 2 normal equations M·θ = g of the line fit to the SVME.",
            "Разом із (7) — нормальні рівняння 2 × 2 M·θ = g підгонки прямої до ПВПЗ.",
        ),
    },
    Equation {
        id: "eq9",
        label: b("Eq. 9: coordinate error at t = 0", "Рівняння (9): похибка координати на момент t = 0"),
        printed: "ΔU₀ = (2TₙΔUₘₐₓ/(πt))·(1 + cos ωt/2 − 3Tₙ·sin ωt/(4πt))",
        corrected: None,
        wrong: b("Correct under error = estimate − truth.", "Правильно за умови похибка = оцінка − істина."),
        meaning: b(
            "Positive for every 0 < t ≤ Tₙ, largest 1.146·ΔUₘₐₓ at t = 0.816·Tₙ, 3/π·ΔUₘₐₓ at t = Tₙ.",
            "Додатна для всіх 0 < t ≤ Tₙ, найбільша 1.146·ΔUₘₐₓ при t = 0.816·Tₙ, 3/π·ΔUₘₐₓ при t = Tₙ.",
        ),
    },
    Equation {
        id: "eq10",
        label: b("Eq. 10: rate error", "Рівняння (10): похибка швидкості"),
        printed: "ΔU̇₀ = (3TₙΔUₘₐₓ/(πt))·(Tₙ·sin ωt/(πt) − cos ωt − 1)",
        corrected: Some("ΔU̇₀ = (3TₙΔUₘₐₓ/(πt²))·(Tₙ·sin ωt/(πt) − cos ωt − 1)"),
        wrong: b(
            "Power of t: the printed form has the unit of ΔUₘₐₓ, not ΔUₘₐₓ/s, and eq. 11's t⁴ needs t².",
            "Степінь t: надрукований вираз має розмірність ΔUₘₐₓ, а не ΔUₘₐₓ/с, і t⁴ у (11) вимагає t².",
        ),
        meaning: b(
            "2π·ΔUₘₐₓ/Tₙ on a short track (the line follows the sine's slope), zero at Tₙ/2, −6/π·ΔUₘₐₓ/Tₙ at Tₙ.",
            "2π·ΔUₘₐₓ/Tₙ на короткому супроводі (пряма йде за нахилом синусоїди), нуль при Tₙ/2, −6/π·ΔUₘₐₓ/Tₙ при Tₙ.",
        ),
    },
    Equation {
        id: "eq11",
        label: b(
            "Eq. 11: covariance at t = 0, sine SVME",
            "Рівняння (11): кореляційна матриця на момент t = 0, синусоїдальна ПВПЗ",
        ),
        printed: "ψ₀₁₁ = (4Tₙ²σₐₘ²/(π²tₙ²))·(1 + cos ωtₙ/2 − 3Tₙ·sin ωtₙ/(4πtₙ))²\nψ₀₂₂ = (9Tₙ²σₐₘ²/(π²tₙ⁴))·(Tₙ·sin ωtₙ/(πtₙ) − cos ωtₙ − 1)²\nψ₀₁₂ = (6Tₙ²σₐₘ²/(π²tₙ³))·(1 + cos ωtₙ/2 − …)·(Tₙ·sin ωtₙ/(πtₙ) − …)",
        corrected: None,
        wrong: b("Correct (it follows from the corrected eq. 10).", "Правильно (випливає з виправленого (10))."),
        meaning: b(
            "Averaging over the random amplitude multiplies eqs. 9–10 by σₐₘ²: a rank-1 matrix, RMS errors σₐₘ·|ΔU₀/ΔUₘₐₓ| and σₐₘ·|ΔU̇₀/ΔUₘₐₓ|.",
            "Усереднення за випадковою амплітудою множить (9)–(10) на σₐₘ²: матриця рангу 1, СКВ похибок σₐₘ·|ΔU₀/ΔUₘₐₓ| і σₐₘ·|ΔU̇₀/ΔUₘₐₓ|.",
        ),
    },
    Equation {
        id: "eq12",
        label: b("Eq. 12: covariance at t = 0 after tₙ = Tₙ", "Рівняння (12): матриця на момент t = 0 при tₙ = Tₙ"),
        printed: "ψ₀₁₁(Tₙ) = 9σₐₘ²/π²\nψ₀₁₂(Tₙ) = 18σₐₘ²/(π²Tₙ)\nψ₀₂₂(Tₙ) = 36σₐₘ²/(π²Tₙ²)",
        corrected: Some("ψ₀₁₁(Tₙ) = 9σₐₘ²/π²\nψ₀₁₂(Tₙ) = −18σₐₘ²/(π²Tₙ)\nψ₀₂₂(Tₙ) = 36σₐₘ²/(π²Tₙ²)"),
        wrong: b(
            "Sign of ψ₀₁₂: eq. 11 itself gives −18 at tₙ = Tₙ; the printed matrix is exactly the current-time matrix ψₙ(Tₙ).",
            "Знак ψ₀₁₂: сама (11) дає −18 при tₙ = Tₙ; надрукована матриця — це точно матриця поточного моменту ψₙ(Tₙ).",
        ),
        meaning: b(
            "Over a full period the start-coordinate error and the rate error have opposite signs.",
            "За повний період похибки початкової координати і швидкості мають протилежні знаки.",
        ),
    },
    Equation {
        id: "eq13",
        label: b("Eq. 13: current-coordinate error", "Рівняння (13): похибка поточної координати"),
        printed: "ΔÛₙ = ΔÛ₀ + ΔÛₙ·tₙ",
        corrected: Some("ΔÛₙ = ΔÛ₀ + ΔU̇₀·tₙ"),
        wrong: b(
            "Wrong symbol: the second term is rate × time; as printed, ΔÛₙ is defined by itself.",
            "Хибний символ: другий доданок — швидкість × час; як надруковано, ΔÛₙ визначається через саму себе.",
        ),
        meaning: b(
            "The error of the fitted line at the last measurement.",
            "Похибка підігнаної прямої в момент останнього вимірювання.",
        ),
    },
    Equation {
        id: "dun-line",
        label: b("Line after eq. 13: ΔÛₙ closed form", "Рядок після (13): ΔÛₙ у замкненому вигляді"),
        printed: "ΔÛₙ = (TₙΔUₘₐₓ/(2πtₙ))·(3Tₙ·sin ωt/(4πt) − 2cos ωtₙ − 1)",
        corrected: Some("ΔÛₙ = (TₙΔUₘₐₓ/(πtₙ))·(3Tₙ·sin ωtₙ/(2πtₙ) − 2cos ωtₙ − 1)"),
        wrong: b(
            "Two factors of 2 (and t mixed with tₙ); as printed it diverges as t → 0.",
            "Два множники 2 (і t змішано з tₙ); як надруковано, вираз розбігається при t → 0.",
        ),
        meaning: b(
            "Curve 2 of Fig. 3: largest +1.2008·ΔUₘₐₓ at t = 0.301·Tₙ, −3/π·ΔUₘₐₓ at t = Tₙ.",
            "Крива 2 рис. 3: найбільша +1.2008·ΔUₘₐₓ при t = 0.301·Tₙ, −3/π·ΔUₘₐₓ при t = Tₙ.",
        ),
    },
    Equation {
        id: "psin",
        label: b("ψₙ lines: covariance at the current time", "Рядки ψₙ: кореляційна матриця на поточний момент"),
        printed: "ψₙ₁₁ = (Tₙ²σₐₘ²/(π²tₙ²))·(3Tₙ·sin ωtₙ/(2πtₙ) − 2cos ωtₙ − 1)²\nψₙ₂₂ = ψ₀₂₂\nψₙ₁₂ = (3Tₙ²σₐₘ²/(π²tₙ³))·(3Tₙ·sin ωtₙ/(2πtₙ) − 2cos ωtₙ − 1)·(Tₙ·sin ωtₙ/(πtₙ) − cos ωtₙ − 1)",
        corrected: None,
        wrong: b(
            "Nothing: these lines are right as printed. They match the corrected ΔÛₙ line above, not its misprinted form, which shows that the misprint is in that line alone.",
            "Нічого: ці рядки надруковано правильно. Вони відповідають виправленому рядку ΔÛₙ вище, а не його надрукованому вигляду, тож помилка лише в тому рядку.",
        ),
        meaning: b(
            "Covariance of the current-coordinate and rate errors; at tₙ = Tₙ it gives exactly the printed eq. 12.",
            "Кореляційна матриця похибок поточної координати і швидкості; при tₙ = Tₙ дає точно надруковану (12).",
        ),
    },
];

/// Begins the generated part of `docs/errata.md`.
pub const MARKDOWN_BEGIN: &str =
    "<!-- BEGIN GENERATED by `svme-lab errata`: edit core/src/paper/errata.rs, not this part -->";
/// Ends the generated part of `docs/errata.md`.
pub const MARKDOWN_END: &str = "<!-- END GENERATED -->";

/// The equation section of `docs/errata.md` (English), between its markers.
pub fn markdown() -> String {
    let mut out = String::new();
    out.push_str(MARKDOWN_BEGIN);
    out.push_str("\n\n## Equations as printed and as corrected\n\n");
    out.push_str("| item | printed | what is wrong |\n|---|---|---|\n");
    for e in EQUATIONS {
        let status = if e.is_correct() { "correct" } else { "**wrong**" };
        // A `|` inside a cell would end it.
        let wrong = e.wrong.en.replace('|', "\\|");
        out.push_str(&format!("| {} | {status} | {wrong} |\n", e.label.en));
    }
    for e in EQUATIONS {
        out.push_str(&format!("\n### {}\n", e.label.en));
        match e.corrected {
            None => out.push_str(&format!("Printed, correct:\n```\n{}\n```\n", e.printed)),
            Some(c) => out.push_str(&format!("Printed:\n```\n{}\n```\nCorrected:\n```\n{c}\n```\n", e.printed)),
        }
        out.push_str(&format!("*What is wrong:* {}\n", e.wrong.en));
        out.push_str(&format!("*Meaning:* {}\n", e.meaning.en));
    }
    out.push('\n');
    out.push_str(MARKDOWN_END);
    out
}
