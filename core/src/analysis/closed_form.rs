//! The paper's continuous-time closed forms, as printed and as corrected.
//!
//! Continuous limit of the fixed-sample least-squares fit over `[0, t]` (every sample
//! rate → ∞). Sign convention: error = estimate − truth, so the errors are the LS fit
//! of the SVME itself. All values are per unit `ΔUmax` (errors) or per unit `σ_am²`
//! (covariances); `e0` and `en` in `u/u`, `v` in `1/s`.
//!
//! The corrected forms are derived in `docs/errata.md`. Near `t = 0` they cancel
//! catastrophically (`e0 ~ x³/30` from terms of size `6/x`, `x = 2πt/Tn`), so below
//! `x = 1` they are summed as power series; the results keep ~1e-15 relative accuracy.

use std::f64::consts::PI;

use crate::estimate::filter::Sym2;

/// Errors of the fixed sample over `[0, t]` per unit amplitude, and their covariance
/// per unit `σ_am²` at epoch 0 (`psi0`) and at `t` (`psin`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosedForm {
    /// Position error at epoch 0, per unit `ΔUmax`.
    pub e0: f64,
    /// Velocity error, per unit `ΔUmax`, 1/s.
    pub v: f64,
    /// Position error at the current time `t`, per unit `ΔUmax`.
    pub en: f64,
    /// Covariance of `(e0, v)` per unit `σ_am²` (eq. 11).
    pub psi0: Sym2,
    /// Covariance of `(en, v)` per unit `σ_am²` (the `ψn` lines).
    pub psin: Sym2,
}

impl ClosedForm {
    fn from_errors(e0: f64, v: f64, en: f64) -> Self {
        Self { e0, v, en, psi0: Sym2::outer(e0, v), psin: Sym2::outer(en, v) }
    }
}

/// `Σ_{k ≥ k0} (−1)^k p(k) x^{2k+1−shift} / (2k+1)!`, summed until the terms vanish.
fn series(x: f64, k0: u32, shift: i32, p: impl Fn(f64) -> f64) -> f64 {
    let x2 = x * x;
    // x^{2k0+1−shift} / (2k0+1)! for the first term.
    let mut fact = 1.0;
    for j in 1..=(2 * k0 + 1) {
        fact *= f64::from(j);
    }
    let mut pow = x.powi(2 * k0 as i32 + 1 - shift) / fact;
    let mut sum = 0.0;
    let mut k = k0;
    loop {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let term = sign * p(f64::from(k)) * pow;
        sum += term;
        if term.abs() <= 1e-18 * sum.abs() || k > k0 + 40 {
            break;
        }
        let next = 2 * k + 2;
        pow *= x2 / (f64::from(next) * f64::from(next + 1));
        k += 1;
    }
    sum
}

/// Below this `x = ωt` the corrected sine forms are summed as series.
const SERIES_BELOW: f64 = 1.0;

/// Sinusoidal SVME (eq. 2), corrected forms (eqs. 9, 10 corrected, 11, the corrected `ΔÛn` line, `ψn`).
pub fn sine_corrected(t_s: f64, tn_s: f64) -> ClosedForm {
    let x = 2.0 * PI * t_s / tn_s;
    let (e0, v_tn, en) = if x < SERIES_BELOW {
        (
            series(x, 2, 2, |k| 4.0 * (k - 1.0)),
            12.0 * PI * series(x, 1, 3, |k| 1.0 - 2.0 * k),
            series(x, 1, 2, |k| 2.0 - 8.0 * k),
        )
    } else {
        let (s, c) = (libm::sin(x), libm::cos(x));
        (
            (4.0 + 2.0 * c) / x - 6.0 * s / (x * x),
            12.0 * PI * (2.0 * s / x - 1.0 - c) / (x * x),
            (6.0 * s / x - 4.0 * c - 2.0) / x,
        )
    };
    ClosedForm::from_errors(e0, v_tn / tn_s, en)
}

/// Sinusoidal SVME exactly as printed: eq. 9, eq. 10 (with `t` for `t²`), eq. 11,
/// the printed `ΔÛn` line and the printed `ψn` lines. Evaluated directly (no series).
pub fn sine_printed(t_s: f64, tn_s: f64) -> ClosedForm {
    let w = 2.0 * PI / tn_s;
    let (s, c) = (libm::sin(w * t_s), libm::cos(w * t_s));
    let a = 1.0 + c / 2.0 - 3.0 * tn_s * s / (4.0 * PI * t_s);
    let b = tn_s * s / (PI * t_s) - c - 1.0;
    let cn = 3.0 * tn_s * s / (2.0 * PI * t_s) - 2.0 * c - 1.0;
    let e0 = 2.0 * tn_s / (PI * t_s) * a;
    let v = 3.0 * tn_s / (PI * t_s) * b;
    let en = tn_s / (2.0 * PI * t_s) * (3.0 * tn_s * s / (4.0 * PI * t_s) - 2.0 * c - 1.0);
    let k = tn_s * tn_s / (PI * PI);
    let t2 = t_s * t_s;
    let psi0 = Sym2 { p11: 4.0 * k / t2 * a * a, p12: 6.0 * k / (t2 * t_s) * a * b, p22: 9.0 * k / (t2 * t2) * b * b };
    let psin = Sym2 { p11: k / t2 * cn * cn, p12: 3.0 * k / (t2 * t_s) * cn * b, p22: psi0.p22 };
    ClosedForm { e0, v, en, psi0, psin }
}

/// Linear SVME (eq. 1), corrected eq. 3: any estimator unbiased for straight lines
/// returns the SVME line itself, `(1 − 2t/Tn, −2/Tn)`.
pub fn linear_corrected(t_s: f64, tn_s: f64) -> ClosedForm {
    ClosedForm::from_errors(1.0, -2.0 / tn_s, 1.0 - 2.0 * t_s / tn_s)
}

/// Linear SVME as printed in eq. 3 (the off-diagonal `2σ²(1 − 2t/Tn)²/Tn`); the errors
/// are those of the unnumbered `ΔU̇ = −2ΔUmax/Tn` line.
pub fn linear_printed(t_s: f64, tn_s: f64) -> ClosedForm {
    let m = 1.0 - 2.0 * t_s / tn_s;
    let mut cf = ClosedForm::from_errors(1.0, -2.0 / tn_s, m);
    cf.psin = Sym2 { p11: m * m, p12: 2.0 * m * m / tn_s, p22: 4.0 / (tn_s * tn_s) };
    cf
}

/// Constant offset: the fit returns it unchanged.
pub fn constant(_t_s: f64, _tn_s: f64) -> ClosedForm {
    ClosedForm::from_errors(1.0, 0.0, 1.0)
}

/// Eq. 12 as printed: `ψ0(Tn)` per unit `σ_am²`.
pub fn eq12_printed(tn_s: f64) -> Sym2 {
    let p2 = PI * PI;
    Sym2 { p11: 9.0 / p2, p12: 18.0 / (p2 * tn_s), p22: 36.0 / (p2 * tn_s * tn_s) }
}

/// Eq. 12 corrected (the cross term is negative).
pub fn eq12_corrected(tn_s: f64) -> Sym2 {
    let mut p = eq12_printed(tn_s);
    p.p12 = -p.p12;
    p
}

/// Eq. 4 (linear SVME at `t = Tn`) as printed, which agrees with the corrected eq. 3.
pub fn eq4(tn_s: f64) -> Sym2 {
    Sym2 { p11: 1.0, p12: 2.0 / tn_s, p22: 4.0 / (tn_s * tn_s) }
}

/// Continuous limit of the white-noise covariance of the fixed sample over `[0, t]` at
/// `rate_hz` with noise RMS `sigma_n`: `(epoch 0, current time)`, `u²`, `u²/s`, `u²/s²`.
pub fn noise_continuous(t_s: f64, rate_hz: f64, sigma_n: f64) -> (Sym2, Sym2) {
    let k = sigma_n * sigma_n / rate_hz;
    let t2 = t_s * t_s;
    let p22 = 12.0 * k / (t2 * t_s);
    (Sym2 { p11: 4.0 * k / t_s, p12: -6.0 * k / t2, p22 }, Sym2 { p11: 4.0 * k / t_s, p12: 6.0 * k / t2, p22 })
}
