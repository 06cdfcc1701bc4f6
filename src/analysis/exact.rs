//! Exact error curves at the actual sample rate, for every estimator.
//!
//! By linearity the error of any estimator here splits into an SVME part and a
//! white-noise part. For a shape model the SVME part is the estimator's response to the
//! shape times `ΔUmax` (so its covariance is `σ_am²·e·eᵀ`); for the Gauss–Markov model
//! it is a covariance propagated with the process. The noise part is the covariance of
//! the estimator's response to white noise. Nothing here is sampled.
//!
//! Recursive filters: with `ε = x̂ − x` over the state `[U, U̇, β]` (see
//! `estimate::filter`), every event applies `ε ← (I − K·hᵀ)(Φ·ε − w) + K·n`, where `w`
//! is the SVME process innovation and `n` the measurement noise; the start is the
//! two-point estimate `ε_uv = G·(h·β + n)`, `ε_β = −β`.

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

use crate::estimate::EstimatorKind;
use crate::estimate::filter::{FilterDesign, Sym2, mul3, sandwich3, two_point_gain};
use crate::estimate::fixed_sample::Gram;
use crate::model::{Scenario, SvmeModel};

/// The error components after one sample. Sign convention: error = estimate − truth.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CurvePoint {
    /// Time of the last sample used, s.
    pub t_s: f64,
    /// SVME-induced position error at epoch 0 per unit `ΔUmax` (RMS per unit `σ_am` for Gauss–Markov).
    pub e0: f64,
    /// SVME-induced velocity error per unit `ΔUmax`, 1/s (RMS per unit `σ_am` for Gauss–Markov).
    pub v: f64,
    /// SVME-induced position error at `t_s` per unit `ΔUmax` (RMS per unit `σ_am` for Gauss–Markov).
    pub en: f64,
    /// SVME-induced covariance of (position at epoch 0, velocity), scaled by `σ_am²`.
    pub svme_psi0: Sym2,
    /// SVME-induced covariance of (position at `t_s`, velocity), scaled by `σ_am²`.
    pub svme_psin: Sym2,
    /// White-noise-induced covariance of (position at `t_s`, velocity).
    pub noise_psin: Sym2,
    /// The estimator's own reported covariance of (position at `t_s`, velocity).
    pub reported_psin: Sym2,
}

impl CurvePoint {
    /// Total covariance of (position at `t_s`, velocity): SVME + noise (they are independent).
    pub fn total_psin(&self) -> Sym2 {
        self.svme_psin.plus(&self.noise_psin)
    }

    /// White-noise-induced covariance of (position at epoch 0, velocity).
    pub fn noise_psi0(&self) -> Sym2 {
        self.noise_psin.to_epoch0(self.t_s)
    }

    /// Total covariance of (position at epoch 0, velocity).
    pub fn total_psi0(&self) -> Sym2 {
        self.svme_psi0.plus(&self.noise_psi0())
    }
}

/// Exact error curves of one estimator: a point per sample from the second on.
#[derive(Clone, Debug)]
pub struct ErrorCurves {
    /// The estimator.
    pub kind: EstimatorKind,
    /// One point per sample, from sample 1 (the first with an estimate).
    pub points: Vec<CurvePoint>,
}

/// Computes the exact curves of `kind` for a valid scenario.
pub fn exact_curves(s: &Scenario, kind: EstimatorKind) -> ErrorCurves {
    ErrorCurves { kind, points: points_of(s, kind, false) }
}

/// [`exact_curves`] of a recursive filter whose gains are already computed (`design`,
/// from the same scenario), or of the fixed sample (`None`).
pub fn exact_curves_with(s: &Scenario, kind: EstimatorKind, design: Option<&FilterDesign>) -> ErrorCurves {
    let points = match design {
        Some(d) => recursive_curves(s, d, false),
        None => fixed_sample_curves(s, false),
    };
    ErrorCurves { kind, points }
}

/// The exact error components of `kind` at the end of tracking (the last sample) only,
/// for a valid scenario: the same numbers as the last point of [`exact_curves`], without
/// building the whole curve.
pub fn exact_end_point(s: &Scenario, kind: EstimatorKind) -> Option<CurvePoint> {
    points_of(s, kind, true).pop()
}

fn points_of(s: &Scenario, kind: EstimatorKind, last_only: bool) -> Vec<CurvePoint> {
    match FilterDesign::new(s, kind) {
        Some(design) => recursive_curves(s, &design, last_only),
        None => fixed_sample_curves(s, last_only),
    }
}

fn finish(
    s: &Scenario,
    t_s: f64,
    shape_e: Option<(f64, f64)>,
    svme_n: Sym2,
    noise: Sym2,
    reported: Sym2,
) -> CurvePoint {
    let var = s.sigma_am * s.sigma_am;
    let psin_unit = match shape_e {
        Some((en, v)) => Sym2::outer(en, v),
        None => svme_n,
    };
    let psi0_unit = match shape_e {
        Some((en, v)) => Sym2::outer(en - v * t_s, v),
        None => psin_unit.to_epoch0(t_s),
    };
    let (e0, v, en) = match shape_e {
        Some((en, v)) => (en - v * t_s, v, en),
        None => (psi0_unit.p11.max(0.0).sqrt(), psin_unit.p22.max(0.0).sqrt(), psin_unit.p11.max(0.0).sqrt()),
    };
    CurvePoint {
        t_s,
        e0,
        v,
        en,
        svme_psi0: psi0_unit.scaled(var),
        svme_psin: psin_unit.scaled(var),
        noise_psin: noise,
        reported_psin: reported,
    }
}

fn recursive_curves(s: &Scenario, d: &FilterDesign, last_only: bool) -> Vec<CurvePoint> {
    let g = two_point_gain(d.dt_s);
    let [h0, h1] = d.h01;
    let var_n = s.sigma_n * s.sigma_n;
    let gm = s.svme == SvmeModel::GaussMarkov;

    // Start after the second sample.
    let e_uv = g * Vector2::new(h0, h1);
    let mut e = Vector3::new(e_uv[0], e_uv[1], -1.0);
    let mut c = Matrix3::zeros();
    if gm {
        let cov_b = Matrix2::new(h0 * h0, d.rho01 * h0 * h1, d.rho01 * h0 * h1, h1 * h1);
        let cuv = g * cov_b * g.transpose();
        let cross = -(g * Vector2::new(d.rho01 * h0, h1));
        c = Matrix3::new(
            cuv[(0, 0)],
            cuv[(0, 1)],
            cross[0],
            cuv[(1, 0)],
            cuv[(1, 1)],
            cross[1],
            cross[0],
            cross[1],
            1.0,
        );
    }
    let nuv = g * g.transpose() * var_n;
    let mut noise = Matrix3::zeros();
    noise.fixed_view_mut::<2, 2>(0, 0).copy_from(&nuv);

    let last = d.n_samples.saturating_sub(1);
    let mut out = Vec::with_capacity(if last_only { 1 } else { last });
    let shape_of = |e: &Vector3<f64>| if gm { None } else { Some((e[0], e[1])) };
    if !last_only || last == 1 {
        out.push(finish(s, s.t_s(1), shape_of(&e), Sym2::from_uv_block(&c), Sym2::from_uv_block(&noise), d.p1_filter));
    }
    for ev in &d.events {
        let f = Matrix3::new(1.0, ev.dt_s, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, ev.phi_bias);
        let a = Matrix3::identity() - ev.gain * ev.h.transpose();
        let af = mul3(&a, &f);
        let kkt = ev.gain * ev.gain.transpose();
        if gm {
            let mut pred = sandwich3(&f, &c);
            pred[(2, 2)] += 1.0 - ev.phi_bias * ev.phi_bias;
            c = sandwich3(&a, &pred);
        } else {
            e = af * e;
        }
        noise = sandwich3(&af, &noise) + kkt * ev.r_true;
        if ev.sample.is_some_and(|k| !last_only || k == last) {
            let pt = finish(s, ev.t_s, shape_of(&e), Sym2::from_uv_block(&c), Sym2::from_uv_block(&noise), ev.p_filter);
            out.push(pt);
        }
    }
    out
}

fn fixed_sample_curves(s: &Scenario, last_only: bool) -> Vec<CurvePoint> {
    let n = s.n_samples();
    let var_n = s.sigma_n * s.sigma_n;
    let r_design = s.design_r();
    let gm = s.svme == SvmeModel::GaussMarkov;
    let rho = s.svme.correlation(s.dt_s(), s.tn_s);
    let mut gram = Gram::default();
    let mut rhs = Vector2::zeros();
    // Gauss–Markov: S = Σᵢⱼ hᵢ hⱼᵀ ρ^|i−j| by a running sum, w = Σ_{i<n} ρ^{n−i} hᵢ.
    let mut big_s = Matrix2::zeros();
    let mut w = Vector2::zeros();
    let mut h_prev = Vector2::zeros();
    let mut out = Vec::with_capacity(if last_only { 1 } else { n.saturating_sub(1) });
    for i in 0..n {
        let t = s.t_s(i);
        let h = Vector2::new(1.0, t);
        gram.add(t);
        if gm {
            if i > 0 {
                w = (w + h_prev) * rho;
            }
            big_s += h * h.transpose() + w * h.transpose() + h * w.transpose();
            h_prev = h;
        } else {
            rhs += h * s.svme.shape(t, s.tn_s);
        }
        if i == 0 || (last_only && i + 1 < n) {
            continue;
        }
        let Some(inv) = gram.matrix().try_inverse() else {
            continue;
        };
        let to_now = Matrix2::new(1.0, t, 0.0, 1.0);
        let inv_now = to_now * inv * to_now.transpose();
        let noise = Sym2::from_matrix(&(inv_now * var_n));
        let reported = Sym2::from_matrix(&(inv_now * r_design));
        let pt = if gm {
            let cov0 = inv * big_s * inv;
            let covn = to_now * cov0 * to_now.transpose();
            finish(s, t, None, Sym2::from_matrix(&covn), noise, reported)
        } else {
            let theta = inv * rhs;
            finish(s, t, Some((theta[0] + theta[1] * t, theta[1])), Sym2::default(), noise, reported)
        };
        out.push(pt);
    }
    out
}
