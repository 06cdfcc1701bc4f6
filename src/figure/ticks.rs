//! Tick positions and labels: 1-2-5 steps on linear axes, decades (then 1-2-5 within
//! them) on log axes, always at least three labelled ticks.

/// One tick of an axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Tick {
    /// Where, in data units (the value itself on a log axis, not its logarithm).
    pub value: f64,
    /// The label; `None` for an unlabelled tick. A `^` starts a superscript that runs to
    /// the end: `"10^3"` is set as 10³, `"2×10^−5"` as 2×10⁻⁵.
    pub label: Option<String>,
    /// A major tick (darker grid line, full tick mark): labelled ticks and every decade of
    /// a log axis; the 2…9 between decades are minor.
    pub major: bool,
}

/// The fewest labelled ticks an axis gets.
pub const MIN_LABELLED: usize = 3;

/// The nice steps of one decade.
const STEPS: [f64; 3] = [1.0, 2.0, 5.0];

/// The smallest 1-2-5 step ≥ `raw` (> 0).
fn nice_step_at_least(raw: f64) -> f64 {
    let mag = 10f64.powf(raw.log10().floor());
    for m in STEPS {
        if m * mag >= raw * (1.0 - 1e-9) {
            return m * mag;
        }
    }
    10.0 * mag
}

/// The 1-2-5 step just below `step`.
fn smaller_step(step: f64) -> f64 {
    let mag = 10f64.powf(step.log10().floor());
    let m = (step / mag).round();
    if m >= 5.0 {
        2.0 * mag
    } else if m >= 2.0 {
        mag
    } else {
        0.5 * mag
    }
}

/// The multiples of `step` within `[a, b]`.
fn multiples(a: f64, b: f64, step: f64) -> Vec<f64> {
    let first = (a / step - 1e-9).ceil() as i64;
    let last = (b / step + 1e-9).floor() as i64;
    if last < first || last - first > 10_000 {
        return Vec::new();
    }
    // k / (1/step) for steps below 1: 33 / 10 is the double nearest 3.3, 33 × 0.1 is not.
    let inverse = (1.0 / step).round();
    let at = |k: i64| if step < 1.0 && inverse.is_finite() { k as f64 / inverse } else { k as f64 * step };
    (first..=last).map(|k| if k == 0 { 0.0 } else { at(k) }).collect()
}

/// Ticks of a linear axis over `[a, b]` (a < b, finite), about `target` of them, at
/// least [`MIN_LABELLED`], every one labelled.
pub fn linear(a: f64, b: f64, target: usize) -> Vec<Tick> {
    let span = b - a;
    if !(span > 0.0 && span.is_finite()) {
        return Vec::new();
    }
    let mut step = nice_step_at_least(span / target.max(MIN_LABELLED) as f64);
    let mut values = multiples(a, b, step);
    for _ in 0..8 {
        if values.len() >= MIN_LABELLED {
            break;
        }
        step = smaller_step(step);
        values = multiples(a, b, step);
    }
    let largest = a.abs().max(b.abs());
    values.into_iter().map(|v| Tick { value: v, label: Some(format_linear(v, step, largest)), major: true }).collect()
}

/// A value on a linear axis whose ticks are `step` apart and reach `largest` in magnitude:
/// plain with as many decimals as the step needs, or `m×10^k` for very large or small values.
pub fn format_linear(v: f64, step: f64, largest: f64) -> String {
    if v == 0.0 {
        return "0".to_owned();
    }
    let step_exp = step.log10().floor() as i32;
    if (1e-3..1e5).contains(&largest) || largest == 0.0 {
        let decimals = (-step_exp).max(0) as usize;
        return minus(&format!("{v:.decimals$}"));
    }
    let exp = largest.log10().floor() as i32;
    let decimals = (exp - step_exp).max(0) as usize;
    let mantissa = v / 10f64.powi(exp);
    minus(&format!("{mantissa:.decimals$}×10^{exp}"))
}

/// Typographic minus signs.
fn minus(s: &str) -> String {
    s.replace('-', "\u{2212}")
}

/// The label of `m·10^k` on a log axis: `10^k` for a decade; plain between 0.001 and 10⁴,
/// else `m×10^k`.
fn format_log(m: f64, k: i32) -> String {
    if m == 1.0 {
        return minus(&format!("10^{k}"));
    }
    if (-3..4).contains(&k) {
        let decimals = (-k).max(0) as usize;
        minus(&format!("{:.decimals$}", m * 10f64.powi(k)))
    } else {
        minus(&format!("{m}×10^{k}"))
    }
}

/// Ticks of a log axis over `[a, b]` (0 < a < b, values, not logarithms), about `target`
/// labelled: decades (every n-th labelled when there are many), with 1-2-5 labelled when
/// fewer than three decades show, and plain 1-2-5 steps over very narrow ranges.
pub fn log(a: f64, b: f64, target: usize) -> Vec<Tick> {
    if !(a > 0.0 && b > a && b.is_finite()) {
        return Vec::new();
    }
    let (la, lb) = (a.log10(), b.log10());
    let (k0, k1) = ((la - 1e-9).floor() as i32, (lb + 1e-9).ceil() as i32);
    if k1 - k0 > 400 {
        return Vec::new();
    }
    let inside = |v: f64| v >= a * (1.0 - 1e-9) && v <= b * (1.0 + 1e-9);
    let decades: Vec<i32> = (k0..=k1).filter(|&k| inside(10f64.powi(k))).collect();
    let target = target.max(MIN_LABELLED);
    let mut ticks = Vec::new();
    if decades.len() >= MIN_LABELLED {
        let every = decades.len().div_ceil(target).max(1) as i32;
        let minors = lb - la <= 8.0;
        for k in k0..=k1 {
            for d in 1..10 {
                let v = f64::from(d) * 10f64.powi(k);
                if !inside(v) {
                    continue;
                }
                if d == 1 {
                    let label = (k.rem_euclid(every) == 0).then(|| format_log(1.0, k));
                    ticks.push(Tick { value: v, label, major: true });
                } else if minors {
                    ticks.push(Tick { value: v, label: None, major: false });
                }
            }
        }
        return ticks;
    }
    for k in k0..=k1 {
        for d in 1..10 {
            let v = f64::from(d) * 10f64.powi(k);
            if inside(v) {
                let labelled = matches!(d, 1 | 2 | 5);
                let label = labelled.then(|| format_log(f64::from(d), k));
                ticks.push(Tick { value: v, label, major: labelled });
            }
        }
    }
    if ticks.iter().filter(|t| t.label.is_some()).count() >= MIN_LABELLED {
        return ticks;
    }
    linear(a, b, target)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(ticks: &[Tick]) -> Vec<String> {
        ticks.iter().filter_map(|t| t.label.clone()).collect()
    }

    #[test]
    fn linear_ticks_step_by_one_two_five() {
        let t = linear(0.0, 10.0, 5);
        assert_eq!(labels(&t), ["0", "2", "4", "6", "8", "10"]);
        let t = linear(-0.013, 0.021, 4);
        assert_eq!(labels(&t), ["\u{2212}0.01", "0.00", "0.01", "0.02"].map(|s| if s == "0.00" { "0" } else { s }));
        let t = linear(0.0, 1.2e6, 4);
        assert_eq!(labels(&t), ["0", "0.5×10^6", "1.0×10^6"]);
    }

    #[test]
    fn linear_ticks_are_at_least_three_even_over_a_narrow_range() {
        for (a, b) in [(0.0, 1.0), (0.95, 1.05), (3.1, 3.3), (-7.0, -6.9), (100.0, 101.0)] {
            let t = linear(a, b, 3);
            assert!(t.len() >= MIN_LABELLED, "{a}..{b}: {t:?}");
            assert!(t.iter().all(|t| (a..=b).contains(&t.value)));
        }
    }

    #[test]
    fn log_ticks_label_decades() {
        let t = log(1e-3, 1e2, 6);
        assert_eq!(labels(&t), ["10^−3", "10^−2", "10^−1", "10^0", "10^1", "10^2"]);
        assert!(t.iter().any(|t| t.label.is_none() && (t.value - 0.5).abs() < 1e-12));
        // Two decades showing: 1-2-5 labelled.
        let t = log(0.8, 30.0, 6);
        assert_eq!(
            labels(&t),
            ["1", "2", "5", "10", "20"].map(|s| match s {
                "1" => "10^0",
                "10" => "10^1",
                s => s,
            })
        );
        // A narrow range: plain linear steps.
        let t = log(2.1, 2.9, 4);
        assert!(labels(&t).len() >= MIN_LABELLED);
    }

    #[test]
    fn many_decades_label_every_nth() {
        let t = log(1e-30, 1e30, 6);
        let l = labels(&t);
        assert!(l.len() >= MIN_LABELLED && l.len() <= 8, "{l:?}");
    }
}
