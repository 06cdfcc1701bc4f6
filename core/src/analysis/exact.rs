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

use super::conditioning::{Conditioning, Monitor};
use super::sources::{SourcesPoint, SourcesStream, sources_curves_with};
use crate::estimate::EstimatorKind;
use crate::estimate::filter::{
    CovarianceForm, DesignStart, DesignSteps, Event, FilterDesign, Sym2, TrackRunner, mul3, sandwich3, two_point_gain,
};
use crate::estimate::fixed_sample::Gram;
use crate::model::{SampleShapes, Scenario, SvmeModel};

mod lanes;
pub use lanes::exact_end_points;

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
    if let Some(points) = sources_points_with(s, kind, design) {
        return ErrorCurves::of_sources(s, kind, &points);
    }
    let points = match design {
        Some(d) => recursive_curves(s, &d.start(), d.events.iter().copied(), false),
        None => fixed_sample_curves(s, false),
    };
    ErrorCurves { kind, points }
}

/// A several-source scenario's per-source points of `kind`, one per sample from the
/// second on, with `design` as in [`exact_curves_with`] (their sum is its curves:
/// [`ErrorCurves::of_sources`]); `None` for a single source.
pub fn sources_points_with(
    s: &Scenario,
    kind: EstimatorKind,
    design: Option<&FilterDesign>,
) -> Option<Vec<SourcesPoint>> {
    if s.is_single_source() {
        return None;
    }
    Some(match design.and_then(|d| d.multi.as_deref()) {
        Some(m) => sources_curves_with(s, kind, Some(m)),
        None => SourcesStream::general(s, kind).collect(),
    })
}

impl ErrorCurves {
    /// The curves of `kind` from its per-source points in `s` ([`sources_points_with`]).
    pub fn of_sources(s: &Scenario, kind: EstimatorKind, points: &[SourcesPoint]) -> Self {
        Self { kind, points: points.iter().map(|p| p.to_curve_point(s.sigma_am)).collect() }
    }
}

/// The exact error components of `kind` at the end of tracking (the last sample) only,
/// for a valid scenario: the same numbers as the last point of [`exact_curves`], without
/// building the whole curve.
pub fn exact_end_point(s: &Scenario, kind: EstimatorKind) -> Option<CurvePoint> {
    points_of(s, kind, true).pop()
}

fn points_of(s: &Scenario, kind: EstimatorKind, last_only: bool) -> Vec<CurvePoint> {
    if !s.is_single_source() {
        let stream = SourcesStream::general(s, kind).map(|p| p.to_curve_point(s.sigma_am));
        return if last_only { stream.last().into_iter().collect() } else { stream.collect() };
    }
    // The whole design first, then the propagation: two tight loops run faster than one
    // that interleaves them (measured: augmented 4.7 ms against 5.4 ms at 60,000 samples).
    match FilterDesign::new(s, kind) {
        Some(d) => recursive_curves(s, &d.start(), d.events.iter().copied(), last_only),
        None => fixed_sample_curves(s, last_only),
    }
}

pub(crate) fn finish(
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

/// The exact error state of a recursive filter, advanced event by event.
#[derive(Clone, Debug)]
struct RecursiveState {
    gm: bool,
    /// SVME response per unit `ΔUmax` (shape models).
    e: Vector3<f64>,
    /// SVME covariance per unit `σ_am²` (Gauss–Markov).
    c: Matrix3<f64>,
    /// White-noise covariance.
    noise: Matrix3<f64>,
    /// Multiplier of every input (1; `1 + δ` in the monitor's second computation, so that
    /// rounding in this propagation shows there too).
    factor: f64,
    /// The gain has no β part (the plain filters, and the consider filter, which models
    /// the SVME but does not estimate it): the noise covariance's β row and column stay
    /// exact zeros, so only its `[U, U̇]` block is propagated.
    beta_free_gain: bool,
}

impl RecursiveState {
    /// The state after the second sample, and its point.
    fn start(s: &Scenario, d: &DesignStart, factor: f64) -> (Self, CurvePoint) {
        let g = two_point_gain(d.dt_s);
        let [h0, h1] = d.h01;
        let var_n = s.sigma_n * s.sigma_n;
        let gm = s.svme == SvmeModel::GaussMarkov;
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
        if factor != 1.0 {
            (e, c, noise) = (e * factor, c * factor, noise * factor);
        }
        let beta_free_gain = crate::estimate::filter::model_of(d.kind, s).is_some_and(|m| !m.estimates_bias);
        let st = Self { gm, e, c, noise, factor, beta_free_gain };
        let pt = st.point(s, s.t_s(1), d.p1_filter);
        (st, pt)
    }

    /// The SVME part of the point now, as [`point`](Self::point) puts it in `svme_psin`.
    #[inline(always)]
    fn svme_psin(&self, s: &Scenario) -> Sym2 {
        let unit = if self.gm { Sym2::from_uv_block(&self.c) } else { Sym2::outer(self.e[0], self.e[1]) };
        unit.scaled(s.sigma_am * s.sigma_am)
    }

    fn point(&self, s: &Scenario, t_s: f64, reported: Sym2) -> CurvePoint {
        let shape = if self.gm { None } else { Some((self.e[0], self.e[1])) };
        finish(s, t_s, shape, Sym2::from_uv_block(&self.c), Sym2::from_uv_block(&self.noise), reported)
    }

    /// Applies one event; the error covariances are sums of positive semi-definite terms
    /// (no cancellation), so the plain form is accurate here.
    #[inline(always)]
    fn advance(&mut self, ev: &Event) {
        if self.beta_free_gain && !self.gm && ev.r_true * self.factor > 0.0 {
            self.advance_beta_free_shape(ev);
            return;
        }
        let f = Matrix3::new(1.0, ev.dt_s, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, ev.phi_bias);
        let a = Matrix3::identity() - ev.gain * ev.h.transpose();
        let af = if !self.gm && shape_step(ev, &a) { times_shape_phi(&a, ev.dt_s) } else { mul3(&a, &f) };
        if self.gm {
            let mut pred = sandwich3(&f, &self.c);
            pred[(2, 2)] += (1.0 - ev.phi_bias * ev.phi_bias) * self.factor;
            self.c = sandwich3(&a, &pred);
        } else {
            self.e = af * self.e;
        }
        let r = ev.r_true * self.factor;
        if self.beta_free_gain && r > 0.0 {
            // The noise's β row and column are zero and the gain's β entry is 0: the
            // generic sandwich below adds only exact zeros to the `[U, U̇]` block (the sums
            // are nonzero when r > 0), so the block alone gives the same bits.
            let (a00, a01, a10, a11) = (af[(0, 0)], af[(0, 1)], af[(1, 0)], af[(1, 1)]);
            let n = &self.noise;
            let (n00, n01, n10, n11) = (n[(0, 0)], n[(0, 1)], n[(1, 0)], n[(1, 1)]);
            // M = A·N, then A·N·Aᵀ + K·Kᵀ·r, each sum over k in order as in `mul3`.
            let (m00, m01) = (a00 * n00 + a01 * n10, a00 * n01 + a01 * n11);
            let (m10, m11) = (a10 * n00 + a11 * n10, a10 * n01 + a11 * n11);
            let (g0, g1) = (ev.gain[0], ev.gain[1]);
            self.noise[(0, 0)] = (m00 * a00 + m01 * a01) + g0 * g0 * r;
            self.noise[(0, 1)] = (m00 * a10 + m01 * a11) + g0 * g1 * r;
            self.noise[(1, 0)] = (m10 * a00 + m11 * a01) + g1 * g0 * r;
            self.noise[(1, 1)] = (m10 * a10 + m11 * a11) + g1 * g1 * r;
        } else {
            self.noise = sandwich3(&af, &self.noise) + ev.gain * ev.gain.transpose() * r;
        }
    }

    /// [`advance`](Self::advance) for a gain without a β part and a shape model (the plain
    /// filters and the consider filter, the linear, sine and constant SVME) with measurement
    /// noise (`r > 0`; at σ_n = 0 the generic form's sums may be zeros of either sign): the entries
    /// of `(I − K·hᵀ)·Φ` and the products the generic form computes, without its terms
    /// that multiply by an exact zero (`K_β = 0`, `Φ`'s zeros). Those add `±0` to sums
    /// that are nonzero, so the same bits (`tests::the_noise_block_alone_is_the_whole_sandwich`)
    /// in about half the operations.
    #[inline(always)]
    fn advance_beta_free_shape(&mut self, ev: &Event) {
        let (g0, g1) = (ev.gain[0], ev.gain[1]);
        let (h0, h1, h2) = (ev.h[0], ev.h[1], ev.h[2]);
        let (dt, phi) = (ev.dt_s, ev.phi_bias);
        // A = I − K·hᵀ, rows 0 and 1 (row 2 is e₂ᵀ: K_β = 0).
        let (a00, a01, a02) = (1.0 - g0 * h0, 0.0 - g0 * h1, 0.0 - g0 * h2);
        let (a10, a11, a12) = (0.0 - g1 * h0, 1.0 - g1 * h1, 0.0 - g1 * h2);
        // A·Φ, Φ = [[1, Δt, 0], [0, 1, 0], [0, 0, φ]].
        let (f00, f01, f02) = (a00, a00 * dt + a01, a02 * phi);
        let (f10, f11, f12) = (a10, a10 * dt + a11, a12 * phi);
        let [e0, e1, e2] = [self.e[0], self.e[1], self.e[2]];
        self.e = Vector3::new(f00 * e0 + f01 * e1 + f02 * e2, f10 * e0 + f11 * e1 + f12 * e2, phi * e2);
        let r = ev.r_true * self.factor;
        let n = &self.noise;
        let (n00, n01, n10, n11) = (n[(0, 0)], n[(0, 1)], n[(1, 0)], n[(1, 1)]);
        let (m00, m01) = (f00 * n00 + f01 * n10, f00 * n01 + f01 * n11);
        let (m10, m11) = (f10 * n00 + f11 * n10, f10 * n01 + f11 * n11);
        self.noise[(0, 0)] = (m00 * f00 + m01 * f01) + g0 * g0 * r;
        self.noise[(0, 1)] = (m00 * f10 + m01 * f11) + g0 * g1 * r;
        self.noise[(1, 0)] = (m10 * f00 + m11 * f01) + g1 * g0 * r;
        self.noise[(1, 1)] = (m10 * f10 + m11 * f11) + g1 * g1 * r;
    }
}

/// Whether [`times_shape_phi`] gives `mul3(a, Φ)`'s bits for this event: a shape SVME's
/// step (`Φ`'s β transition is 1) with a finite `A` (an infinite entry times Φ's zeros
/// is NaN in the full product).
#[inline(always)]
fn shape_step(ev: &Event, a: &Matrix3<f64>) -> bool {
    ev.phi_bias == 1.0 && a.iter().all(|x| x.is_finite())
}

/// `A·Φ` for `A = I − K·hᵀ` and a shape SVME's `Φ = [[1, Δt, 0], [0, 1, 0], [0, 0, 1]]`,
/// without the products by Φ's zeros: where [`shape_step`] holds, the same bits as
/// [`mul3`]. Every entry of `A` is `δ − Kᵢ·hⱼ` with `δ` +0 or 1, so never `−0`
/// (`0 − (±0)` and `1 − 1` are +0), and neither is `aᵢ₀·Δt + aᵢ₁`; a sum of a term
/// that is not `−0` and of `±0`s (the products by Φ's zeros) is that term.
#[inline(always)]
fn times_shape_phi(a: &Matrix3<f64>, dt_s: f64) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| match j {
        0 => a[(i, 0)],
        1 => a[(i, 0)] * dt_s + a[(i, 1)],
        _ => a[(i, 2)],
    })
}

/// The curve of a recursive filter from its start and its events in time order (held in
/// a [`FilterDesign`] or computed as they are used, [`DesignSteps`]).
fn recursive_curves(
    s: &Scenario,
    start: &DesignStart,
    events: impl Iterator<Item = Event>,
    last_only: bool,
) -> Vec<CurvePoint> {
    let (mut st, first) = RecursiveState::start(s, start, 1.0);
    let last = start.n_samples.saturating_sub(1);
    let mut out = Vec::with_capacity(if last_only { 1 } else { last });
    if !last_only || last == 1 {
        out.push(first);
    }
    for ev in events {
        st.advance(&ev);
        if ev.sample.is_some_and(|k| !last_only || k == last) {
            out.push(st.point(s, ev.t_s, ev.p_filter));
        }
    }
    out
}

/// The fixed sample's running sums, advanced sample by sample.
#[derive(Clone, Debug)]
struct FixedState {
    i: usize,
    n: usize,
    gm: bool,
    rho: f64,
    gram: Gram,
    rhs: Vector2<f64>,
    // Gauss–Markov: S = Σᵢⱼ hᵢ hⱼᵀ ρ^|i−j| by a running sum, w = Σ_{i<n} ρ^{n−i} hᵢ.
    big_s: Matrix2<f64>,
    w: Vector2<f64>,
    h_prev: Vector2<f64>,
    shapes: SampleShapes,
    /// Points computed ahead for a stream read one at a time (a block of them, see
    /// [`FixedState::points_into`]), and how many of them have been read.
    ahead: Vec<CurvePoint>,
    taken: usize,
}

impl FixedState {
    fn new(s: &Scenario) -> Self {
        Self {
            i: 0,
            n: s.n_samples(),
            gm: s.svme == SvmeModel::GaussMarkov,
            rho: s.svme.correlation(s.dt_s(), s.tn_s),
            gram: Gram::default(),
            rhs: Vector2::zeros(),
            big_s: Matrix2::zeros(),
            w: Vector2::zeros(),
            h_prev: Vector2::zeros(),
            shapes: SampleShapes::default(),
            ahead: Vec::new(),
            taken: 0,
        }
    }

    /// The next point, from a block computed ahead ([`Self::points_into`]).
    fn next_point(&mut self, s: &Scenario) -> Option<CurvePoint> {
        if self.taken == self.ahead.len() {
            let mut ahead = std::mem::take(&mut self.ahead);
            ahead.clear();
            self.taken = 0;
            while ahead.is_empty() && !self.points_into(s, &mut ahead, FIXED_BLOCK) {}
            self.ahead = ahead;
        }
        let point = *self.ahead.get(self.taken)?;
        self.taken += 1;
        Some(point)
    }

    /// Adds the next sample; returns its index and time, `None` after the last.
    #[inline(always)]
    fn add(&mut self, s: &Scenario) -> Option<(usize, f64)> {
        if self.i >= self.n {
            return None;
        }
        let i = self.i;
        let t = s.t_s(i);
        let h = Vector2::new(1.0, t);
        self.gram.add(t);
        if self.gm {
            if i > 0 {
                self.w = (self.w + self.h_prev) * self.rho;
            }
            self.big_s += h * h.transpose() + self.w * h.transpose() + h * self.w.transpose();
            self.h_prev = h;
        } else {
            self.rhs += h * self.shapes.at(s, i, t);
        }
        self.i += 1;
        Some((i, t))
    }

    /// The point after the samples so far (`None` before two distinct samples).
    fn point(&self, s: &Scenario, t: f64) -> Option<CurvePoint> {
        let inv = self.gram.matrix().try_inverse()?;
        let to_now = Matrix2::new(1.0, t, 0.0, 1.0);
        let inv_now = to_now * inv * to_now.transpose();
        let noise = Sym2::from_matrix(&(inv_now * (s.sigma_n * s.sigma_n)));
        let reported = Sym2::from_matrix(&(inv_now * s.design_r()));
        Some(if self.gm {
            let cov0 = inv * self.big_s * inv;
            let covn = to_now * cov0 * to_now.transpose();
            finish(s, t, None, Sym2::from_matrix(&covn), noise, reported)
        } else {
            let theta = inv * self.rhs;
            finish(s, t, Some((theta[0] + theta[1] * t, theta[1])), Sym2::default(), noise, reported)
        })
    }
}

/// Samples a block of [`FixedState::points_into`].
const FIXED_BLOCK: usize = 32;

/// The running sums after each sample of a block ([`FixedState::points_into`]).
#[derive(Clone, Copy)]
struct FixedSums {
    t: [f64; FIXED_BLOCK],
    n: [f64; FIXED_BLOCK],
    st: [f64; FIXED_BLOCK],
    stt: [f64; FIXED_BLOCK],
    r0: [f64; FIXED_BLOCK],
    r1: [f64; FIXED_BLOCK],
}

impl FixedState {
    /// The points of the next samples, at most `max_samples` of them, appended to `out`;
    /// `true` once the samples are over. The same points, bit for bit, as [`Self::add`]
    /// then [`Self::point`] sample by sample: the running sums go sample by sample, then
    /// each point's arithmetic (independent of the other samples') a block at a time, in
    /// loops the compiler turns into SIMD instructions.
    fn points_into(&mut self, s: &Scenario, out: &mut Vec<CurvePoint>, max_samples: usize) -> bool {
        let end = self.n.min(self.i.saturating_add(max_samples));
        if self.gm {
            // The Gauss–Markov sums are matrices: sample by sample.
            while self.i < end {
                if let Some((i, t)) = self.add(s)
                    && i > 0
                    && let Some(pt) = self.point(s, t)
                {
                    out.push(pt);
                }
            }
            return self.i >= self.n;
        }
        let (var_n, design_r, var_am) = (s.sigma_n * s.sigma_n, s.design_r(), s.sigma_am * s.sigma_am);
        let mut b = FixedSums {
            t: [0.0; FIXED_BLOCK],
            n: [0.0; FIXED_BLOCK],
            st: [0.0; FIXED_BLOCK],
            stt: [0.0; FIXED_BLOCK],
            r0: [0.0; FIXED_BLOCK],
            r1: [0.0; FIXED_BLOCK],
        };
        while self.i < end {
            let first = self.i;
            let m = (end - first).min(FIXED_BLOCK);
            for j in 0..m {
                if let Some((_, t)) = self.add(s) {
                    b.t[j] = t;
                    (b.n[j], b.st[j], b.stt[j]) = self.gram.sums();
                    (b.r0[j], b.r1[j]) = (self.rhs[0], self.rhs[1]);
                }
            }
            // The first sample has no estimate, nor any sample before two distinct times
            // (a zero determinant: `Self::point`'s `None`).
            let has_point = |j: usize| first + j > 0 && b.n[j] * b.stt[j] - b.st[j] * b.st[j] != 0.0;
            let from = out.len();
            if m == FIXED_BLOCK && (0..m).all(has_point) {
                // Written in place: the block's points are the next ones.
                out.resize(from + FIXED_BLOCK, CurvePoint::default());
                if let Ok(into) = <&mut [CurvePoint; FIXED_BLOCK]>::try_from(&mut out[from..]) {
                    fixed_points(&b, var_n, design_r, var_am, into);
                }
            } else {
                let mut pts = [CurvePoint::default(); FIXED_BLOCK];
                fixed_points(&b, var_n, design_r, var_am, &mut pts);
                out.extend((0..m).filter(|&j| has_point(j)).map(|j| pts[j]));
            }
        }
        self.i >= self.n
    }
}

/// The fixed sample's points from a block of running sums ([`FixedState::point`] for a
/// shape model, the same operations in the same order, nalgebra's 2 × 2 forms written out).
/// Where the CPU has AVX2 (x86_64), compiled for it, as the sweep's lanes are
/// (`lanes::propagate`): the same IEEE operations, four points to a register instead of
/// two (`tests::the_fixed_samples_block_points_are_its_sample_by_sample_points`).
#[inline(never)]
#[allow(unsafe_code)] // As in `lanes::propagate`: a CPU feature, checked at run time.
fn fixed_points(b: &FixedSums, var_n: f64, design_r: f64, var_am: f64, pts: &mut [CurvePoint; FIXED_BLOCK]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: `fixed_points_avx2` needs AVX2, and the CPU has it (just checked).
        return unsafe { fixed_points_avx2(b, var_n, design_r, var_am, pts) };
    }
    fixed_points_baseline(b, var_n, design_r, var_am, pts);
}

/// [`fixed_points`] compiled for AVX2 (without FMA: no operation is fused).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn fixed_points_avx2(b: &FixedSums, var_n: f64, design_r: f64, var_am: f64, pts: &mut [CurvePoint; FIXED_BLOCK]) {
    fixed_points_baseline(b, var_n, design_r, var_am, pts);
}

/// [`fixed_points`]' loop, inlined into each of its compilations.
#[inline(always)]
fn fixed_points_baseline(b: &FixedSums, var_n: f64, design_r: f64, var_am: f64, pts: &mut [CurvePoint; FIXED_BLOCK]) {
    for (j, pt) in pts.iter_mut().enumerate() {
        let (t, n, st, stt) = (b.t[j], b.n[j], b.st[j], b.stt[j]);
        // `(HᵀH)⁻¹` as nalgebra's `try_inverse` computes it.
        let det = n * stt - st * st;
        let (i00, i01, i10, i11) = (stt / det, -st / det, -st / det, n / det);
        // `to_now·inv·to_nowᵀ` with `to_now = [[1, t], [0, 1]]`, each sum over k in order.
        let (m00, m01) = (1.0 * i00 + t * i10, 1.0 * i01 + t * i11);
        let (m10, m11) = (0.0 * i00 + 1.0 * i10, 0.0 * i01 + 1.0 * i11);
        let (n00, n01) = (m00 * 1.0 + m01 * t, m00 * 0.0 + m01 * 1.0);
        let (n10, n11) = (m10 * 1.0 + m11 * t, m10 * 0.0 + m11 * 1.0);
        let sym = |k: f64| Sym2 { p11: (n00 * k).max(0.0), p12: 0.5 * (n01 * k + n10 * k), p22: (n11 * k).max(0.0) };
        let theta0 = i00 * b.r0[j] + i01 * b.r1[j];
        let theta1 = i10 * b.r0[j] + i11 * b.r1[j];
        // `finish` of `(en, v)`.
        let (en, v) = (theta0 + theta1 * t, theta1);
        let e0 = en - v * t;
        *pt = CurvePoint {
            t_s: t,
            e0,
            v,
            en,
            svme_psi0: Sym2::outer(e0, v).scaled(var_am),
            svme_psin: Sym2::outer(en, v).scaled(var_am),
            noise_psin: sym(var_n),
            reported_psin: sym(design_r),
        };
    }
}

fn fixed_sample_curves(s: &Scenario, last_only: bool) -> Vec<CurvePoint> {
    let mut st = FixedState::new(s);
    let n = st.n;
    if !last_only {
        let mut out = Vec::with_capacity(n.saturating_sub(1));
        st.points_into(s, &mut out, usize::MAX);
        return out;
    }
    // The last point alone: the sums of every sample, one point.
    let mut last = None;
    while let Some((i, t)) = st.add(s) {
        if i + 1 == n {
            last = st.point(s, t);
        }
    }
    last.into_iter().collect()
}

/// Exact curves computed one sample at a time, in constant memory: an iterator over the
/// points of [`exact_curves`] (the same numbers), optionally with the conditioning
/// monitor's sensitivity at every point ([`CurveStream::monitored`]).
#[derive(Clone, Debug)]
pub struct CurveStream {
    s: Scenario,
    inner: StreamKind,
}

// One stream per curve, never in a collection: the size difference costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
enum StreamKind {
    Fixed(FixedState),
    Recursive {
        steps: DesignSteps,
        state: RecursiveState,
        first: Option<CurvePoint>,
        /// The same filter designed at `r·(1 + δ)`: the monitor's second computation.
        shadow: Option<Shadow>,
    },
    /// Several sources (or one the single-source filters do not cover): the sum of the
    /// per-source curves, with the monitor's second computation at `r·(1 + δ)`.
    Multi {
        stream: SourcesStream,
        shadow: Option<(SourcesStream, Monitor)>,
    },
}

/// The monitor's second computation of a single-source filter: the filter designed at
/// `r·(1 + δ)` and its propagation.
#[derive(Clone, Debug)]
struct Shadow {
    /// Its own design; `None` when the design is [scale-free](DesignSteps::is_scale_free):
    /// then its gains are the first design's, bit for bit, and its covariance the first
    /// design's in the unit `r·(1 + δ)`, so it is read from there instead of computed again.
    design: Option<DesignSteps>,
    state: RecursiveState,
    /// The point after the start, until it is shown.
    first: CurvePoint,
    monitor: Monitor,
}

/// One point of a [`CurveStream`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StreamPoint {
    /// The exact error components.
    pub point: CurvePoint,
    /// Relative sensitivity of the point to a relative change of the filter's design
    /// variance (see [`super::conditioning`]); 0 when not monitored or not applicable.
    /// Exact where it matters; at a point that is reliable and not a new largest along
    /// the curve, an upper bound of it ([`Monitor::sensitivity`](super::conditioning::Monitor::sensitivity)).
    pub sensitivity: f64,
}

impl CurveStream {
    /// The curves of `kind` for a valid scenario, without the monitor.
    pub fn new(s: &Scenario, kind: EstimatorKind) -> Self {
        Self::build(s, kind, false)
    }

    /// The curves of `kind` with the conditioning monitor (about twice the work).
    pub fn monitored(s: &Scenario, kind: EstimatorKind) -> Self {
        Self::build(s, kind, true)
    }

    fn build(s: &Scenario, kind: EstimatorKind, monitor: bool) -> Self {
        if !s.is_single_source() {
            let stream = SourcesStream::general(s, kind);
            let shadow = (monitor && kind != EstimatorKind::FixedSample).then(|| {
                (SourcesStream::with_factor(s, kind, 1.0 + super::conditioning::PERTURBATION), Monitor::default())
            });
            return Self { s: s.clone(), inner: StreamKind::Multi { stream, shadow } };
        }
        let inner = match DesignSteps::new(s, kind, CovarianceForm::SquareRoot, 1.0) {
            None => StreamKind::Fixed(FixedState::new(s)),
            Some(steps) => {
                let (state, first) = RecursiveState::start(s, &steps.start, 1.0);
                let shadow = monitor.then(|| Self::shadow(s, kind, &steps, true)).flatten();
                StreamKind::Recursive { steps, state, first: Some(first), shadow }
            }
        };
        Self { s: s.clone(), inner }
    }

    /// The monitor's second computation beside `steps` (`reuse`: read a scale-free
    /// design's events from `steps` rather than design it again; the same bits).
    fn shadow(s: &Scenario, kind: EstimatorKind, steps: &DesignSteps, reuse: bool) -> Option<Shadow> {
        let factor = 1.0 + super::conditioning::PERTURBATION;
        let (design, start) = if reuse && steps.is_scale_free() {
            (None, DesignStart { p1_filter: steps.start_p_filter_at(factor), ..steps.start })
        } else {
            let d = DesignSteps::new(s, kind, CovarianceForm::SquareRoot, factor)?;
            let start = d.start;
            (Some(d), start)
        };
        let (state, first) = RecursiveState::start(s, &start, factor);
        Some(Shadow { design, state, first, monitor: Monitor::default() })
    }

    /// The same stream reading the SVME shape at the main samples from `shapes` (of the
    /// same scenario) instead of evaluating it: the same points.
    pub fn with_shapes(mut self, shapes: &SampleShapes) -> Self {
        match &mut self.inner {
            StreamKind::Fixed(st) => st.shapes = shapes.clone(),
            StreamKind::Recursive { steps, shadow, .. } => {
                steps.set_shapes(shapes.clone());
                if let Some(d) = shadow.as_mut().and_then(|sh| sh.design.as_mut()) {
                    d.set_shapes(shapes.clone());
                }
            }
            StreamKind::Multi { .. } => {}
        }
        self
    }

    /// Number of points the stream yields (one per sample from the second on).
    pub fn len_points(&self) -> usize {
        self.s.n_samples().saturating_sub(1)
    }

    /// Whether the stream computes a single-source filter's events ([`CurveStream::next_with`]
    /// shows each of them); false for the fixed sample and several sources.
    pub fn shows_events(&self) -> bool {
        matches!(self.inner, StreamKind::Recursive { .. })
    }

    /// The next point, showing `on_event` every event of the filter (designed at `r`, not
    /// the monitor's second design) that led to it, in time order (see
    /// [`CurveStream::shows_events`]): measurements can be run through the same gains
    /// in the same pass.
    pub fn next_with(&mut self, on_event: &mut impl FnMut(&Event)) -> Option<StreamPoint> {
        let s = &self.s;
        match &mut self.inner {
            StreamKind::Multi { stream, shadow } => {
                let point = stream.next()?.to_curve_point(s.sigma_am);
                let sensitivity = shadow.as_mut().map_or(0.0, |(sh, m)| {
                    sh.next().map_or(0.0, |p2| m.sensitivity(s, &point, &p2.to_curve_point(s.sigma_am)))
                });
                Some(StreamPoint { point, sensitivity })
            }
            StreamKind::Fixed(st) => Some(StreamPoint { point: st.next_point(s)?, sensitivity: 0.0 }),
            StreamKind::Recursive { steps, state, first, shadow } => {
                if let Some(point) = first.take() {
                    let sensitivity = shadow.as_mut().map_or(0.0, |sh| sh.monitor.sensitivity(s, &point, &sh.first));
                    return Some(StreamPoint { point, sensitivity });
                }
                loop {
                    let ev = steps.next()?;
                    on_event(&ev);
                    state.advance(&ev);
                    let shadow_point = shadow.as_mut().and_then(|sh| {
                        let e2 = match sh.design.as_mut() {
                            Some(d) => d.next()?,
                            None => {
                                Event { p_filter: steps.p_filter_at(1.0 + super::conditioning::PERTURBATION), ..ev }
                            }
                        };
                        sh.state.advance(&e2);
                        Some((sh.state.point(s, e2.t_s, e2.p_filter), &mut sh.monitor))
                    });
                    if ev.sample.is_some() {
                        let point = state.point(s, ev.t_s, ev.p_filter);
                        let sensitivity = shadow_point.map_or(0.0, |(p2, m)| m.sensitivity(s, &point, &p2));
                        return Some(StreamPoint { point, sensitivity });
                    }
                }
            }
        }
    }

    /// The exact sensitivity of the stream's last point (the end of tracking), for a
    /// single-source filter with the monitor ([`CurveStream::monitored`]): the monitor's
    /// envelope follows every point (their SVME parts), and only the last is measured:
    /// the other points are not formed. `None` for any other stream.
    pub fn end_sensitivity(mut self) -> Option<f64> {
        let s = &self.s;
        let last = s.n_samples().saturating_sub(1);
        let StreamKind::Recursive { steps, state, first, shadow: Some(sh) } = &mut self.inner else {
            return None;
        };
        let point = first.take()?;
        if last == 1 {
            return Some(sh.monitor.exact_sensitivity(s, &point, &sh.first));
        }
        sh.monitor.advance_envelope(&point);
        // The events of `next_with`, in the same order, with the same states.
        while let Some(ev) = steps.next() {
            state.advance(&ev);
            let e2 = match sh.design.as_mut() {
                Some(d) => d.next()?,
                None => Event { p_filter: steps.p_filter_at(1.0 + super::conditioning::PERTURBATION), ..ev },
            };
            sh.state.advance(&e2);
            let Some(k) = ev.sample else { continue };
            if k == last {
                let point = state.point(s, ev.t_s, ev.p_filter);
                let p2 = sh.state.point(s, e2.t_s, e2.p_filter);
                return Some(sh.monitor.exact_sensitivity(s, &point, &p2));
            }
            // Of the other points the envelope reads only the SVME part.
            sh.monitor.advance_envelope_to(ev.t_s, &state.svme_psin(s));
        }
        None
    }

    /// An empty [`Collection`] sized for every point of the stream (`kind`: its estimator).
    pub fn collection(&self, kind: EstimatorKind) -> Collection {
        let n = self.len_points();
        Collection { points: Vec::with_capacity(n), cond: Conditioning::with_capacity(&self.s, kind, n) }
    }

    /// At most `max_points` more points and the monitor over them into `into` (see
    /// [`collection`](Self::collection)), each event of the filter applied to `runner` as
    /// it is computed ([`CurveStream::next_with`]): the loop of the app's recompute, a
    /// slice at a time. True when the stream has ended; slices of any size give the same
    /// points as one call.
    ///
    /// Not generic and never inlined, so that the whole propagation is compiled here, in
    /// the core crate: the browser build compiles the UI crate for size, and a generic
    /// instantiated there ran the browser's recompute at 1.3 ms instead of 0.9 ms
    /// (158 against 110 ms at 1 kHz × 60 s; measured in one session).
    #[inline(never)]
    pub fn collect_some(
        &mut self,
        runner: &mut Option<TrackRunner<'_>>,
        into: &mut Collection,
        max_points: usize,
    ) -> bool {
        if let StreamKind::Fixed(st) = &mut self.inner {
            let from = into.points.len();
            // Points already computed ahead for `next` come first.
            let ahead = &st.ahead[st.taken..];
            let early = ahead.len().min(max_points);
            into.points.extend_from_slice(&ahead[..early]);
            st.taken += early;
            let done = if early < max_points {
                st.points_into(&self.s, &mut into.points, max_points - early)
            } else {
                st.taken == st.ahead.len() && st.i >= st.n
            };
            for p in &into.points[from..] {
                into.cond.add(p.t_s, 0.0);
            }
            return done;
        }
        for _ in 0..max_points {
            let Some(p) = self.next_with(&mut |ev| {
                if let Some(r) = runner.as_mut() {
                    r.apply(ev);
                }
            }) else {
                return true;
            };
            into.cond.add(p.point.t_s, p.sensitivity);
            into.points.push(p.point);
        }
        false
    }
}

/// The points of a [`CurveStream`] and their monitor, collected so far
/// ([`CurveStream::collect_some`]).
#[derive(Clone, Debug)]
pub struct Collection {
    /// The points so far.
    pub points: Vec<CurvePoint>,
    /// The conditioning monitor over them.
    pub cond: Conditioning,
}

impl Iterator for CurveStream {
    type Item = StreamPoint;

    fn next(&mut self) -> Option<StreamPoint> {
        self.next_with(&mut |_| {})
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::conditioning::PERTURBATION;
    use crate::model::Calibration;

    fn scenarios() -> Vec<Scenario> {
        let base = Scenario { rate_hz: 5.0, t_max_s: 40.0, tn_s: 30.0, sigma_n: 0.4, ..Scenario::default() };
        let mut out = Vec::new();
        for svme in [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::GaussMarkov, SvmeModel::Constant] {
            out.push(Scenario { svme, ..base.clone() });
        }
        out.push(Scenario { sigma_n: 0.0, ..base.clone() });
        out.push(Scenario { sigma_n: 1e-150, sigma_am: 1e-148, ..base.clone() });
        let mut short = base.clone();
        short.estimators.n_max = 2;
        out.push(short);
        let mut calibrated = base;
        calibrated.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.1 });
        out.push(calibrated);
        out
    }

    /// The fixed sample's points a block at a time (`FixedState::points_into`, as the whole
    /// curve, the stream read one at a time and the app's slices compute them) are the
    /// sample-by-sample points bit for bit, over the scenarios above, odd sample counts,
    /// 2 and 3 samples, a huge epoch and a tiny σ_n, whatever the number of samples asked
    /// for at a time, and when reading one at a time and in slices are mixed.
    #[test]
    fn the_fixed_samples_block_points_are_its_sample_by_sample_points() {
        let mut cases = scenarios();
        cases.push(Scenario { rate_hz: 1000.0, t_max_s: 7.919, tn_s: 0.37, ..Scenario::default() });
        cases.push(Scenario { rate_hz: 1.0, t_max_s: 1.0, ..Scenario::default() });
        cases.push(Scenario { rate_hz: 1.0, t_max_s: 2.0, ..Scenario::default() });
        cases.push(Scenario { rate_hz: 0.3, t_max_s: 1e6, tn_s: 5e5, sigma_n: 3e-7, ..Scenario::default() });
        for s in cases {
            let mut one = FixedState::new(&s);
            let mut want = Vec::new();
            while let Some((i, t)) = one.add(&s) {
                if i > 0
                    && let Some(p) = one.point(&s, t)
                {
                    want.push(p);
                }
            }
            let bits = |p: &CurvePoint| {
                let sym = |m: &Sym2| [m.p11, m.p12, m.p22].map(f64::to_bits);
                (
                    [p.t_s, p.e0, p.v, p.en].map(f64::to_bits),
                    [sym(&p.svme_psi0), sym(&p.svme_psin), sym(&p.noise_psin), sym(&p.reported_psin)],
                )
            };
            let whole = fixed_sample_curves(&s, false);
            assert_eq!(whole.len(), want.len(), "{s:?}");
            for (k, (a, b)) in whole.iter().zip(&want).enumerate() {
                assert_eq!(bits(a), bits(b), "point {k} of {s:?}");
            }
            let streamed: Vec<CurvePoint> = CurveStream::new(&s, EstimatorKind::FixedSample).map(|p| p.point).collect();
            assert_eq!(streamed.len(), want.len(), "{s:?}");
            assert!(streamed.iter().zip(&want).all(|(a, b)| bits(a) == bits(b)), "read one at a time, {s:?}");
            for step in [1, 5, 31, 32, 33, 1000] {
                let mut stream = CurveStream::new(&s, EstimatorKind::FixedSample);
                let mut into = stream.collection(EstimatorKind::FixedSample);
                // Some points read one at a time first (computed a block ahead), then slices.
                for _ in 0..step.min(40) {
                    if let Some(p) = stream.next() {
                        into.cond.add(p.point.t_s, p.sensitivity);
                        into.points.push(p.point);
                    }
                }
                while !stream.collect_some(&mut None, &mut into, step) {}
                assert_eq!(into.points.len(), want.len(), "step {step}");
                assert!(into.points.iter().zip(&want).all(|(a, b)| bits(a) == bits(b)), "step {step}, {s:?}");
            }
        }
    }

    /// The claim behind propagating only the noise's `[U, U̇]` block for a gain without a
    /// β part (the plain filters and the consider filter): event by event, the whole
    /// sandwich gives the same bits, over scenarios of every kind (σ_am ≫ σ_n, σ ≈ 1e-150,
    /// Gauss–Markov, calibrations, process noise) and the monitor's factor `1 + δ`.
    #[test]
    fn the_noise_block_alone_is_the_whole_sandwich() {
        let mut cases = scenarios();
        for s in scenarios() {
            let mut noisy = s.clone();
            noisy.estimators.q = 1e-3;
            cases.push(noisy);
            cases.push(Scenario { sigma_am: 1e6, sigma_n: 1e-3, ..s });
        }
        let mut blocks = 0;
        for s in &cases {
            for kind in EstimatorKind::ALL {
                for factor in [1.0, 1.0 + PERTURBATION] {
                    let Some(mut d) = DesignSteps::new(s, kind, CovarianceForm::SquareRoot, factor) else { continue };
                    let (mut fast, _) = RecursiveState::start(s, &d.start, factor);
                    let mut whole = RecursiveState { beta_free_gain: false, ..fast.clone() };
                    if !fast.beta_free_gain {
                        continue;
                    }
                    for ev in d.by_ref() {
                        fast.advance(&ev);
                        whole.advance(&ev);
                        blocks += usize::from(ev.r_true > 0.0);
                        // The same bits, or both NaN: at σ ≈ 1e-150 (below the inputs' range)
                        // with q > 0 the errors overflow, and a NaN's sign is not specified
                        // (it differs between the optimised and the test build).
                        let same = |x: f64, y: f64| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan());
                        for i in 0..2 {
                            for j in 0..2 {
                                let (x, y) = (fast.noise[(i, j)], whole.noise[(i, j)]);
                                assert!(same(x, y), "{kind:?} {s:?}");
                            }
                        }
                        if ev.gain.iter().all(|g| g.is_finite()) {
                            assert!(fast.e.iter().zip(whole.e.iter()).all(|(&x, &y)| same(x, y)), "{kind:?} {s:?}");
                        } else {
                            // Overflowed gains (σ ≈ 1e-150 with q > 0): the generic form's
                            // `NaN·0` spreads NaN into ε_β too; the response is NaN either way.
                            assert!(fast.e[0].is_nan() && whole.e[0].is_nan(), "{kind:?} {s:?}");
                        }
                    }
                }
            }
        }
        assert!(blocks > 10_000, "{blocks}");
    }

    /// The claim behind [`times_shape_phi`]: where [`shape_step`] holds, `A·Φ` without
    /// the products by Φ's zeros has `mul3`'s bits, over every event of every scenario
    /// and over made-up gains with zeros of both signs, huge and tiny entries and Δt = 0.
    #[test]
    fn the_shape_transition_product_without_its_zeros_is_the_whole_one() {
        let same = |x: &Matrix3<f64>, y: &Matrix3<f64>| x.iter().zip(y.iter()).all(|(a, b)| a.to_bits() == b.to_bits());
        let phi = |dt_s: f64| Matrix3::new(1.0, dt_s, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
        let mut checked = 0;
        for s in scenarios() {
            for kind in EstimatorKind::ALL {
                let Some(d) = DesignSteps::new(&s, kind, CovarianceForm::SquareRoot, 1.0) else { continue };
                for ev in d {
                    let a = Matrix3::identity() - ev.gain * ev.h.transpose();
                    if shape_step(&ev, &a) {
                        assert!(same(&times_shape_phi(&a, ev.dt_s), &mul3(&a, &phi(ev.dt_s))), "{kind:?} {s:?}");
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 5_000, "{checked}");
        let values = [0.0, -0.0, 1.0, -1.0, 0.5, -2.5, 1e-300, -1e300, 3.0e-310];
        let mut made_up = 0;
        for &g0 in &values {
            for &g1 in &values {
                for &g2 in &values {
                    for h0 in [1.0, 0.0] {
                        for &hb in &values {
                            for dt_s in [0.0, 1e-3, 0.7] {
                                let a = Matrix3::identity()
                                    - Vector3::new(g0, g1, g2) * Vector3::new(h0, 0.0, hb).transpose();
                                let ev = Event {
                                    t_s: 1.0,
                                    dt_s,
                                    sample: Some(1),
                                    h: Vector3::new(h0, 0.0, hb),
                                    r_true: 1.0,
                                    phi_bias: 1.0,
                                    gain: Vector3::new(g0, g1, g2),
                                    p_filter: Sym2::outer(1.0, 0.0),
                                };
                                if shape_step(&ev, &a) {
                                    assert!(same(&times_shape_phi(&a, dt_s), &mul3(&a, &phi(dt_s))), "{a:?} {dt_s}");
                                    made_up += 1;
                                } else {
                                    assert!(a.iter().any(|x| !x.is_finite()));
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(made_up > 10_000, "{made_up}");
    }

    /// The claim behind reading the monitor's second design from the first: a scale-free
    /// design at `r·(1 + δ)`, stepped on its own, has the first one's gains and the first
    /// one's covariance in its unit, bit for bit; other designs are not scale-free.
    #[test]
    fn a_scale_free_design_at_another_r_is_the_first_rescaled() {
        let factor = 1.0 + PERTURBATION;
        for s in scenarios() {
            for kind in [EstimatorKind::Recursive, EstimatorKind::MemoryLimited, EstimatorKind::Kalman] {
                let mut a = DesignSteps::new(&s, kind, CovarianceForm::SquareRoot, 1.0).expect("recursive");
                let mut b = DesignSteps::new(&s, kind, CovarianceForm::SquareRoot, factor).expect("recursive");
                assert!(a.is_scale_free() && b.is_scale_free());
                assert_eq!(a.start_p_filter_at(factor), b.start.p1_filter);
                let mut events = 0;
                while let Some(ea) = a.next() {
                    let eb = b.next().expect("as many events");
                    assert_eq!(
                        (ea.gain, ea.t_s, ea.h, ea.r_true, ea.phi_bias),
                        (eb.gain, eb.t_s, eb.h, eb.r_true, eb.phi_bias)
                    );
                    assert_eq!(a.p_filter_at(factor), eb.p_filter);
                    events += 1;
                }
                assert!(b.next().is_none() && events + 2 == s.n_samples());
            }
            let mut noisy = s.clone();
            noisy.estimators.q = 1e-3;
            for (sc, kind) in
                [(&noisy, EstimatorKind::Kalman), (&s, EstimatorKind::Augmented), (&s, EstimatorKind::Consider)]
            {
                let d = DesignSteps::new(sc, kind, CovarianceForm::SquareRoot, 1.0).expect("recursive");
                assert!(!d.is_scale_free(), "{kind:?}");
            }
            // With q > 0 the gains do move with r: the claim would be false there.
            let gains = |f| {
                DesignSteps::new(&noisy, EstimatorKind::Kalman, CovarianceForm::SquareRoot, f)
                    .expect("recursive")
                    .map(|e| e.gain)
                    .collect::<Vec<_>>()
            };
            assert_ne!(gains(1.0), gains(factor));
        }
    }

    /// The monitored stream with the second design read from the first gives the points and
    /// sensitivities of the one that designs it again.
    #[test]
    fn the_monitor_reading_a_scale_free_design_gives_the_same_bits() {
        for s in scenarios() {
            for kind in EstimatorKind::ALL.into_iter().filter(|&k| k != EstimatorKind::FixedSample) {
                let with = |reuse: bool| {
                    let steps = DesignSteps::new(&s, kind, CovarianceForm::SquareRoot, 1.0).expect("recursive");
                    let (state, first) = RecursiveState::start(&s, &steps.start, 1.0);
                    let shadow = CurveStream::shadow(&s, kind, &steps, reuse);
                    assert_eq!(shadow.as_ref().map(|sh| sh.design.is_none()), Some(reuse && steps.is_scale_free()));
                    let inner = StreamKind::Recursive { steps, state, first: Some(first), shadow };
                    CurveStream { s: s.clone(), inner }.collect::<Vec<_>>()
                };
                let (read, designed) = (with(true), with(false));
                assert_eq!(read.len() + 1, s.n_samples());
                assert_eq!(read, designed, "{kind:?} in {s:?}");
                assert!(read.iter().all(|p| p.sensitivity.is_finite()));
            }
        }
    }

    /// The filter designed again at `r·(1 + δ)` (never read from the first design) and
    /// propagated: the monitor's second computation, point by point.
    fn shadow_points(s: &Scenario, kind: EstimatorKind) -> Vec<CurvePoint> {
        let factor = 1.0 + PERTURBATION;
        let d = DesignSteps::new(s, kind, CovarianceForm::SquareRoot, factor).expect("recursive");
        let (mut st, first) = RecursiveState::start(s, &d.start, factor);
        let mut out = vec![first];
        for ev in d {
            st.advance(&ev);
            if ev.sample.is_some() {
                out.push(st.point(s, ev.t_s, ev.p_filter));
            }
        }
        out
    }

    /// `end_sensitivity` of a monitored stream is the exact sensitivity of its last point,
    /// as the monitor computes it exactly at every point (the curve and the second design
    /// each computed on their own), in every scenario above and at the edges (two samples,
    /// a sensitivity above the limit, q > 0, the sine read from a table); its reliability
    /// is that of the monitored stream's last point. Several sources have no end-only path.
    #[test]
    fn the_end_sensitivity_is_the_exact_one_of_the_last_point() {
        use crate::analysis::conditioning::{Monitor, end_sensitivity, end_sensitivity_with, is_reliable};
        let mut cases = scenarios();
        let base = cases[0].clone();
        cases.push(Scenario { rate_hz: 1.0, t_max_s: 1.0, ..base.clone() });
        cases.push(Scenario { rate_hz: 1.0, t_max_s: 2.0, ..base.clone() });
        cases.push(Scenario { sigma_am: 1e7, sigma_n: 1e-3, ..base.clone() });
        let mut noisy = base.clone();
        noisy.estimators.q = 0.01;
        cases.push(noisy);
        let (mut reliable, mut unreliable) = (0, 0);
        for s in &cases {
            for kind in EstimatorKind::ALL.into_iter().filter(|&k| k != EstimatorKind::FixedSample) {
                let a: Vec<CurvePoint> = CurveStream::new(s, kind).map(|p| p.point).collect();
                let b = shadow_points(s, kind);
                assert_eq!(a.len(), b.len());
                let mut m = Monitor::default();
                let exact = a.iter().zip(&b).map(|(pa, pb)| m.exact_sensitivity(s, pa, pb)).last().expect("points");
                let end = CurveStream::monitored(s, kind).end_sensitivity();
                assert_eq!(end.map(f64::to_bits), Some(exact.to_bits()), "{kind:?} {s:?}");
                assert_eq!(end_sensitivity(s, kind).to_bits(), exact.to_bits());
                let shapes = SampleShapes::of(s);
                assert_eq!(end_sensitivity_with(s, kind, Some(&shapes)).to_bits(), exact.to_bits());
                let streamed = CurveStream::monitored(s, kind).last().expect("points").sensitivity;
                assert_eq!(is_reliable(exact), is_reliable(streamed), "{kind:?} {s:?}");
                assert!(exact <= streamed, "the stream's value is the exact one or a bound above it");
                if is_reliable(exact) {
                    reliable += 1;
                } else {
                    unreliable += 1;
                }
            }
        }
        assert!(reliable > 20 && unreliable >= 3, "{reliable} reliable, {unreliable} not");
        let mut two = base;
        two.extra_sources.push(crate::model::Source {
            name: "b".to_owned(),
            model: crate::model::SourceModel::Linear,
            tn_s: 30.0,
            sigma_am: 0.5,
            modelled: true,
        });
        for kind in [EstimatorKind::Kalman, EstimatorKind::Consider] {
            assert_eq!(CurveStream::monitored(&two, kind).end_sensitivity(), None);
            let streamed = CurveStream::monitored(&two, kind).last().expect("points").sensitivity;
            assert_eq!(end_sensitivity(&two, kind).to_bits(), streamed.to_bits());
        }
    }
}
