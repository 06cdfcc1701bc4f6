//! Exact error curves per error source, for every estimator, for any list of sources.
//!
//! **Independent sources add in covariance.** Every estimator here is linear in the
//! measurements and exact for a straight line, so its error (estimate − truth) is the sum
//! of its responses to each source's error and to the white noise. The sources are
//! independent of each other and of the noise, so the cross-covariances vanish and the
//! error covariance is `Ψ = Σ_j Ψ_j + Ψ_noise`, entry by entry, where `Ψ_j` is the
//! covariance of the response to source `j` alone *with the gains of the whole scenario*
//! (a filter that models several sources has gains that depend on all of them). A source
//! with several independent components (the random-phase sine's sine and cosine parts)
//! is the sum of theirs in the same way. `tests/budget.rs` checks the sum against the
//! Monte Carlo and each term against an independent computation.
//!
//! Per component `c` the propagation follows `estimate::multi`'s filter event by event,
//! with `ε = x̂ − x` over the filter's state `[U, U̇, β…]` and `A = I − K·hᵀ`:
//! * a shape component the filter models: `ε ← A·Φ·ε` (start `ε_β = −1` per unit amplitude);
//! * a shape component it does not model: `ε ← A·Φ·ε + K·h_c(t)` (its error enters as data);
//! * a Gauss–Markov component it models: `C ← A·(Φ·C·Φᵀ + σ²(1 − φ²)·e_β·e_βᵀ)·Aᵀ`;
//! * a Gauss–Markov component it does not model: the pair `(ε, b)` with the process `b`,
//!   `[ε; b] ← [[A·Φ, φ·K], [0, φ]]·[ε; b] + [K; 1]·w`, `Var w = σ²(1 − φ²)`;
//! * the noise: `N ← A·Φ·N·(A·Φ)ᵀ + K·Kᵀ·r`.
//!
//! The fixed sample's weights do not depend on the sources at all: each shape component's
//! response is `(HᵀH)⁻¹·Σ h·h_c(t)`, each Gauss–Markov one's covariance `(HᵀH)⁻¹·S·(HᵀH)⁻¹`.

use nalgebra::{Matrix2, Vector2};

use super::exact::{CurvePoint, CurveStream};
use crate::estimate::EstimatorKind;
use crate::estimate::filter::{Sym2, two_point_gain};
use crate::estimate::fixed_sample::Gram;
use crate::estimate::multi::{MultiDesign, MultiEvent, MultiSteps, SourceComponent, components};
use crate::model::Scenario;

/// The error components of every source after one sample. Error = estimate − truth.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SourcesPoint {
    /// Time of the last sample used, s.
    pub t_s: f64,
    /// Covariance of (position at `t_s`, velocity) from each source, in source order, u², u²/s, u²/s².
    pub sources: Vec<Sym2>,
    /// Covariance from the white noise.
    pub noise: Sym2,
    /// The estimator's own reported covariance.
    pub reported: Sym2,
}

impl SourcesPoint {
    /// The SVME part: the sum over the sources.
    pub fn svme(&self) -> Sym2 {
        self.sources.iter().fold(Sym2::default(), |a, b| a.plus(b))
    }

    /// The total: every source plus the noise.
    pub fn total(&self) -> Sym2 {
        self.svme().plus(&self.noise)
    }

    /// As a [`CurvePoint`]: the SVME covariances are the sum over the sources; `e0`, `v`,
    /// `en` are the RMS of that sum per unit `σ_am` of the first source (`scale`), as for
    /// the Gauss–Markov model (per unit 1 when `scale` is 0).
    pub fn to_curve_point(&self, scale: f64) -> CurvePoint {
        let svme = self.svme();
        let psi0 = svme.to_epoch0(self.t_s);
        let k = if scale > 0.0 { 1.0 / scale } else { 1.0 };
        CurvePoint {
            t_s: self.t_s,
            e0: psi0.p11.max(0.0).sqrt() * k,
            v: svme.p22.max(0.0).sqrt() * k,
            en: svme.p11.max(0.0).sqrt() * k,
            svme_psi0: psi0,
            svme_psin: svme,
            noise_psin: self.noise,
            reported_psin: self.reported,
        }
    }
}

/// Row-major `dim × dim` helpers.
fn mat_vec(a: &[f64], x: &[f64], dim: usize) -> Vec<f64> {
    (0..dim).map(|i| (0..dim).map(|j| a[i * dim + j] * x[j]).sum()).collect()
}

/// `a·p·aᵀ`, row-major.
fn sandwich(a: &[f64], p: &[f64], dim: usize) -> Vec<f64> {
    let mut ap = vec![0.0; dim * dim];
    for i in 0..dim {
        for k in 0..dim {
            let aik = a[i * dim + k];
            if aik != 0.0 {
                for j in 0..dim {
                    ap[i * dim + j] += aik * p[k * dim + j];
                }
            }
        }
    }
    let mut out = vec![0.0; dim * dim];
    for i in 0..dim {
        for j in 0..dim {
            let mut acc = 0.0;
            for k in 0..dim {
                acc += ap[i * dim + k] * a[j * dim + k];
            }
            out[i * dim + j] = acc;
        }
    }
    out
}

fn uv_block(p: &[f64], dim: usize) -> Sym2 {
    Sym2 { p11: p[0].max(0.0), p12: 0.5 * (p[1] + p[dim]), p22: p[dim + 1].max(0.0) }
}

/// The exact error state of a multi-source filter, per component.
#[derive(Clone, Debug)]
struct MultiState {
    dim: usize,
    n_sources: usize,
    comps: Vec<SourceComponent>,
    /// Per component: the response `ε` (shape) or the covariance (Gauss–Markov; with the
    /// process appended when the filter does not model it).
    resp: Vec<Vec<f64>>,
    noise: Vec<f64>,
    factor: f64,
    /// Work space: `A·Φ`.
    af: Vec<f64>,
}

impl MultiState {
    fn start(s: &Scenario, comps: &[SourceComponent], m: usize, factor: f64) -> Self {
        let dim = m + 2;
        let dt = s.dt_s();
        let g = two_point_gain(dt);
        let mut resp = Vec::with_capacity(comps.len());
        for c in comps {
            let (h0, h1) = (c.shape(0.0), c.shape(dt));
            if !c.component.is_process() {
                let e = g * Vector2::new(h0, h1);
                let mut v = vec![0.0; dim];
                v[0] = e[0] * factor;
                v[1] = e[1] * factor;
                if let Some(i) = c.state {
                    v[2 + i] = -factor;
                }
                resp.push(v);
                continue;
            }
            let rho = c.transition(dt);
            let cov_b = Matrix2::new(h0 * h0, rho * h0 * h1, rho * h0 * h1, h1 * h1) * c.var;
            let cuv = g * cov_b * g.transpose();
            let cross = g * Vector2::new(rho * h0, h1) * c.var;
            let d = if c.state.is_some() { dim } else { dim + 1 };
            let mut p = vec![0.0; d * d];
            p[0] = cuv[(0, 0)];
            p[1] = cuv[(0, 1)];
            p[d] = cuv[(1, 0)];
            p[d + 1] = cuv[(1, 1)];
            // The filter's β estimate is 0: ε_β = −b₁ (modelled); the process b₁ itself (not).
            let (idx, sign) = match c.state {
                Some(i) => (2 + i, -1.0),
                None => (dim, 1.0),
            };
            p[idx] = sign * cross[0];
            p[d + idx] = sign * cross[1];
            p[idx * d] = sign * cross[0];
            p[idx * d + 1] = sign * cross[1];
            p[idx * d + idx] = c.var;
            resp.push(p.iter().map(|x| x * factor).collect());
        }
        let nuv = g * g.transpose() * (s.sigma_n * s.sigma_n);
        let mut noise = vec![0.0; dim * dim];
        noise[0] = nuv[(0, 0)] * factor;
        noise[1] = nuv[(0, 1)] * factor;
        noise[dim] = nuv[(1, 0)] * factor;
        noise[dim + 1] = nuv[(1, 1)] * factor;
        Self { dim, n_sources: s.n_sources(), comps: comps.to_vec(), resp, noise, factor, af: vec![0.0; dim * dim] }
    }

    fn point(&self, t_s: f64, reported: Sym2) -> SourcesPoint {
        let mut sources = vec![Sym2::default(); self.n_sources];
        for (c, r) in self.comps.iter().zip(&self.resp) {
            let cov = if c.component.is_process() {
                let d = if c.state.is_some() { self.dim } else { self.dim + 1 };
                uv_block(r, d)
            } else {
                Sym2::outer(r[0], r[1]).scaled(c.var)
            };
            if let Some(slot) = sources.get_mut(c.source) {
                *slot = slot.plus(&cov);
            }
        }
        SourcesPoint { t_s, sources, noise: uv_block(&self.noise, self.dim), reported }
    }

    fn advance(&mut self, ev: &MultiEvent<'_>) {
        let dim = self.dim;
        // A·Φ with A = I − K·hᵀ, Φ = [[1, Δt], [0, 1]] ⊕ diag(φ).
        let mut phi_m = vec![0.0; dim * dim];
        phi_m[0] = 1.0;
        phi_m[1] = ev.dt_s;
        phi_m[dim + 1] = 1.0;
        for (i, p) in ev.phi.iter().enumerate() {
            phi_m[(2 + i) * dim + 2 + i] = *p;
        }
        for i in 0..dim {
            for j in 0..dim {
                let mut acc = phi_m[i * dim + j];
                for k in 0..dim {
                    acc -= ev.gain[i] * ev.h[k] * phi_m[k * dim + j];
                }
                self.af[i * dim + j] = acc;
            }
        }
        let a: Vec<f64> = (0..dim * dim)
            .map(|ij| {
                let (i, j) = (ij / dim, ij % dim);
                f64::from(u8::from(i == j)) - ev.gain[i] * ev.h[j]
            })
            .collect();
        let t = ev.t_s;
        for (c, r) in self.comps.iter().zip(self.resp.iter_mut()) {
            let phi_c = c.transition(ev.dt_s);
            match (c.component.is_process(), c.state) {
                (false, Some(_)) => *r = mat_vec(&self.af, r, dim),
                (false, None) => {
                    let input = c.shape(t) * self.factor;
                    let mut next = mat_vec(&self.af, r, dim);
                    for (x, k) in next.iter_mut().zip(ev.gain) {
                        *x += k * input;
                    }
                    *r = next;
                }
                (true, Some(i)) => {
                    let mut pred = sandwich(&phi_m, r, dim);
                    pred[(2 + i) * dim + 2 + i] += c.var * (1.0 - phi_c * phi_c) * self.factor;
                    *r = sandwich(&a, &pred, dim);
                }
                (true, None) => {
                    let d = dim + 1;
                    let mut big = vec![0.0; d * d];
                    for i in 0..dim {
                        for j in 0..dim {
                            big[i * d + j] = self.af[i * dim + j];
                        }
                        big[i * d + dim] = phi_c * ev.gain[i];
                    }
                    big[dim * d + dim] = phi_c;
                    let mut next = sandwich(&big, r, d);
                    let w = c.var * (1.0 - phi_c * phi_c) * self.factor;
                    for i in 0..d {
                        let gi = if i < dim { ev.gain[i] } else { 1.0 };
                        for j in 0..d {
                            let gj = if j < dim { ev.gain[j] } else { 1.0 };
                            next[i * d + j] += gi * gj * w;
                        }
                    }
                    *r = next;
                }
            }
        }
        let mut noise = sandwich(&self.af, &self.noise, dim);
        for i in 0..dim {
            for j in 0..dim {
                noise[i * dim + j] += ev.gain[i] * ev.gain[j] * ev.r_true * self.factor;
            }
        }
        self.noise = noise;
    }
}

/// The fixed sample's running sums for several components.
#[derive(Clone, Debug)]
struct FixedMulti {
    i: usize,
    n: usize,
    n_sources: usize,
    comps: Vec<SourceComponent>,
    gram: Gram,
    /// Per component: `Σ h·h_c(t)` (shape), or `(S, w, rho)` of the Gauss–Markov sums.
    rhs: Vec<Vector2<f64>>,
    big_s: Vec<Matrix2<f64>>,
    w: Vec<Vector2<f64>>,
    h_prev: Vector2<f64>,
}

impl FixedMulti {
    fn new(s: &Scenario) -> Self {
        let comps = components(s, EstimatorKind::FixedSample);
        let k = comps.len();
        Self {
            i: 0,
            n: s.n_samples(),
            n_sources: s.n_sources(),
            comps,
            gram: Gram::default(),
            rhs: vec![Vector2::zeros(); k],
            big_s: vec![Matrix2::zeros(); k],
            w: vec![Vector2::zeros(); k],
            h_prev: Vector2::zeros(),
        }
    }

    fn add(&mut self, s: &Scenario) -> Option<(usize, f64)> {
        if self.i >= self.n {
            return None;
        }
        let i = self.i;
        let t = s.t_s(i);
        let h = Vector2::new(1.0, t);
        self.gram.add(t);
        for (j, c) in self.comps.iter().enumerate() {
            if c.component.is_process() {
                // S = Σᵢⱼ hᵢ hⱼᵀ ρ^|i−j| by a running sum, w = Σ_{i<n} ρ^{n−i} hᵢ.
                if i > 0 {
                    self.w[j] = (self.w[j] + self.h_prev) * c.transition(s.dt_s());
                }
                self.big_s[j] += h * h.transpose() + self.w[j] * h.transpose() + h * self.w[j].transpose();
            } else {
                self.rhs[j] += h * c.shape(t);
            }
        }
        self.h_prev = h;
        self.i += 1;
        Some((i, t))
    }

    fn point(&self, s: &Scenario, t: f64) -> Option<SourcesPoint> {
        let inv = self.gram.matrix().try_inverse()?;
        let to_now = Matrix2::new(1.0, t, 0.0, 1.0);
        let inv_now = to_now * inv * to_now.transpose();
        let mut sources = vec![Sym2::default(); self.n_sources];
        for (j, c) in self.comps.iter().enumerate() {
            let cov = if c.component.is_process() {
                let covn = to_now * (inv * self.big_s[j] * inv) * to_now.transpose();
                Sym2::from_matrix(&covn).scaled(c.var)
            } else {
                let theta = inv * self.rhs[j];
                Sym2::outer(theta[0] + theta[1] * t, theta[1]).scaled(c.var)
            };
            if let Some(slot) = sources.get_mut(c.source) {
                *slot = slot.plus(&cov);
            }
        }
        Some(SourcesPoint {
            t_s: t,
            sources,
            noise: Sym2::from_matrix(&(inv_now * (s.sigma_n * s.sigma_n))),
            reported: Sym2::from_matrix(&(inv_now * s.design_r())),
        })
    }
}

// One stream per curve, never in a collection: the size difference costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
enum Inner {
    /// One classic source: the single-source curves themselves (the same bits).
    Single(Box<CurveStream>),
    Fixed(FixedMulti),
    Recursive {
        steps: MultiSteps,
        state: MultiState,
        first: Option<SourcesPoint>,
    },
}

/// Exact per-source curves computed one sample at a time, in constant memory: a point per
/// sample from the second on. Works for any scenario, one source or many.
#[derive(Clone, Debug)]
pub struct SourcesStream {
    s: Scenario,
    inner: Inner,
}

impl SourcesStream {
    /// The per-source curves of `kind` for a valid scenario. A one-source scenario of a
    /// classic model gives exactly the numbers of [`CurveStream`] (its SVME part as the one source).
    pub fn new(s: &Scenario, kind: EstimatorKind) -> Self {
        if s.is_single_source() {
            return Self { s: s.clone(), inner: Inner::Single(Box::new(CurveStream::new(s, kind))) };
        }
        Self::with_factor(s, kind, 1.0)
    }

    /// The multi-source computation even for a one-source scenario (for tests comparing it
    /// with the single-source filters).
    pub fn general(s: &Scenario, kind: EstimatorKind) -> Self {
        Self::with_factor(s, kind, 1.0)
    }

    /// The same with the design variance and every input times `factor` (the conditioning
    /// monitor's second computation uses `1 + δ`).
    pub(crate) fn with_factor(s: &Scenario, kind: EstimatorKind, factor: f64) -> Self {
        let inner = match MultiSteps::new(s, kind, factor) {
            None => Inner::Fixed(FixedMulti::new(s)),
            Some(steps) => {
                let state = MultiState::start(s, &steps.start.components, steps.start.m, factor);
                let first = state.point(s.t_s(1), steps.start.p1_filter);
                Inner::Recursive { steps, state, first: Some(first) }
            }
        };
        Self { s: s.clone(), inner }
    }

    /// Number of points the stream yields.
    pub fn len_points(&self) -> usize {
        self.s.n_samples().saturating_sub(1)
    }
}

impl Iterator for SourcesStream {
    type Item = SourcesPoint;

    fn next(&mut self) -> Option<SourcesPoint> {
        let s = &self.s;
        match &mut self.inner {
            Inner::Single(stream) => {
                let p = stream.next()?.point;
                Some(SourcesPoint {
                    t_s: p.t_s,
                    sources: vec![p.svme_psin],
                    noise: p.noise_psin,
                    reported: p.reported_psin,
                })
            }
            Inner::Fixed(st) => loop {
                let (i, t) = st.add(s)?;
                if i == 0 {
                    continue;
                }
                if let Some(p) = st.point(s, t) {
                    return Some(p);
                }
            },
            Inner::Recursive { steps, state, first } => {
                if let Some(p) = first.take() {
                    return Some(p);
                }
                loop {
                    let ev = steps.next_event()?;
                    state.advance(&ev);
                    if ev.sample.is_some() {
                        return Some(state.point(ev.t_s, ev.p_filter));
                    }
                }
            }
        }
    }
}

/// The per-source curves of a stored design (`None`: the fixed sample).
pub fn sources_curves_with(s: &Scenario, kind: EstimatorKind, design: Option<&MultiDesign>) -> Vec<SourcesPoint> {
    let Some(d) = design else {
        return SourcesStream::new(s, kind).collect();
    };
    let mut state = MultiState::start(s, &d.start.components, d.start.m, 1.0);
    let mut out = Vec::with_capacity(d.start.n_samples.saturating_sub(1));
    out.push(state.point(s.t_s(1), d.start.p1_filter));
    for i in 0..d.len() {
        let Some(ev) = d.event(i) else { break };
        state.advance(&ev);
        if ev.sample.is_some() {
            out.push(state.point(ev.t_s, ev.p_filter));
        }
    }
    out
}

/// The exact per-source curves of `kind` for a valid scenario: a point per sample from the second on.
pub fn sources_curves(s: &Scenario, kind: EstimatorKind) -> Vec<SourcesPoint> {
    SourcesStream::new(s, kind).collect()
}

/// The exact per-source error components of `kind` at the last sample with `t ≤ t_s`
/// (the last sample when `t_s` is `None`).
pub fn sources_at(s: &Scenario, kind: EstimatorKind, t_s: Option<f64>) -> Option<SourcesPoint> {
    let mut last = None;
    for p in SourcesStream::new(s, kind) {
        if is_after(p.t_s, t_s) {
            break;
        }
        last = Some(p);
    }
    last
}

/// Whether a point at `point_t_s` comes after the time `t_s` ([`sources_at`]; never for
/// `None`, the last sample), with a tolerance of 1e-12 for a time typed in decimal.
pub(crate) fn is_after(point_t_s: f64, t_s: Option<f64>) -> bool {
    t_s.is_some_and(|t| point_t_s > t * (1.0 + 1e-12) + 1e-12)
}
