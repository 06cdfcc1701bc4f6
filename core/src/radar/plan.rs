//! The plan (x–y) picture of a radar scenario: true track, measured plots, estimated tracks,
//! Monte Carlo tracks and scatter, and error ellipses at a time cursor.
//!
//! Each channel's estimator is linear in its measurements, so the estimate is the estimate
//! of the noise-free truth (its *dynamic* error: a straight line fitted to a curved `r(t)`,
//! `β(t)`) plus the estimate of the measurement errors, whose covariance is the channel's
//! exact one. The ellipses are centred on the noise-free estimate and shaped by the
//! linearised conversion `Σ_xy = J·diag(σ_r², σ_β²)·Jᵀ`, `J = ∂(x, y)/∂(r, β)` at that
//! estimate.

use super::{RadarScenario, Which};
use crate::analysis::exact::exact_curves_with;
use crate::estimate::filter::{FilterDesign, Sym2};
use crate::estimate::{EstimatorKind, fixed_sample};
use crate::model::track::simulate;

/// Cartesian position from range (m) and azimuth (mrad).
pub fn to_xy(r_m: f64, b_mrad: f64) -> [f64; 2] {
    let b = b_mrad * 1e-3;
    [r_m * libm::sin(b), r_m * libm::cos(b)]
}

/// `J·diag(var_r, var_b)·Jᵀ` at `(r, β)`: the linearised Cartesian covariance of independent
/// range (m²) and azimuth (mrad²) errors, m².
pub fn linearised_cov(r_m: f64, b_mrad: f64, var_r: f64, var_b_mrad: f64) -> Sym2 {
    let b = b_mrad * 1e-3;
    let var_b = var_b_mrad * 1e-6;
    let (s, c) = (libm::sin(b), libm::cos(b));
    // Rows of J: ∂x = (sin β, r cos β), ∂y = (cos β, −r sin β).
    let (jxr, jxb, jyr, jyb) = (s, r_m * c, c, -r_m * s);
    Sym2 {
        p11: jxr * jxr * var_r + jxb * jxb * var_b,
        p12: jxr * jyr * var_r + jxb * jyb * var_b,
        p22: jyr * jyr * var_r + jyb * jyb * var_b,
    }
}

/// Points of the `k`-sigma ellipse of covariance `p` around `centre` (closed: the first
/// point is repeated at the end).
pub fn ellipse(centre: [f64; 2], p: &Sym2, k: f64, points: usize) -> Vec<[f64; 2]> {
    // Cholesky factor L with L·Lᵀ = P maps the unit circle onto the 1-sigma ellipse.
    let l11 = p.p11.max(0.0).sqrt();
    let l21 = if l11 > 0.0 { p.p12 / l11 } else { 0.0 };
    let l22 = (p.p22 - l21 * l21).max(0.0).sqrt();
    (0..=points)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / points as f64;
            // Exactly closed: the last point is the first.
            let a = if i == points { 0.0 } else { a };
            let (u, v) = (k * libm::cos(a), k * libm::sin(a));
            [centre[0] + l11 * u, centre[1] + l21 * u + l22 * v]
        })
        .collect()
}

/// An estimator for both channels: the gain schedules, computed once.
#[derive(Clone, Debug)]
pub struct PlanEstimator {
    /// Which estimator.
    pub kind: EstimatorKind,
    range: Option<FilterDesign>,
    azimuth: Option<FilterDesign>,
}

impl PlanEstimator {
    /// The estimator of `kind` for a valid scenario.
    pub fn new(rs: &RadarScenario, kind: EstimatorKind) -> Self {
        let range = FilterDesign::new(&rs.channel_scenario(Which::Range), kind);
        let azimuth = FilterDesign::new(&rs.channel_scenario(Which::Azimuth), kind);
        Self { kind, range, azimuth }
    }

    /// A channel's gain schedule (`None` for the fixed sample).
    fn design(&self, which: Which) -> Option<&FilterDesign> {
        match which {
            Which::Range => self.range.as_ref(),
            Which::Azimuth => self.azimuth.as_ref(),
        }
    }

    fn channel(&self, which: Which, t_s: &[f64], z: &[f64]) -> Vec<[f64; 2]> {
        match self.design(which) {
            Some(d) => d.run(z, &[]),
            None => fixed_sample::run(t_s, z),
        }
    }

    /// The estimated positions (from the second revisit on) from range and azimuth measurements.
    pub fn track(&self, t_s: &[f64], z_r: &[f64], z_b: &[f64]) -> Vec<[f64; 2]> {
        let r = self.channel(Which::Range, t_s, z_r);
        let b = self.channel(Which::Azimuth, t_s, z_b);
        r.iter().zip(&b).map(|(r, b)| to_xy(r[0], b[0])).collect()
    }
}

/// Measurements of one run: `(times, range m, azimuth mrad)`. Each channel's SVME and noise
/// come from the core's simulation of that channel (its own stream), added to the truth.
pub fn measurements(rs: &RadarScenario, run: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let tr = simulate(&rs.channel_scenario(Which::Range), run);
    let tb = simulate(&rs.channel_scenario(Which::Azimuth), run);
    let mut z_r = Vec::with_capacity(tr.t_s.len());
    let mut z_b = Vec::with_capacity(tr.t_s.len());
    for (i, &t) in tr.t_s.iter().enumerate() {
        let (r, b) = rs.range_azimuth(t);
        z_r.push(r + (tr.z[i] - tr.truth[i]));
        z_b.push(b + (tb.z[i] - tb.truth[i]));
    }
    (tr.t_s, z_r, z_b)
}

/// The linearised error ellipse of an estimator at one revisit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlanEllipse {
    /// Revisit time, s.
    pub t_s: f64,
    /// The estimate with no measurement error (truth + dynamic error), m.
    pub centre: [f64; 2],
    /// True position, m.
    pub truth: [f64; 2],
    /// Cartesian covariance from the SVME of both channels, m².
    pub svme: Sym2,
    /// From the white noise of both channels, m².
    pub noise: Sym2,
    /// Total, m².
    pub total: Sym2,
}

/// The exact ellipse of `est` at revisit `k` (1 … n − 1) of a valid scenario.
pub fn ellipse_at(rs: &RadarScenario, est: &PlanEstimator, k: usize) -> PlanEllipse {
    let n = rs.n_samples();
    let k = k.clamp(1, n.saturating_sub(1).max(1));
    let t_s: Vec<f64> = (0..n).map(|i| rs.t_s(i)).collect();
    let (r_true, b_true): (Vec<f64>, Vec<f64>) = t_s.iter().map(|&t| rs.range_azimuth(t)).unzip();
    // The noise-free estimates: the centre, and the point the conversion is linearised
    // at (the errors spread around the estimate, not around the truth; they differ by the
    // dynamic error, which for a crossing target is a large part of the range).
    let free_r = est.channel(Which::Range, &t_s, &r_true).get(k - 1).map_or(r_true[k], |x| x[0]);
    let free_b = est.channel(Which::Azimuth, &t_s, &b_true).get(k - 1).map_or(b_true[k], |x| x[0]);
    let centre = to_xy(free_r, free_b);
    let point = |which: Which| {
        let s = rs.channel_scenario(which);
        exact_curves_with(&s, est.kind, est.design(which)).points.get(k - 1).copied().unwrap_or_default()
    };
    let (pr, pb) = (point(Which::Range), point(Which::Azimuth));
    let svme = linearised_cov(free_r, free_b, pr.svme_psin.p11, pb.svme_psin.p11);
    let noise = linearised_cov(free_r, free_b, pr.noise_psin.p11, pb.noise_psin.p11);
    let truth = to_xy(r_true[k], b_true[k]);
    PlanEllipse { t_s: t_s[k], centre, truth, svme, noise, total: svme.plus(&noise) }
}

/// Everything the plan view and `svme-lab plan` show.
#[derive(Clone, Debug, Default)]
pub struct Plan {
    /// Revisit times, s.
    pub t_s: Vec<f64>,
    /// True positions at the revisits, m.
    pub truth: Vec<[f64; 2]>,
    /// Measured plots of run 0 (range and azimuth converted), m.
    pub plots: Vec<[f64; 2]>,
    /// Estimated tracks of run 0, from the second revisit on, m.
    pub tracks: Vec<(EstimatorKind, Vec<[f64; 2]>)>,
    /// Other runs' tracks of the ellipse estimator, m.
    pub faded: Vec<Vec<[f64; 2]>>,
    /// The ellipse at the cursor.
    pub ellipse: PlanEllipse,
    /// Estimates of the ellipse estimator at the cursor over the Monte Carlo runs, m.
    pub scatter: Vec<[f64; 2]>,
}

/// Computes the plan of a valid scenario: tracks of `kinds` on run 0, the ellipse of
/// `ellipse_kind` at the revisit nearest `cursor_s`, `faded` other tracks, `runs` Monte Carlo
/// estimates at the cursor.
pub fn plan(
    rs: &RadarScenario,
    kinds: &[EstimatorKind],
    ellipse_kind: EstimatorKind,
    cursor_s: f64,
    faded: usize,
    runs: usize,
) -> Plan {
    let n = rs.n_samples();
    let k = ((cursor_s * rs.rate_hz).round().max(1.0) as usize).min(n.saturating_sub(1).max(1));
    let (t_s, z_r, z_b) = measurements(rs, 0);
    let truth = t_s.iter().map(|&t| rs.position(t)).map(|(x, y)| [x, y]).collect();
    let plots = z_r.iter().zip(&z_b).map(|(&r, &b)| to_xy(r, b)).collect();
    let tracks = kinds.iter().map(|&kind| (kind, PlanEstimator::new(rs, kind).track(&t_s, &z_r, &z_b))).collect();
    let est = PlanEstimator::new(rs, ellipse_kind);
    let ellipse = ellipse_at(rs, &est, k);
    let faded = (1..=faded as u64)
        .map(|run| {
            let (t, r, b) = measurements(rs, run);
            est.track(&t, &r, &b)
        })
        .collect();
    let scatter = (0..runs as u64)
        .filter_map(|run| {
            let (t, r, b) = measurements(rs, run);
            est.track(&t, &r, &b).get(k - 1).copied()
        })
        .collect();
    Plan { t_s, truth, plots, tracks, faded, ellipse, scatter }
}
