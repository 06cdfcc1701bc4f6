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
use super::ud::Ud3;
use crate::model::{SampleShapes, Scenario, SvmeModel};

pub(crate) mod lanes;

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

impl Event {
    /// The filter's state `x = [U, U̇, β]` after this event's measurement `z_u`:
    /// `x ← Φx + K(z − h·Φx)`, written out (see [`mul3`]); same bits as the matrix form.
    #[inline(always)]
    pub fn update(&self, x: &Vector3<f64>, z_u: f64) -> Vector3<f64> {
        let xp = Vector3::new(x[0] + self.dt_s * x[1], x[1], self.phi_bias * x[2]);
        let innov = z_u - (self.h[0] * xp[0] + self.h[1] * xp[1] + self.h[2] * xp[2]);
        Vector3::new(xp[0] + self.gain[0] * innov, xp[1] + self.gain[1] * innov, xp[2] + self.gain[2] * innov)
    }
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
    /// Events from the third sample on, in time order (empty when `multi` holds the design).
    pub events: Vec<Event>,
    /// The design of a scenario with several error sources (or one that is not of the four
    /// classic models, or unmodelled): [`FilterDesign::run`] and the exact curves use it.
    pub multi: Option<std::sync::Arc<super::multi::MultiDesign>>,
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

/// How a filter design propagates its covariance.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CovarianceForm {
    /// Bierman–Thornton `U·D·Uᵀ` factors ([`super::ud`]): the default, accurate when the
    /// SVME's variance exceeds the noise's by many orders of magnitude.
    #[default]
    SquareRoot,
    /// The plain Joseph-form update of the full covariance, kept as a test oracle.
    Plain,
}

/// What a recursive filter models: the SVME state(s), whether it estimates them, its
/// process noise, when its gains freeze.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Model {
    pub(crate) models_bias: bool,
    pub(crate) estimates_bias: bool,
    pub(crate) q: f64,
    pub(crate) freeze_at: Option<usize>,
}

impl Model {
    /// The same model with a freeze that never takes effect removed: the gains freeze
    /// after sample `f` only when a sample follows it (`f + 1 < n`).
    fn effective(self, n_samples: usize) -> Self {
        Self { freeze_at: self.freeze_at.filter(|&f| f + 1 < n_samples), ..self }
    }
}

/// Whether `a` and `b` are the same filter in the valid scenario `s`. Two recursive
/// filters are the same filter when they model the same: at `q = 0` the Kalman filter is
/// the growing-memory filter, and a memory-limited filter whose gains would freeze at or
/// after the last sample never freezes. Every computation takes a filter from its model
/// alone ([`model_of`]), so the two give the same gains, curves, conditioning, track
/// estimates and Monte Carlo, bit for bit (`tests/same_filter.rs`). The fixed sample is
/// no recursive filter: `false` for it.
pub fn same_filter(a: EstimatorKind, b: EstimatorKind, s: &Scenario) -> bool {
    let n = s.n_samples();
    match (model_of(a, s), model_of(b, s)) {
        (Some(ma), Some(mb)) => ma.effective(n) == mb.effective(n),
        _ => false,
    }
}

/// The first estimator in [`EstimatorKind::ALL`] order that is the [`same_filter`] as
/// `kind` in `s` (`None` when there is none before it).
pub fn same_filter_as(kind: EstimatorKind, s: &Scenario) -> Option<EstimatorKind> {
    EstimatorKind::ALL.into_iter().take_while(|&k| k != kind).find(|&k| same_filter(k, kind, s))
}

pub(crate) fn model_of(kind: EstimatorKind, s: &Scenario) -> Option<Model> {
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

/// The filter's covariance, in units of its design variance (see [`DesignSteps`]).
#[derive(Clone, Copy, Debug)]
enum Cov {
    /// State order `[β, U, U̇]`.
    Ud(Ud3),
    /// State order `[U, U̇, β]`.
    Plain(Matrix3<f64>),
}

/// Calibration times generated one at a time: `j / rate` for `j = 1 … count`, only those
/// after the second main sample (the same times as [`Scenario::calibration_times`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct CalClock {
    pub(crate) rate_hz: f64,
    pub(crate) next_j: usize,
    pub(crate) count: usize,
    pub(crate) t_start: f64,
}

impl CalClock {
    /// The calibrations of a scenario used by a filter that estimates the SVME (`None`
    /// without calibration): `j / rate` after the second sample, up to the last one.
    pub(crate) fn of(s: &Scenario) -> Option<Self> {
        let c = s.estimators.calibration?;
        let n = s.n_samples();
        let t_end = s.t_s(n - 1);
        let count = (t_end * c.rate_hz + 1e-9).floor() as usize;
        // Calibrations after the last sample are never used.
        let count = (1..=count).rev().find(|&j| j as f64 / c.rate_hz <= t_end).unwrap_or(0);
        Some(Self { rate_hz: c.rate_hz, next_j: 1, count, t_start: s.t_s(1) })
    }

    pub(crate) fn peek(&mut self) -> Option<f64> {
        while self.next_j <= self.count {
            let t = self.next_j as f64 / self.rate_hz;
            if t > self.t_start {
                return Some(t);
            }
            self.next_j += 1;
        }
        None
    }
}

/// The design's variance unit `r·r_factor`, `u²` (`r = σ_n²`, or 1 when `σ_n = 0`).
fn design_unit(s: &Scenario, r_factor: f64) -> f64 {
    let sd = if s.sigma_n > 0.0 { s.sigma_n } else { 1.0 };
    sd * sd * r_factor
}

/// A filter design computed one event at a time, in constant memory: an iterator over the
/// [`Event`]s of [`FilterDesign::events`], with the design's start in [`DesignSteps::start`].
///
/// The design works in units of its own measurement variance `r` (`σ_n²`, or 1 when
/// `σ_n = 0`): the gains depend only on the ratios `σ_am²/r`, `q/r` and `σ_cal²/r`, so a
/// σ of `1e-200` or `1e200` gives the same gains as a σ of 1 (no under- or overflow).
#[derive(Clone, Debug)]
pub struct DesignSteps {
    s: Scenario,
    m: Model,
    cov: Cov,
    n: usize,
    k: usize,
    t_prev: f64,
    /// The design's variance unit `r`, `u²`.
    unit: f64,
    var_am_hat: f64,
    q_hat: f64,
    cal_r: f64,
    cal_r_hat: f64,
    cal: Option<CalClock>,
    frozen_gain: Option<Vector3<f64>>,
    shapes: SampleShapes,
    /// The last `(Δt, transition)` computed: steps between samples repeat a few values of
    /// `Δt` (`k/rate − (k−1)/rate` to within ulps), and a Gauss–Markov transition is an `exp`.
    last_transition: (f64, f64),
    /// The design's start (after the second sample).
    pub start: DesignStart,
}

/// A filter's state after its two-point start (the second sample).
#[derive(Clone, Copy, Debug)]
pub struct DesignStart {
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
}

impl DesignSteps {
    /// Starts the design of a recursive filter for a valid scenario; `None` for the fixed sample.
    ///
    /// `r_factor` multiplies the design variance (1 for the filter itself; the
    /// conditioning monitor designs a second filter at `1 + δ`).
    pub fn new(s: &Scenario, kind: EstimatorKind, form: CovarianceForm, r_factor: f64) -> Option<Self> {
        let m = model_of(kind, s)?;
        let n = s.n_samples();
        let dt = s.dt_s();
        // Ratios first, squares after: σ_n² alone may underflow (σ_n = 1e-200).
        let sd = if s.sigma_n > 0.0 { s.sigma_n } else { 1.0 };
        let unit = design_unit(s, r_factor);
        let var_am_hat = (s.sigma_am / sd) * (s.sigma_am / sd) / r_factor;
        let q_hat = m.q / sd / sd / r_factor;
        let cal_r_hat = s.estimators.calibration.map_or(1.0, |c| (c.sigma / sd) * (c.sigma / sd) / r_factor);
        let h0 = s.svme.shape(0.0, s.tn_s);
        let h1 = s.svme.shape(dt, s.tn_s);
        let rho01 = s.svme.correlation(dt, s.tn_s);
        let g = two_point_gain(dt);
        // The start's error `ε = [U, U̇, β]` is a sum of independent sources: the two noises
        // (variances 1 + q·Δt³/3 and 1, in units of r) through the two-point gain, and
        // the SVME state (β₁, and for Gauss–Markov its innovation since β₀).
        let n0_var = 1.0 + q_hat * dt * dt * dt / 3.0;
        let mut sources: Vec<(f64, [f64; 3])> =
            vec![(n0_var, [g[(0, 0)], g[(1, 0)], 0.0]), (1.0, [g[(0, 1)], g[(1, 1)], 0.0])];
        if m.models_bias {
            let a = g * Vector2::new(rho01 * h0, h1);
            sources.push((var_am_hat, [a[0], a[1], -1.0]));
            let w = g * Vector2::new(h0 * (1.0 - rho01 * rho01).max(0.0).sqrt(), 0.0);
            sources.push((var_am_hat, [w[0], w[1], 0.0]));
        }
        let cov = match form {
            CovarianceForm::SquareRoot => {
                let mut ud = Ud3::default();
                for (c, a) in &sources {
                    ud.rank_one(*c, [a[2], a[0], a[1]]);
                }
                Cov::Ud(ud)
            }
            CovarianceForm::Plain => {
                // The plain start, as the filter always computed it.
                let mut cd = Matrix2::new(n0_var, 0.0, 0.0, 1.0);
                let mut p = Matrix3::zeros();
                if m.models_bias {
                    cd += Matrix2::new(h0 * h0, rho01 * h0 * h1, rho01 * h0 * h1, h1 * h1) * var_am_hat;
                    let c = -(g * Vector2::new(rho01 * h0, h1)) * var_am_hat;
                    p[(0, 2)] = c[0];
                    p[(1, 2)] = c[1];
                    p[(2, 0)] = c[0];
                    p[(2, 1)] = c[1];
                    p[(2, 2)] = var_am_hat;
                }
                let puv = g * cd * g.transpose();
                p.fixed_view_mut::<2, 2>(0, 0).copy_from(&puv);
                Cov::Plain(p)
            }
        };
        let cal = if m.estimates_bias { CalClock::of(s) } else { None };
        let cal_r = s.estimators.calibration.map_or(1.0, |c| c.sigma * c.sigma);
        let mut steps = Self {
            s: s.clone(),
            m,
            cov,
            n,
            k: 2,
            t_prev: dt,
            unit,
            var_am_hat,
            q_hat,
            cal_r,
            cal_r_hat,
            cal,
            frozen_gain: None,
            shapes: SampleShapes::default(),
            last_transition: (f64::NAN, f64::NAN),
            start: DesignStart { kind, n_samples: n, dt_s: dt, h01: [h0, h1], rho01, p1_filter: Sym2::default() },
        };
        steps.start.p1_filter = steps.p_filter();
        Some(steps)
    }

    /// Reads the SVME shape at the main samples from `shapes` (of the same scenario)
    /// instead of evaluating it: the same events.
    pub fn set_shapes(&mut self, shapes: SampleShapes) {
        self.shapes = shapes;
    }

    /// Whether the design at any `r_factor` has the same gains, bit for bit, and its
    /// covariance differs only by its unit ([`DesignSteps::p_filter_at`]): a plain filter
    /// without process noise. Its covariance in units of `r` starts from the two noises of
    /// variance 1 and takes no ratio of variances, so `r` never enters it.
    pub(crate) fn is_scale_free(&self) -> bool {
        !self.m.models_bias && self.q_hat == 0.0 && matches!(self.cov, Cov::Ud(_))
    }

    /// The `[U, U̇]` covariance of a [scale-free](DesignSteps::is_scale_free) design at
    /// `r·r_factor` after the same events, `u²`: the same bits as that design's own.
    pub(crate) fn p_filter_at(&self, r_factor: f64) -> Sym2 {
        self.p_filter_in(design_unit(&self.s, r_factor))
    }

    /// [`DesignStart::p1_filter`] of the same design at `r·r_factor` (see
    /// [`DesignSteps::p_filter_at`]); only before the first event.
    pub(crate) fn start_p_filter_at(&self, r_factor: f64) -> Sym2 {
        debug_assert_eq!(self.k, 2, "the start's covariance is only known before the first event");
        self.p_filter_at(r_factor)
    }

    /// The filter's current `[U, U̇]` covariance, `u²`.
    fn p_filter(&self) -> Sym2 {
        self.p_filter_in(self.unit)
    }

    /// The filter's current `[U, U̇]` covariance in a variance unit `unit`.
    fn p_filter_in(&self, unit: f64) -> Sym2 {
        match &self.cov {
            Cov::Ud(ud) => {
                // The [U, U̇] block of U·D·Uᵀ (factor indices 1, 2): P₁₁ = D₁ + U₁₂²·D₂, P₁₂ = U₁₂·D₂, P₂₂ = D₂.
                let (u12, d1, d2) = (ud.u[2], ud.d[1], ud.d[2]);
                Sym2 { p11: (d1 + u12 * u12 * d2).max(0.0), p12: u12 * d2, p22: d2.max(0.0) }.scaled(unit)
            }
            Cov::Plain(p) => Sym2::from_uv_block(p).scaled(unit),
        }
    }

    /// The SVME state's transition over `dt_s` ([`SvmeModel::transition`]), computed once
    /// for a step and its event, and again only when `dt_s` changes: the same bits.
    fn transition(&mut self, dt_s: f64) -> f64 {
        let (dt_last, phi_last) = self.last_transition;
        if dt_s == dt_last {
            return phi_last;
        }
        let phi = self.s.svme.transition(dt_s, self.s.tn_s);
        self.last_transition = (dt_s, phi);
        phi
    }

    /// One predict–update step of the covariance over `dt_s` (the SVME state's transition
    /// `phi_bias` over it, [`SvmeModel::transition`]) with measurement row `h` (state order
    /// `[U, U̇, β]`) and variance `r_hat` (in units of the design's `r`); returns the gain.
    fn step(
        &mut self,
        dt_s: f64,
        phi_bias: f64,
        h: Vector3<f64>,
        r_hat: f64,
        fixed_gain: Option<Vector3<f64>>,
    ) -> Vector3<f64> {
        let s = &self.s;
        let m = self.m;
        let gm_var = if m.models_bias && s.svme == SvmeModel::GaussMarkov {
            self.var_am_hat * (1.0 - phi_bias * phi_bias)
        } else {
            0.0
        };
        let q_hat = self.q_hat;
        match &mut self.cov {
            Cov::Ud(ud) if !m.models_bias => {
                // The plain filters: no SVME state in the factor (its entries stay exact
                // zeros), measurement of U alone. The generic steps below without those
                // zero terms: the same bits (tested in `ud`), half the work.
                ud.u[2] += dt_s;
                if q_hat > 0.0 {
                    ud.rank_one_uv(q_hat * dt_s * dt_s * dt_s / 12.0, 1.0, 0.0);
                    ud.rank_one_uv(q_hat * dt_s, 0.5 * dt_s, 1.0);
                }
                let ([k0, k1], innov_var) = ud.update_u(r_hat);
                let gain = fixed_gain.unwrap_or(Vector3::new(k0, k1, 0.0));
                let (dk0, dk1) = (gain[0] - k0, gain[1] - k1);
                if dk0 != 0.0 || dk1 != 0.0 {
                    ud.rank_one_uv(innov_var, dk0, dk1);
                }
                gain
            }
            Cov::Ud(ud) => {
                ud.predict(dt_s, phi_bias);
                if q_hat > 0.0 {
                    // Q = q·[[Δt³/3, Δt²/2], [Δt²/2, Δt]] = q·Δt³/12·e_U·e_Uᵀ + q·Δt·a·aᵀ, a = [Δt/2, 1].
                    ud.rank_one(q_hat * dt_s * dt_s * dt_s / 12.0, [0.0, 1.0, 0.0]);
                    ud.rank_one(q_hat * dt_s, [0.0, 0.5 * dt_s, 1.0]);
                }
                // Adding to β's variance only: β is the factor's first state, so only D₀ changes.
                ud.d[0] += gm_var;
                let (k_opt, innov_var) = ud.update([h[2], h[0], h[1]], r_hat);
                let k_opt = Vector3::new(k_opt[1], k_opt[2], k_opt[0]);
                // Any other gain K: the Joseph form equals the optimal update plus
                // (K − K_opt)·S·(K − K_opt)ᵀ, a rank-one update.
                let gain = match fixed_gain {
                    Some(k) => k,
                    None if m.estimates_bias => k_opt,
                    None => Vector3::new(k_opt[0], k_opt[1], 0.0),
                };
                let dk = gain - k_opt;
                if dk[0] == 0.0 && dk[1] == 0.0 {
                    // The consider filter: a β part alone.
                    if dk[2] != 0.0 {
                        ud.rank_one_bias(innov_var, dk[2]);
                    }
                } else {
                    ud.rank_one(innov_var, [dk[2], dk[0], dk[1]]);
                }
                gain
            }
            Cov::Plain(p) => {
                let f = transition(dt_s, phi_bias);
                let mut pp = sandwich3(&f, p);
                let quv = q_uv(q_hat, dt_s);
                for i in 0..2 {
                    for j in 0..2 {
                        pp[(i, j)] += quv[(i, j)];
                    }
                }
                pp[(2, 2)] += gm_var;
                let gain = fixed_gain.unwrap_or_else(|| {
                    let ph = pp * h;
                    let innov_var = h.dot(&ph) + r_hat;
                    let mut k = ph / innov_var;
                    if !m.estimates_bias {
                        k[2] = 0.0;
                    }
                    k
                });
                let a = Matrix3::identity() - gain * h.transpose();
                let post = sandwich3(&a, &pp) + gain * gain.transpose() * r_hat;
                *p = (post + post.transpose()) * 0.5;
                gain
            }
        }
    }
}

impl Iterator for DesignSteps {
    type Item = Event;

    fn next(&mut self) -> Option<Event> {
        if self.k >= self.n {
            return None;
        }
        let k = self.k;
        let t_k = self.s.t_s(k);
        // A calibration strictly before this sample comes first.
        if let Some(clock) = self.cal.as_mut()
            && let Some(tc) = clock.peek()
            && tc < t_k
        {
            clock.next_j += 1;
            let h = Vector3::new(0.0, 0.0, self.s.svme.shape(tc, self.s.tn_s));
            let dt_s = tc - self.t_prev;
            let r_hat = self.cal_r_hat;
            let phi_bias = self.transition(dt_s);
            let gain = self.step(dt_s, phi_bias, h, r_hat, None);
            self.t_prev = tc;
            return Some(Event {
                t_s: tc,
                dt_s,
                sample: None,
                h,
                r_true: self.cal_r,
                phi_bias,
                gain,
                p_filter: self.p_filter(),
            });
        }
        let s = &self.s;
        let shape = self.shapes.at(s, k, t_k);
        let h = Vector3::new(1.0, 0.0, if self.m.models_bias { shape } else { 0.0 });
        let dt = s.dt_s();
        let fixed = match self.m.freeze_at {
            Some(1) => Some(Vector3::new(1.0, 1.0 / dt, 0.0)),
            Some(f) if k > f => self.frozen_gain,
            _ => None,
        };
        let dt_s = t_k - self.t_prev;
        let phi_bias = self.transition(dt_s);
        let s = &self.s;
        let r_true = s.sigma_n * s.sigma_n;
        let gain = self.step(dt_s, phi_bias, h, 1.0, fixed);
        if self.m.freeze_at == Some(k) {
            self.frozen_gain = Some(gain);
        }
        self.t_prev = t_k;
        self.k += 1;
        // The true measurement row always carries the SVME.
        let h_true = Vector3::new(1.0, 0.0, shape);
        Some(Event { t_s: t_k, dt_s, sample: Some(k), h: h_true, r_true, phi_bias, gain, p_filter: self.p_filter() })
    }
}

impl FilterDesign {
    /// Computes the gains of a recursive filter (square-root form); `None` for the fixed
    /// sample, which is not recursive.
    ///
    /// The scenario must be valid ([`Scenario::validate`]).
    pub fn new(s: &Scenario, kind: EstimatorKind) -> Option<Self> {
        Self::with_form(s, kind, CovarianceForm::SquareRoot)
    }

    /// [`FilterDesign::new`] with a chosen covariance form.
    pub fn with_form(s: &Scenario, kind: EstimatorKind, form: CovarianceForm) -> Option<Self> {
        if !s.is_single_source() {
            let m = super::multi::MultiDesign::new(s, kind)?;
            return Some(Self {
                kind,
                n_samples: m.start.n_samples,
                dt_s: m.start.dt_s,
                h01: [0.0; 2],
                rho01: 1.0,
                p1_filter: m.start.p1_filter,
                events: Vec::new(),
                multi: Some(std::sync::Arc::new(m)),
            });
        }
        let steps = DesignSteps::new(s, kind, form, 1.0)?;
        let st = steps.start;
        let cal = s.estimators.calibration.map_or(0, |c| (c.rate_hz * s.t_max_s) as usize + 1);
        let mut events =
            Vec::with_capacity(st.n_samples.saturating_sub(2) + if kind == EstimatorKind::Augmented { cal } else { 0 });
        events.extend(steps);
        Some(Self {
            kind,
            n_samples: st.n_samples,
            dt_s: st.dt_s,
            h01: st.h01,
            rho01: st.rho01,
            p1_filter: st.p1_filter,
            events,
            multi: None,
        })
    }

    /// The design's start (after the second sample).
    pub fn start(&self) -> DesignStart {
        DesignStart {
            kind: self.kind,
            n_samples: self.n_samples,
            dt_s: self.dt_s,
            h01: self.h01,
            rho01: self.rho01,
            p1_filter: self.p1_filter,
        }
    }

    /// [`FilterDesign::run`] on several measurement streams `(z, z_cal)` in one pass over
    /// the gains (a long track's schedule is read from memory once, not once per track);
    /// each result has the same bits as `run` on its stream.
    pub fn run_many(&self, streams: &[(&[f64], &[f64])]) -> Vec<Vec<[f64; 2]>> {
        if let Some(m) = &self.multi {
            return streams.iter().map(|(z, z_cal)| m.run(z, z_cal)).collect();
        }
        let mut runner = TrackRunner::new(self.dt_s, self.n_samples, streams);
        for ev in &self.events {
            runner.apply(ev);
        }
        runner.finish()
    }

    /// Runs the filter on one measurement stream: `z[i]` at the main samples, `z_cal`
    /// at the calibration times (in [`Scenario::calibration_times`] order).
    ///
    /// Returns the estimated `[U, U̇]` at every main sample from the second on (index 0
    /// of the result is sample 1).
    pub fn run(&self, z: &[f64], z_cal: &[f64]) -> Vec<[f64; 2]> {
        self.run_many(&[(z, z_cal)]).pop().unwrap_or_default()
    }
}

/// Measurement streams `(z, z_cal)` run through a single-source filter's events one at a
/// time, as the events are computed ([`DesignSteps`]) or read ([`FilterDesign::events`]):
/// the estimates of [`FilterDesign::run`], with the same bits.
#[derive(Clone, Debug)]
pub struct TrackRunner<'a> {
    streams: Vec<(&'a [f64], &'a [f64])>,
    /// A stream of fewer than two samples gives no estimate at all; one that ends early stops.
    live: Vec<bool>,
    x: Vec<Vector3<f64>>,
    cal_next: Vec<usize>,
    /// Per stream, keep every `keep_every`-th estimate (the first among them).
    keep_every: Vec<usize>,
    /// Per stream, the estimates still to drop before the next one kept.
    skip: Vec<usize>,
    out: Vec<Vec<[f64; 2]>>,
}

impl<'a> TrackRunner<'a> {
    /// The two-point start of every stream (sample interval `dt_s`, `n_samples` main samples).
    pub fn new(dt_s: f64, n_samples: usize, streams: &[(&'a [f64], &'a [f64])]) -> Self {
        Self::keeping_every(dt_s, n_samples, streams, &vec![1; streams.len()])
    }

    /// [`TrackRunner::new`] keeping, of stream `i`'s estimates, only every
    /// `keep_every[i]`-th (the first among them, values 0, k, 2k, … of the estimates
    /// at every sample): the others are computed but not stored. A stride of 0 counts as 1.
    pub fn keeping_every(
        dt_s: f64,
        n_samples: usize,
        streams: &[(&'a [f64], &'a [f64])],
        keep_every: &[usize],
    ) -> Self {
        let keep_every: Vec<usize> =
            (0..streams.len()).map(|i| keep_every.get(i).copied().unwrap_or(1).max(1)).collect();
        let mut out: Vec<Vec<[f64; 2]>> = streams
            .iter()
            .zip(&keep_every)
            .map(|((z, _), &k)| Vec::with_capacity(z.len().min(n_samples).saturating_sub(1).div_ceil(k)))
            .collect();
        let live: Vec<bool> = streams.iter().map(|(z, _)| z.len() >= 2).collect();
        let x = streams
            .iter()
            .zip(&mut out)
            .zip(&live)
            .map(|(((z, _), o), &ok)| {
                if !ok {
                    return Vector3::zeros();
                }
                let x = Vector3::new(z[1], (z[1] - z[0]) / dt_s, 0.0);
                o.push([x[0], x[1]]);
                x
            })
            .collect();
        let skip = keep_every.iter().map(|k| k - 1).collect();
        Self { streams: streams.to_vec(), live, x, cal_next: vec![0; streams.len()], keep_every, skip, out }
    }

    /// Applies the next event to every stream.
    #[inline]
    pub fn apply(&mut self, ev: &Event) {
        let streams = self.streams.iter().zip(&mut self.live).zip(&mut self.x);
        match ev.sample {
            // A main sample: one pass over the streams, no per-stream indexing.
            Some(k) => {
                let kept = self.out.iter_mut().zip(&mut self.skip).zip(&self.keep_every);
                for ((((z, _), live), x), ((out, skip), &every)) in streams.zip(kept) {
                    if !*live {
                        continue;
                    }
                    match z.get(k) {
                        Some(&zk) => {
                            *x = ev.update(x, zk);
                            if *skip == 0 {
                                out.push([x[0], x[1]]);
                                *skip = every - 1;
                            } else {
                                *skip -= 1;
                            }
                        }
                        None => *live = false,
                    }
                }
            }
            None => {
                for ((((_, z_cal), live), x), next) in streams.zip(&mut self.cal_next) {
                    if !*live {
                        continue;
                    }
                    *next += 1;
                    match z_cal.get(*next - 1) {
                        Some(&zk) => *x = ev.update(x, zk),
                        None => *live = false,
                    }
                }
            }
        }
    }

    /// The estimated `[U, U̇]` of every stream at every main sample from the second on
    /// (of those [kept](Self::keeping_every)).
    pub fn finish(self) -> Vec<Vec<[f64; 2]>> {
        self.pause().finish()
    }

    /// Lets go of the streams and keeps the rest, to [`resume`](Self::resume) on the same
    /// streams later (work sliced over frames, whose owner the runner cannot borrow from).
    pub fn pause(self) -> PausedRunner {
        let Self { streams: _, live, x, cal_next, keep_every, skip, out } = self;
        PausedRunner { live, x, cal_next, keep_every, skip, out }
    }

    /// The runner `paused` again on `streams`: the same streams it was started with.
    pub fn resume(paused: PausedRunner, streams: &[(&'a [f64], &'a [f64])]) -> Self {
        let PausedRunner { live, x, cal_next, keep_every, skip, out } = paused;
        Self { streams: streams.to_vec(), live, x, cal_next, keep_every, skip, out }
    }
}

/// A [`TrackRunner`] without its streams ([`TrackRunner::pause`]).
#[derive(Clone, Debug)]
pub struct PausedRunner {
    live: Vec<bool>,
    x: Vec<Vector3<f64>>,
    cal_next: Vec<usize>,
    keep_every: Vec<usize>,
    skip: Vec<usize>,
    out: Vec<Vec<[f64; 2]>>,
}

impl PausedRunner {
    /// [`TrackRunner::finish`] of the paused runner.
    pub fn finish(self) -> Vec<Vec<[f64; 2]>> {
        self.out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Calibration;
    use crate::model::track::simulate;

    /// Four tracks' streams: the first whole, the second cut short in its main samples, the
    /// third in its calibrations, the fourth to a single sample.
    fn cut_streams(tracks: &[crate::model::track::Track]) -> Vec<(&[f64], &[f64])> {
        vec![
            (&tracks[0].z, &tracks[0].z_cal),
            (&tracks[1].z[..30], &tracks[1].z_cal),
            (&tracks[2].z, &tracks[2].z_cal[..tracks[2].z_cal.len().min(3)]),
            (&tracks[3].z[..1], &tracks[3].z_cal),
        ]
    }

    /// The runner against the definition, stream by stream: every event takes the stream's
    /// next measurement of its kind (a main sample, or the next calibration); a stream
    /// that runs out stops. Streams of every length, with and without calibrations.
    #[test]
    fn the_track_runner_follows_the_events_stream_by_stream() {
        let mut s = Scenario { rate_hz: 4.0, t_max_s: 20.0, sigma_n: 0.5, ..Scenario::default() };
        s.estimators.calibration = Some(Calibration { rate_hz: 0.6, sigma: 0.2 });
        for kind in [EstimatorKind::Recursive, EstimatorKind::Augmented, EstimatorKind::Consider] {
            let design = FilterDesign::new(&s, kind).expect("recursive");
            let tracks: Vec<_> = (0..4).map(|r| simulate(&s, r)).collect();
            let streams = cut_streams(&tracks);
            let got = design.run_many(&streams);
            for ((z, z_cal), got) in streams.iter().zip(&got) {
                let mut want = Vec::new();
                if z.len() >= 2 {
                    let mut x = Vector3::new(z[1], (z[1] - z[0]) / s.dt_s(), 0.0);
                    want.push([x[0], x[1]]);
                    let mut cal = z_cal.iter();
                    for ev in &design.events {
                        let zk = match ev.sample {
                            Some(k) => z.get(k),
                            None => cal.next(),
                        };
                        let Some(&zk) = zk else { break };
                        x = ev.update(&x, zk);
                        if ev.sample.is_some() {
                            want.push([x[0], x[1]]);
                        }
                    }
                }
                assert_eq!(got, &want, "{kind:?}");
            }
            assert!(got[1].len() == 29 && got[3].is_empty() && got[0].len() + 1 == s.n_samples());
        }
    }

    /// A runner keeping every k-th estimate of a stream keeps exactly the estimates
    /// 0, k, 2k, … of the runner that keeps them all, whatever each stream's stride
    /// (0 and 1 keep all), over streams that end early, lose their calibrations, have one
    /// sample or are longer than the filter.
    #[test]
    fn a_runner_keeping_every_kth_estimate_keeps_the_full_runners_kth() {
        let mut s = Scenario { rate_hz: 4.0, t_max_s: 20.0, sigma_n: 0.5, ..Scenario::default() };
        s.estimators.calibration = Some(Calibration { rate_hz: 0.6, sigma: 0.2 });
        let long = simulate(&Scenario { t_max_s: 30.0, ..s.clone() }, 9);
        for kind in [EstimatorKind::Kalman, EstimatorKind::Augmented] {
            let design = FilterDesign::new(&s, kind).expect("recursive");
            let tracks: Vec<_> = (0..4).map(|r| simulate(&s, r)).collect();
            let mut streams = cut_streams(&tracks);
            streams.push((&long.z, &long.z_cal));
            let full = design.run_many(&streams);
            for strides in [[1, 2, 3, 7, 1000], [0, 5, 1, 29, 4], [80, 80, 80, 80, 80]] {
                let mut runner = TrackRunner::keeping_every(s.dt_s(), s.n_samples(), &streams, &strides);
                for ev in &design.events {
                    runner.apply(ev);
                }
                let kept = runner.finish();
                for (i, (got, all)) in kept.iter().zip(&full).enumerate() {
                    let want: Vec<[f64; 2]> = all.iter().step_by(strides[i].max(1)).copied().collect();
                    assert_eq!(got, &want, "{kind:?} stream {i} every {}", strides[i]);
                }
            }
        }
    }
}
