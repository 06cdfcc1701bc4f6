//! Teaching note: why the consider (Schmidt) filter's curve is decided by rounding when
//! the SVME is much larger than the noise, in English and Ukrainian, with the two lecture
//! scenarios (σ_am/σ_n = 3 and 300). Content only: the app's Paper view and tour show it;
//! the numbers behind it come from `analysis::conditioning`.

use super::errata::Bilingual;
use crate::EstimatorKind;
use crate::model::Scenario;

/// Title of the note.
pub const TITLE: Bilingual = Bilingual {
    en: "When rounding decides the curve: the consider filter at large σ_am/σ_n",
    uk: "Коли криву визначає округлення: фільтр Шмідта (consider) за великого σ_ам/σ_n",
};

/// The note's paragraphs, in order.
pub const PARAGRAPHS: [Bilingual; 4] = [
    Bilingual {
        en: "The consider (Schmidt) filter knows that a slowly varying measurement error (SVME) of RMS amplitude \
             σ_am rides on the measurements, but does not estimate it: it only widens its covariance. When σ_am is \
             much larger than the white noise σ_n, its gain tries to cancel an SVME it never estimates: the position \
             gain grows to tens at σ_am/σ_n = 233, against at most 0.83 at σ_am/σ_n = 3.",
        uk: "Фільтр Шмідта (consider) знає, що на вимірювання накладається повільно змінна похибка вимірювань \
             (ПВПЗ) із СКВ амплітуди σ_ам, але не оцінює її, а лише розширює свою коваріаційну матрицю. Коли σ_ам \
             значно більша за білий шум σ_n, його коефіцієнт підсилення намагається скомпенсувати ПВПЗ, якої він не \
             оцінює: коефіцієнт за координатою сягає десятків при σ_ам/σ_n = 233, тоді як при σ_ам/σ_n = 3 він не \
             перевищує 0.83.",
    },
    Bilingual {
        en: "Such a recursion amplifies every perturbation, rounding included. Change σ_n by one part in 10¹¹ and \
             the curve moves by tens of per cent; a computation in 120 digits moves just as much for a change of one \
             part in 10²². No precision makes this curve meaningful: it is decided by rounding, and a Monte Carlo \
             agrees with it only because both use the same rounded gains.",
        uk: "Така рекурсія підсилює будь-яке збурення, зокрема похибки округлення. Якщо змінити σ_n на одну \
             10¹¹-ту, крива зміниться на десятки відсотків; обчислення зі 120 значущими цифрами змінюється так само \
             від зміни на одну 10²²-гу. Жодна точність не робить цю криву змістовною: її визначає округлення, а \
             статистичне моделювання збігається з нею лише тому, що використовує ті самі округлені коефіцієнти.",
    },
    Bilingual {
        en: "SVME Lab checks every curve: it designs each filter a second time with its inputs changed by one part \
             in 10¹¹ and compares. Where a point moves by more than 5 × 10⁻¹¹ (a sensitivity above 5) the curve is \
             marked: shaded in the app, reliable = 0 in the CLI. The growing-memory and Kalman filters stay \
             well-conditioned at these settings (their points move by ~10⁻¹¹). The bias-augmented filter's noise \
             part is marked too from σ_am/σ_n of a few hundred (300 in the lecture scenario), where rounding moves \
             it by 10⁻⁹ and more; its error stays small, the consider filter's jumps.",
        uk: "SVME Lab перевіряє кожну криву: кожен фільтр розраховується вдруге зі зміненими на одну 10¹¹-ту \
             вхідними даними, і результати порівнюються. Там, де точка зміщується більше ніж на 5 × 10⁻¹¹ \
             (чутливість понад 5), крива позначається: затінюється в застосунку, reliable = 0 у командному рядку. \
             Рекурентний фільтр зі зростаючою пам'яттю і фільтр Калмана за цих умов лишаються добре обумовленими \
             (їхні точки зміщуються на ~10⁻¹¹). Шумова складова фільтра з оцінюванням ПВПЗ також позначається від \
             σ_ам/σ_n у кілька сотень (300 у лекційному сценарії), де округлення зміщує її на 10⁻⁹ і більше; його \
             похибка лишається малою, а в фільтра Шмідта — стрибає.",
    },
    Bilingual {
        en: "In a lecture, show the same scenario twice: at σ_am/σ_n = 3 the consider filter's curve is smooth and \
             unmarked; at σ_am/σ_n = 300 it jumps between neighbouring samples and is marked from the first seconds. \
             The remedy is not more digits but a filter that estimates the SVME (the bias-augmented filter), or \
             calibration measurements of the SVME itself.",
        uk: "На лекції покажіть той самий сценарій двічі: при σ_ам/σ_n = 3 крива фільтра Шмідта гладка й не \
             позначена; при σ_ам/σ_n = 300 вона стрибає між сусідніми вимірюваннями і позначена вже з перших секунд. \
             Рятує не більша кількість цифр, а фільтр, що оцінює ПВПЗ (фільтр з розширеним вектором стану), або \
             калібрувальні вимірювання самої ПВПЗ.",
    },
];

/// The estimator the note is about.
pub const ESTIMATOR: EstimatorKind = EstimatorKind::Consider;

/// The lecture scenario at `σ_am/σ_n` = `ratio` (3 or 300): the app's defaults (sine SVME,
/// `Tn` = 60 s tracked over one `Tn`, 10 Hz, `σ_n` = 1, `u0` = 0, `u̇` = 0.2 u/s) with `σ_am = ratio`.
pub fn lecture_scenario(ratio: f64) -> Scenario {
    Scenario { sigma_am: ratio, sigma_n: 1.0, u0: 0.0, u_dot: 0.2, ..Scenario::default() }
}

/// The two lecture scenarios: well-conditioned (σ_am/σ_n = 3) and decided by rounding (300).
pub fn lecture_scenarios() -> [Scenario; 2] {
    [lecture_scenario(3.0), lecture_scenario(300.0)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::conditioning::conditioning;
    use crate::estimate::filter::FilterDesign;

    #[test]
    fn the_lecture_pair_shows_what_the_note_says() {
        let [fine, chaotic] = lecture_scenarios();
        fine.validate().expect("valid");
        chaotic.validate().expect("valid");
        assert!(conditioning(&fine, ESTIMATOR).summary.is_reliable());
        let c = conditioning(&chaotic, ESTIMATOR);
        assert!(!c.summary.is_reliable());
        assert!(c.summary.first_unreliable_s.is_some_and(|t| t < 10.0), "{:?}", c.summary);
        // The position gain: at most 0.83 at 3 (after the two-point start), far above 1 at 233.
        let max_gain = |s: &Scenario| {
            let d = FilterDesign::new(s, ESTIMATOR).expect("recursive");
            d.events.iter().skip(1).map(|e| e.gain[0].abs()).fold(0.0, f64::max)
        };
        assert!(max_gain(&fine) <= 0.84, "{}", max_gain(&fine));
        let s233 = Scenario { sigma_am: 70.0, sigma_n: 0.3, ..lecture_scenario(1.0) };
        assert!(max_gain(&s233) > 10.0, "{}", max_gain(&s233));
    }

    #[test]
    fn every_paragraph_is_in_both_languages() {
        for p in PARAGRAPHS.iter().chain([&TITLE]) {
            assert!(!p.en.is_empty() && !p.uk.is_empty());
        }
    }
}
