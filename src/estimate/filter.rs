//! Recursive filters of a straight trajectory as gain schedules.
//!
//! Every recursive estimator here is a linear filter whose gains do not depend on the
//! data, so they are computed once per scenario ([`FilterDesign::new`]) and then applied
//! to any number of measurement streams ([`FilterDesign::run`], the Monte Carlo) or
//! propagated exactly (`analysis::exact`).
//!
//! State `x = [U, U̇, β]` at the time of an event, where `β` is the SVME state: the
//! amplitude `ΔUmax` of a shape model, or the Gauss–Markov process value. A measurement
//! of the target is `z = U + h_β(t)·β + noise` with `h_β = s(t)` (1 for Gauss–Markov);
//! a calibration measurement (reference target) is `z = h_β(t)·β + noise`. The plain
//! filters neither model nor estimate `β` (their gain has no `β` part and `β̂ ≡ 0`);
//! the consider filter models it but does not estimate it; the augmented filter
//! estimates it.
//!
//! Exact diffuse start: after the first two samples the unique unbiased estimate is the
//! two-point one, `Û = z₁`, `U̇̂ = (z₁ − z₀)/Δt`, `β̂ = 0` (two samples say nothing about
//! `β` when `U` and `U̇` are unknown), with the covariance of that estimate as the
//! filter's starting covariance. From the third sample on the filter is an ordinary
//! Kalman filter (Joseph-form update).

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

use super::EstimatorKind;
use crate::model::{Scenario, SvmeModel};

/// Symmetric 2 × 2 matrix `[[p11, p12], [p12, p22]]` (index 1 position, 2 velocity).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sym2 {
    /// Position variance.
    pub p11: f64,
    /// Position–velocity covariance.
    pub p12: f64,
    /// Velocity variance.
    pub p22: f64,
}

impl Sym2 {
    /// The upper-left 2 × 2 block of a 3 × 3 covariance (symmetrised; a variance that
    /// rounding pushed below zero is 0).
    pub fn from_uv_block(p: &Matrix3<f64>) -> Self {
        Self { p11: p[(0, 0)].max(0.0), p12: 0.5 * (p[(0, 1)] + p[(1, 0)]), p22: p[(1, 1)].max(0.0) }
    }

    /// From a 2 × 2 covariance (symmetrised; a variance that rounding pushed below zero is 0).
    pub fn from_matrix(p: &Matrix2<f64>) -> Self {
        Self { p11: p[(0, 0)].max(0.0), p12: 0.5 * (p[(0, 1)] + p[(1, 0)]), p22: p[(1, 1)].max(0.0) }
    }

    /// `v·vᵀ`.
    pub fn outer(a: f64, b: f64) -> Self {
        Self { p11: a * a, p12: a * b, p22: b * b }
    }

    /// As a 2 × 2 matrix.
    pub fn matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.p11, self.p12, self.p12, self.p22)
    }

    /// Every entry times `k`.
    pub fn scaled(&self, k: f64) -> Self {
        Self { p11: self.p11 * k, p12: self.p12 * k, p22: self.p22 * k }
    }

    /// Entry-wise sum.
    pub fn plus(&self, o: &Self) -> Self {
        Self { p11: self.p11 + o.p11, p12: self.p12 + o.p12, p22: self.p22 + o.p22 }
    }

    /// Moves the position entry from the current time `t_s` back to epoch 0:
    /// `[U(0), U̇] = [U(t) − t·U̇, U̇]`. A variance that rounding pushes below zero is 0.
    pub fn to_epoch0(&self, t_s: f64) -> Self {
        Self {
            p11: (self.p11 - 2.0 * t_s * self.p12 + t_s * t_s * self.p22).max(0.0),
            p12: self.p12 - t_s * self.p22,
            p22: self.p22,
        }
    }

    /// `eᵀ P⁻¹ e` for `e = (a, b)`; `None` when the matrix is not positive definite.
    pub fn quad_inverse(&self, a: f64, b: f64) -> Option<f64> {
        let det = self.p11 * self.p22 - self.p12 * self.p12;
        if !(det > 0.0 && self.p11 > 0.0) {
            return None;
        }
        Some((self.p22 * a * a - 2.0 * self.p12 * a * b + self.p11 * b * b) / det)
    }
}

/// One measurement event after the filter's start (the third sample on, and calibrations).
#[derive(Clone, Copy, Debug)]
pub struct Event {
    /// Time of the event, s.
    pub t_s: f64,
    /// Time since the previous event, s.
    pub dt_s: f64,
    /// The main sample index, or `None` for a calibration measurement.
    pub sample: Option<usize>,
    /// Measurement row of the true system: `[1, 0, h_β]` or `[0, 0, h_β]` (calibration).
    pub h: Vector3<f64>,
    /// True white-noise variance of this measurement, `u²`.
    pub r_true: f64,
    /// Transition of the SVME state over `dt_s`.
    pub phi_bias: f64,
    /// The filter's gain.
    pub gain: Vector3<f64>,
    /// The filter's own (reported) covariance of `[U, U̇]` after the update.
    pub p_filter: Sym2,
}

/// A recursive filter's gain schedule for one scenario.
#[derive(Clone, Debug)]
pub struct FilterDesign {
    /// Which filter.
    pub kind: EstimatorKind,
    /// Number of main samples.
    pub n_samples: usize,
    /// Sample interval, s.
    pub dt_s: f64,
    /// SVME state's measurement coefficients at the first two samples.
    pub h01: [f64; 2],
    /// Correlation of the SVME state between the first two samples.
    pub rho01: f64,
    /// The filter's reported `[U, U̇]` covariance after the second sample.
    pub p1_filter: Sym2,
    /// Events from the third sample on, in time order.
    pub events: Vec<Event>,
}

/// The two-point start: `[U(t₁), U̇] = G·[z₀, z₁]`.
pub fn two_point_gain(dt_s: f64) -> Matrix2<f64> {
    Matrix2::new(0.0, 1.0, -1.0 / dt_s, 1.0 / dt_s)
}

/// White-acceleration process noise over `dt_s` for density `q` (`u²/s³`).
fn q_uv(q: f64, dt_s: f64) -> Matrix2<f64> {
    let dt2 = dt_s * dt_s;
    Matrix2::new(dt2 * dt_s / 3.0, dt2 / 2.0, dt2 / 2.0, dt_s) * q
}

/// `a·b`, written out so that it is inlined and unrolled even where this crate is
/// optimised for size (the browser build), which nalgebra's generic product is not.
/// Same summation order as nalgebra's (over `k` = 0, 1, 2), so the same bits.
#[inline(always)]
pub fn mul3(a: &Matrix3<f64>, b: &Matrix3<f64>) -> Matrix3<f64> {
    let (a, b): ([[f64; 3]; 3], [[f64; 3]; 3]) = ((*a).into(), (*b).into()); // columns
    let mut out = [[0.0; 3]; 3];
    for (j, col) in out.iter_mut().enumerate() {
        for (i, x) in col.iter_mut().enumerate() {
            *x = a[0][i] * b[j][0] + a[1][i] * b[j][1] + a[2][i] * b[j][2];
        }
    }
    out.into()
}

/// `x·aᵀ`, written out like [`mul3`].
#[inline(always)]
pub fn mul3_bt(x: &Matrix3<f64>, a: &Matrix3<f64>) -> Matrix3<f64> {
    let (x, a): ([[f64; 3]; 3], [[f64; 3]; 3]) = ((*x).into(), (*a).into()); // columns
    let mut out = [[0.0; 3]; 3];
    for (j, col) in out.iter_mut().enumerate() {
        for (i, v) in col.iter_mut().enumerate() {
            *v = x[0][i] * a[0][j] + x[1][i] * a[1][j] + x[2][i] * a[2][j];
        }
    }
    out.into()
}

/// `a·p·aᵀ`.
#[inline(always)]
pub fn sandwich3(a: &Matrix3<f64>, p: &Matrix3<f64>) -> Matrix3<f64> {
    mul3_bt(&mul3(a, p), a)
}

fn transition(dt_s: f64, phi_bias: f64) -> Matrix3<f64> {
    Matrix3::new(1.0, dt_s, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, phi_bias)
}

struct Model {
    models_bias: bool,
    estimates_bias: bool,
    q: f64,
    freeze_at: Option<usize>,
}

fn model_of(kind: EstimatorKind, s: &Scenario) -> Option<Model> {
    let q = s.estimators.q;
    Some(match kind {
        EstimatorKind::FixedSample => return None,
        EstimatorKind::Recursive => Model { models_bias: false, estimates_bias: false, q: 0.0, freeze_at: None },
        EstimatorKind::MemoryLimited => {
            Model { models_bias: false, estimates_bias: false, q: 0.0, freeze_at: Some(s.estimators.n_max.max(2) - 1) }
        }
        EstimatorKind::Kalman => Model { models_bias: false, estimates_bias: false, q, freeze_at: None },
        EstimatorKind::Augmented => Model { models_bias: true, estimates_bias: true, q, freeze_at: None },
        EstimatorKind::Consider => Model { models_bias: true, estimates_bias: false, q, freeze_at: None },
    })
}

impl FilterDesign {
    /// Computes the gains of a recursive filter; `None` for the fixed sample, which is not recursive.
    ///
    /// The scenario must be valid ([`Scenario::validate`]).
    pub fn new(s: &Scenario, kind: EstimatorKind) -> Option<Self> {
        let m = model_of(kind, s)?;
        let n = s.n_samples();
        let dt = s.dt_s();
        let r = s.design_r();
        let var_am = s.sigma_am * s.sigma_am;
        let h0 = s.svme.shape(0.0, s.tn_s);
        let h1 = s.svme.shape(dt, s.tn_s);
        let rho01 = s.svme.correlation(dt, s.tn_s);
        let g = two_point_gain(dt);

        // The filter's covariance of its two-point start.
        let mut cd = Matrix2::new(r + m.q * dt * dt * dt / 3.0, 0.0, 0.0, r);
        let mut p = Matrix3::zeros();
        if m.models_bias {
            cd += Matrix2::new(h0 * h0, rho01 * h0 * h1, rho01 * h0 * h1, h1 * h1) * var_am;
            let c = -(g * Vector2::new(rho01 * h0, h1)) * var_am;
            p[(0, 2)] = c[0];
            p[(1, 2)] = c[1];
            p[(2, 0)] = c[0];
            p[(2, 1)] = c[1];
            p[(2, 2)] = var_am;
        }
        let puv = g * cd * g.transpose();
        p.fixed_view_mut::<2, 2>(0, 0).copy_from(&puv);
        let p1_filter = Sym2::from_uv_block(&p);

        // Merge the main samples (from the third) with the calibration measurements.
        let cal_times = if m.estimates_bias { s.calibration_times() } else { Vec::new() };
        let cal_r = s.estimators.calibration.map_or(1.0, |c| c.sigma * c.sigma);
        let mut events = Vec::with_capacity(n.saturating_sub(2) + cal_times.len());
        let mut next_cal = cal_times.iter().copied().peekable();
        let mut t_prev = dt;
        let mut frozen_gain: Option<Vector3<f64>> = None;
        let freeze_gain_at_1 = Vector3::new(1.0, 1.0 / dt, 0.0);
        for k in 2..n {
            let t_k = s.t_s(k);
            // Calibrations strictly before this sample.
            while let Some(tc) = next_cal.next_if(|&tc| tc < t_k) {
                let h = Vector3::new(0.0, 0.0, s.svme.shape(tc, s.tn_s));
                let ev = step(&mut p, &m, s, tc - t_prev, tc, None, h, cal_r, cal_r, None);
                events.push(ev);
                t_prev = tc;
            }
            let h = Vector3::new(1.0, 0.0, if m.models_bias { s.svme.shape(t_k, s.tn_s) } else { 0.0 });
            let fixed = match m.freeze_at {
                Some(1) => Some(freeze_gain_at_1),
                Some(f) if k > f => frozen_gain,
                _ => None,
            };
            let r_true = s.sigma_n * s.sigma_n;
            let mut ev = step(&mut p, &m, s, t_k - t_prev, t_k, Some(k), h, r, r_true, fixed);
            if m.freeze_at == Some(k) {
                frozen_gain = Some(ev.gain);
            }
            // The true measurement row always carries the SVME.
            ev.h[2] = s.svme.shape(t_k, s.tn_s);
            events.push(ev);
            t_prev = t_k;
        }
        Some(Self { kind, n_samples: n, dt_s: dt, h01: [h0, h1], rho01, p1_filter, events })
    }

    /// Runs the filter on one measurement stream: `z[i]` at the main samples, `z_cal`
    /// at the calibration times (in [`Scenario::calibration_times`] order).
    ///
    /// Returns the estimated `[U, U̇]` at every main sample from the second on (index 0
    /// of the result is sample 1).
    pub fn run(&self, z: &[f64], z_cal: &[f64]) -> Vec<[f64; 2]> {
        let mut out = Vec::with_capacity(self.n_samples.saturating_sub(1));
        let (Some(&z0), Some(&z1)) = (z.first(), z.get(1)) else {
            return out;
        };
        let mut x = Vector3::new(z1, (z1 - z0) / self.dt_s, 0.0);
        out.push([x[0], x[1]]);
        let mut cal = z_cal.iter();
        for ev in &self.events {
            let meas = match ev.sample {
                Some(k) => z.get(k),
                None => cal.next(),
            };
            let Some(&zk) = meas else { break };
            // x ← Φx + K(z − h·Φx), written out (see `mul3`); same bits as the matrix form.
            let xp = Vector3::new(x[0] + ev.dt_s * x[1], x[1], ev.phi_bias * x[2]);
            let innov = zk - (ev.h[0] * xp[0] + ev.h[1] * xp[1] + ev.h[2] * xp[2]);
            x = Vector3::new(xp[0] + ev.gain[0] * innov, xp[1] + ev.gain[1] * innov, xp[2] + ev.gain[2] * innov);
            if ev.sample.is_some() {
                out.push([x[0], x[1]]);
            }
        }
        out
    }
}

/// One predict–update step of the filter's covariance; returns the event.
#[allow(clippy::too_many_arguments)]
fn step(
    p: &mut Matrix3<f64>,
    m: &Model,
    s: &Scenario,
    dt_s: f64,
    t_s: f64,
    sample: Option<usize>,
    h_filter: Vector3<f64>,
    r_design: f64,
    r_true: f64,
    fixed_gain: Option<Vector3<f64>>,
) -> Event {
    let phi_bias = s.svme.transition(dt_s, s.tn_s);
    let f = transition(dt_s, phi_bias);
    let mut pp = sandwich3(&f, p);
    let quv = q_uv(m.q, dt_s);
    for i in 0..2 {
        for j in 0..2 {
            pp[(i, j)] += quv[(i, j)];
        }
    }
    if m.models_bias && s.svme == SvmeModel::GaussMarkov {
        pp[(2, 2)] += s.sigma_am * s.sigma_am * (1.0 - phi_bias * phi_bias);
    }
    let gain = fixed_gain.unwrap_or_else(|| {
        let ph = pp * h_filter;
        let innov_var = h_filter.dot(&ph) + r_design;
        let mut k = ph / innov_var;
        if !m.estimates_bias {
            k[2] = 0.0;
        }
        k
    });
    let a = Matrix3::identity() - gain * h_filter.transpose();
    let mut post = sandwich3(&a, &pp) + gain * gain.transpose() * r_design;
    post = (post + post.transpose()) * 0.5;
    *p = post;
    Event { t_s, dt_s, sample, h: h_filter, r_true, phi_bias, gain, p_filter: Sym2::from_uv_block(&post) }
}
