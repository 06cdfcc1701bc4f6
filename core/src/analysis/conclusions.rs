//! The figures of the paper's conclusion, computed from error curves.
//!
//! The paper (sine SVME, fixed sample, Fig. 3) says the coordinate error does not exceed
//! `1.2·ΔUmax`, the rate error `0.13·ΔUmax/Tn`, and after more than 40 s of tracking it is
//! below `0.06·ΔUmax/Tn`. `docs/errata.md` discusses which hold and under which reading:
//! the rate figures hold only in `ΔUmax` per second, for `Tn ≥ 2π/0.13 ≈ 48.3 s`.

/// What the conclusion claims, as printed.
pub const PAPER_MAX_POSITION: f64 = 1.2;
/// Claimed bound on the rate error (printed as `ΔUmax/Tn`).
pub const PAPER_MAX_RATE: f64 = 0.13;
/// Claimed bound on the rate error after [`PAPER_LATE_S`] of tracking.
pub const PAPER_LATE_RATE: f64 = 0.06;
/// "More than 40 s of tracking".
pub const PAPER_LATE_S: f64 = 40.0;

/// The conclusion's quantities for one set of curves (per unit `ΔUmax`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conclusions {
    /// Largest `|en|` (current-coordinate error), and where, s.
    pub max_abs_en: (f64, f64),
    /// Largest `|v|`, 1/s (per second), and where, s.
    pub max_abs_v: (f64, f64),
    /// Largest `|v|` at `t ≥ 40 s`, 1/s; `None` when tracking is shorter.
    pub max_abs_v_late: Option<f64>,
    /// `Tn`, s, for the `·Tn` reading.
    pub tn_s: f64,
}

impl Conclusions {
    /// From curve points `(t, en, v)`.
    pub fn from_points(tn_s: f64, points: impl IntoIterator<Item = (f64, f64, f64)>) -> Option<Self> {
        let mut max_en = None::<(f64, f64)>;
        let mut max_v = None::<(f64, f64)>;
        let mut late = None::<f64>;
        for (t, en, v) in points {
            if !(t.is_finite() && en.is_finite() && v.is_finite()) {
                continue;
            }
            if max_en.is_none_or(|(m, _)| en.abs() > m) {
                max_en = Some((en.abs(), t));
            }
            if max_v.is_none_or(|(m, _)| v.abs() > m) {
                max_v = Some((v.abs(), t));
            }
            if t >= PAPER_LATE_S {
                late = Some(late.map_or(v.abs(), |m: f64| m.max(v.abs())));
            }
        }
        Some(Self { max_abs_en: max_en?, max_abs_v: max_v?, max_abs_v_late: late, tn_s })
    }

    /// Does `max |en| ≤ 1.2` hold (to the two digits printed)?
    pub fn position_claim_holds(&self) -> bool {
        self.max_abs_en.0 < PAPER_MAX_POSITION + 0.005
    }

    /// Does the rate claim hold read as printed (`|v|·Tn ≤ 0.13`)?
    pub fn rate_claim_holds_per_tn(&self) -> bool {
        self.max_abs_v.0 * self.tn_s <= PAPER_MAX_RATE
    }

    /// Does the rate claim hold read in `ΔUmax` per second (`|v| ≤ 0.13 s⁻¹`)?
    pub fn rate_claim_holds_per_second(&self) -> bool {
        self.max_abs_v.0 <= PAPER_MAX_RATE
    }

    /// Does "below 0.06 after 40 s" hold per second? `None` for tracking under 40 s.
    pub fn late_claim_holds_per_second(&self) -> Option<bool> {
        self.max_abs_v_late.map(|m| m < PAPER_LATE_RATE)
    }
}

/// The smallest `Tn` for which the rate claim holds per second: `sup |v| = 2π/Tn ≤ 0.13`.
pub fn tn_for_rate_claim_s() -> f64 {
    std::f64::consts::TAU / PAPER_MAX_RATE
}
