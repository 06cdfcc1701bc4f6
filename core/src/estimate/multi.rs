//! The recursive filters of a scenario with several error sources (or one the single-source
//! filters of [`super::filter`] do not cover: a random-phase sine, an unmodelled source).
//!
//! State `x = [U, U̇, β₁ … β_m]`: one `β` per component the filter models (see
//! [`crate::model::source::Component`]): the amplitude of a shape source, the Gauss–Markov
//! state, the sine and cosine amplitudes of a random-phase sine. Only the bias-augmented
//! filter (which estimates them) and the consider filter (which carries them in its
//! covariance without estimating them) model components, and only those of the sources
//! marked `modelled`; the plain filters model none (`m = 0`), exactly as in
//! [`super::filter`]. A measurement is `z = U + Σ_c h_c(t)·β_c + noise` over every
//! component of every source, modelled or not; a calibration measurement `z = Σ_c
//! h_c(t)·β_c + noise`.
//!
//! The start is the exact diffuse one of [`super::filter`] (two-point estimate, `β̂ = 0`).
//! The covariance is kept as `U·D·Uᵀ` ([`UdN`]), state order `[β₁ … β_m, U, U̇]`, in units
//! of the design variance `r` (`σ_n²`, or 1 when `σ_n = 0`), so the gains depend only on
//! ratios. With one modelled source of one of the four classic models this is the same
//! filter as [`super::filter::FilterDesign`] (the same gains within rounding: the time update
//! differs, Gram–Schmidt here, exact in the 3-state factor there).

use nalgebra::Vector2;

use super::EstimatorKind;
use super::filter::{CalClock, Model, Sym2, model_of, two_point_gain};
use super::ud::UdN;
use crate::model::Scenario;
use crate::model::source::Component;

/// One random component of one source, as a filter design sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SourceComponent {
    /// Index of the source in [`Scenario::sources`].
    pub source: usize,
    /// The component.
    pub component: Component,
    /// The source's `Tn`, s.
    pub tn_s: f64,
    /// Variance of the component's state, u² (`σ_am²`, or `σ_am²/2` for each of a
    /// random-phase sine's two).
    pub var: f64,
    /// Index of the component's state among the filter's `β`s; `None` when the filter
    /// does not model it.
    pub state: Option<usize>,
}

impl SourceComponent {
    /// Measurement coefficient at `t_s`.
    pub fn shape(&self, t_s: f64) -> f64 {
        self.component.shape(t_s, self.tn_s)
    }

    /// Transition over `dt_s`.
    pub fn transition(&self, dt_s: f64) -> f64 {
        self.component.transition(dt_s, self.tn_s)
    }
}

/// Every component of every source of `s`, with the states `kind` gives them.
pub fn components(s: &Scenario, kind: EstimatorKind) -> Vec<SourceComponent> {
    let models = model_of(kind, s).is_some_and(|m| m.models_bias);
    let mut out = Vec::new();
    let mut next_state = 0;
    for (i, src) in s.sources().iter().enumerate() {
        let frac = src.model.component_fraction();
        for &component in src.model.components() {
            let state = (models && src.modelled).then(|| {
                next_state += 1;
                next_state - 1
            });
            out.push(SourceComponent {
                source: i,
                component,
                tn_s: src.tn_s,
                var: src.sigma_am * src.sigma_am * frac,
                state,
            });
        }
    }
    out
}

/// The design's start (after the second sample).
#[derive(Clone, Debug)]
pub struct MultiStart {
    /// Which filter.
    pub kind: EstimatorKind,
    /// Number of main samples.
    pub n_samples: usize,
    /// Sample interval, s.
    pub dt_s: f64,
    /// Number of `β` states.
    pub m: usize,
    /// The components, in source order.
    pub components: Vec<SourceComponent>,
    /// The filter's reported `[U, U̇]` covariance after the second sample.
    pub p1_filter: Sym2,
}

/// One event of a multi-source design (the third sample on, and calibrations).
#[derive(Clone, Copy, Debug)]
pub struct MultiEvent<'a> {
    /// Time, s.
    pub t_s: f64,
    /// Time since the previous event, s.
    pub dt_s: f64,
    /// The main sample index, or `None` for a calibration.
    pub sample: Option<usize>,
    /// The filter's model row, order `[U, U̇, β₁ … β_m]`.
    pub h: &'a [f64],
    /// The gain, same order.
    pub gain: &'a [f64],
    /// Transition of each `β` over `dt_s`.
    pub phi: &'a [f64],
    /// True white-noise variance of this measurement, u².
    pub r_true: f64,
    /// The filter's reported `[U, U̇]` covariance after the update, u².
    pub p_filter: Sym2,
}

impl MultiEvent<'_> {
    /// The filter's state `x = [U, U̇, β₁ … β_m]` after this event's measurement `z_u`:
    /// `x ← Φx + K(z − h·Φx)`.
    #[inline]
    pub fn update(&self, x: &mut [f64], z_u: f64) {
        x[0] += self.dt_s * x[1];
        for (b, phi) in x[2..].iter_mut().zip(self.phi) {
            *b *= phi;
        }
        let pred: f64 = self.h.iter().zip(x.iter()).map(|(h, x)| h * x).sum();
        let innov = z_u - pred;
        for (xi, k) in x.iter_mut().zip(self.gain) {
            *xi += k * innov;
        }
    }
}

/// A multi-source filter design computed one event at a time (constant memory).
#[derive(Clone, Debug)]
pub struct MultiSteps {
    s: Scenario,
    model: Model,
    ud: UdN,
    n: usize,
    k: usize,
    t_prev: f64,
    unit: f64,
    q_hat: f64,
    cal_r: f64,
    cal_r_hat: f64,
    cal: Option<CalClock>,
    frozen_gain: Option<Vec<f64>>,
    /// Variance of each `β`, in units of `r`.
    var_hat: Vec<f64>,
    /// The `β` components (state order).
    states: Vec<SourceComponent>,
    h: Vec<f64>,
    gain: Vec<f64>,
    phi: Vec<f64>,
    /// The start.
    pub start: MultiStart,
}

impl MultiSteps {
    /// Starts the design of a recursive filter for a valid scenario; `None` for the fixed sample.
    /// `r_factor` multiplies the design variance (the conditioning monitor's second design).
    pub fn new(s: &Scenario, kind: EstimatorKind, r_factor: f64) -> Option<Self> {
        let model = model_of(kind, s)?;
        let n = s.n_samples();
        let dt = s.dt_s();
        let sd = if s.sigma_n > 0.0 { s.sigma_n } else { 1.0 };
        let unit = sd * sd * r_factor;
        let q_hat = model.q / sd / sd / r_factor;
        let cal_r_hat = s.estimators.calibration.map_or(1.0, |c| (c.sigma / sd) * (c.sigma / sd) / r_factor);
        let comps = components(s, kind);
        let states: Vec<SourceComponent> = comps.iter().filter(|c| c.state.is_some()).copied().collect();
        let m = states.len();
        // Ratios first, squares after (σ² alone may underflow).
        let var_hat: Vec<f64> = states
            .iter()
            .map(|c| {
                let ratio = c.var.sqrt() / sd;
                ratio * ratio / r_factor
            })
            .collect();
        let g = two_point_gain(dt);
        let dim = m + 2;
        let mut ud = UdN::zeros(dim);
        // The start's error is a sum of independent terms (see `filter::DesignSteps::new`),
        // here in the factor's order [β…, U, U̇].
        let n0_var = 1.0 + q_hat * dt * dt * dt / 3.0;
        let mut term = vec![0.0; dim];
        term[m] = g[(0, 0)];
        term[m + 1] = g[(1, 0)];
        ud.rank_one(n0_var, &term);
        term[m] = g[(0, 1)];
        term[m + 1] = g[(1, 1)];
        ud.rank_one(1.0, &term);
        for (i, c) in states.iter().enumerate() {
            let (h0, h1, rho) = (c.shape(0.0), c.shape(dt), c.transition(dt));
            let a = g * Vector2::new(rho * h0, h1);
            term.iter_mut().for_each(|x| *x = 0.0);
            term[i] = -1.0;
            term[m] = a[0];
            term[m + 1] = a[1];
            ud.rank_one(var_hat[i], &term);
            let w = g * Vector2::new(h0 * (1.0 - rho * rho).max(0.0).sqrt(), 0.0);
            if w != Vector2::zeros() {
                term.iter_mut().for_each(|x| *x = 0.0);
                term[m] = w[0];
                term[m + 1] = w[1];
                ud.rank_one(var_hat[i], &term);
            }
        }
        let cal = if model.estimates_bias && m > 0 { CalClock::of(s) } else { None };
        let cal_r = s.estimators.calibration.map_or(1.0, |c| c.sigma * c.sigma);
        let mut steps = Self {
            s: s.clone(),
            model,
            ud,
            n,
            k: 2,
            t_prev: dt,
            unit,
            q_hat,
            cal_r,
            cal_r_hat,
            cal,
            frozen_gain: None,
            var_hat,
            states,
            h: vec![0.0; dim],
            gain: vec![0.0; dim],
            phi: vec![1.0; m],
            start: MultiStart { kind, n_samples: n, dt_s: dt, m, components: comps, p1_filter: Sym2::default() },
        };
        steps.start.p1_filter = steps.p_filter();
        Some(steps)
    }

    fn p_filter(&self) -> Sym2 {
        let m = self.start.m;
        let (u12, d1, d2) = (self.ud.u(m, m + 1), self.ud.d(m), self.ud.d(m + 1));
        Sym2 { p11: (d1 + u12 * u12 * d2).max(0.0), p12: u12 * d2, p22: d2.max(0.0) }.scaled(self.unit)
    }

    /// One predict–update step with the model row in `self.h` (filter order) and variance
    /// `r_hat`; leaves the gain in `self.gain`.
    fn step(&mut self, dt_s: f64, r_hat: f64, fixed: Option<&[f64]>) {
        let m = self.start.m;
        let dim = m + 2;
        for (phi, c) in self.phi.iter_mut().zip(&self.states) {
            *phi = c.transition(dt_s);
        }
        let mut noise_vecs: Vec<(f64, Vec<f64>)> = Vec::new();
        for (i, c) in self.states.iter().enumerate() {
            if c.component.is_process() {
                let phi = self.phi[i];
                let mut g = vec![0.0; dim];
                g[i] = 1.0;
                noise_vecs.push((self.var_hat[i] * (1.0 - phi * phi), g));
            }
        }
        if self.q_hat > 0.0 {
            let mut g1 = vec![0.0; dim];
            g1[m] = 1.0;
            noise_vecs.push((self.q_hat * dt_s * dt_s * dt_s / 12.0, g1));
            let mut g2 = vec![0.0; dim];
            g2[m] = 0.5 * dt_s;
            g2[m + 1] = 1.0;
            noise_vecs.push((self.q_hat * dt_s, g2));
        }
        let noise: Vec<(f64, &[f64])> = noise_vecs.iter().map(|(c, g)| (*c, g.as_slice())).collect();
        self.ud.predict(dt_s, &self.phi, &noise);
        // Factor order [β…, U, U̇] from the filter's [U, U̇, β…].
        let mut h_ud = vec![0.0; dim];
        h_ud[..m].copy_from_slice(&self.h[2..]);
        h_ud[m] = self.h[0];
        h_ud[m + 1] = self.h[1];
        let (k_ud, innov_var) = self.ud.update(&h_ud, r_hat);
        let mut k_opt = vec![0.0; dim];
        k_opt[0] = k_ud[m];
        k_opt[1] = k_ud[m + 1];
        k_opt[2..].copy_from_slice(&k_ud[..m]);
        match fixed {
            Some(k) => self.gain.copy_from_slice(k),
            None => {
                self.gain.copy_from_slice(&k_opt);
                if !self.model.estimates_bias {
                    self.gain[2..].iter_mut().for_each(|x| *x = 0.0);
                }
            }
        }
        // Any other gain: the Joseph form is the optimal update plus (K − K_opt)·S·(K − K_opt)ᵀ.
        let mut dk = vec![0.0; dim];
        dk[..m].iter_mut().zip(&self.gain[2..]).zip(&k_opt[2..]).for_each(|((d, g), k)| *d = g - k);
        dk[m] = self.gain[0] - k_opt[0];
        dk[m + 1] = self.gain[1] - k_opt[1];
        if dk.iter().any(|&x| x != 0.0) {
            self.ud.rank_one(innov_var, &dk);
        }
    }

    /// The next event, or `None` after the last sample.
    pub fn next_event(&mut self) -> Option<MultiEvent<'_>> {
        if self.k >= self.n {
            return None;
        }
        let k = self.k;
        let t_k = self.s.t_s(k);
        if let Some(clock) = self.cal.as_mut()
            && let Some(tc) = clock.peek()
            && tc < t_k
        {
            clock.next_j += 1;
            self.h[0] = 0.0;
            self.h[1] = 0.0;
            for (i, c) in self.states.iter().enumerate() {
                self.h[2 + i] = c.shape(tc);
            }
            let dt_s = tc - self.t_prev;
            self.step(dt_s, self.cal_r_hat, None);
            self.t_prev = tc;
            let p_filter = self.p_filter();
            return Some(MultiEvent {
                t_s: tc,
                dt_s,
                sample: None,
                h: &self.h,
                gain: &self.gain,
                phi: &self.phi,
                r_true: self.cal_r,
                p_filter,
            });
        }
        self.h[0] = 1.0;
        self.h[1] = 0.0;
        for (i, c) in self.states.iter().enumerate() {
            self.h[2 + i] = c.shape(t_k);
        }
        let dt = self.s.dt_s();
        let fixed: Option<Vec<f64>> = match self.model.freeze_at {
            Some(1) => {
                let mut g = vec![0.0; self.h.len()];
                g[0] = 1.0;
                g[1] = 1.0 / dt;
                Some(g)
            }
            Some(f) if k > f => self.frozen_gain.clone(),
            _ => None,
        };
        let dt_s = t_k - self.t_prev;
        self.step(dt_s, 1.0, fixed.as_deref());
        if self.model.freeze_at == Some(k) {
            self.frozen_gain = Some(self.gain.clone());
        }
        self.t_prev = t_k;
        self.k += 1;
        let p_filter = self.p_filter();
        Some(MultiEvent {
            t_s: t_k,
            dt_s,
            sample: Some(k),
            h: &self.h,
            gain: &self.gain,
            phi: &self.phi,
            r_true: self.s.sigma_n * self.s.sigma_n,
            p_filter,
        })
    }
}

/// A multi-source filter design held in memory (for the Monte Carlo and the app):
/// every event's row, gain and transitions in flat arrays.
#[derive(Clone, Debug)]
pub struct MultiDesign {
    /// The start.
    pub start: MultiStart,
    meta: Vec<(f64, f64, Option<usize>, f64, Sym2)>,
    h: Vec<f64>,
    gain: Vec<f64>,
    phi: Vec<f64>,
}

impl MultiDesign {
    /// The whole design of `kind` for a valid scenario; `None` for the fixed sample.
    pub fn new(s: &Scenario, kind: EstimatorKind) -> Option<Self> {
        let mut steps = MultiSteps::new(s, kind, 1.0)?;
        Some(Self::take(&mut steps, usize::MAX))
    }

    /// The next (at most) `max` events of a streamed design, held: one block of a long
    /// track's design (the Monte Carlo streams it block by block in bounded memory).
    pub fn take(steps: &mut MultiSteps, max: usize) -> Self {
        let start = steps.start.clone();
        let mut d = Self { start, meta: Vec::new(), h: Vec::new(), gain: Vec::new(), phi: Vec::new() };
        while d.meta.len() < max
            && let Some(ev) = steps.next_event()
        {
            d.meta.push((ev.t_s, ev.dt_s, ev.sample, ev.r_true, ev.p_filter));
            d.h.extend_from_slice(ev.h);
            d.gain.extend_from_slice(ev.gain);
            d.phi.extend_from_slice(ev.phi);
        }
        d
    }

    /// Number of events.
    pub fn len(&self) -> usize {
        self.meta.len()
    }

    /// True when there are no events (two samples only).
    pub fn is_empty(&self) -> bool {
        self.meta.is_empty()
    }

    /// Event `i`.
    pub fn event(&self, i: usize) -> Option<MultiEvent<'_>> {
        let &(t_s, dt_s, sample, r_true, p_filter) = self.meta.get(i)?;
        let (dim, m) = (self.start.m + 2, self.start.m);
        Some(MultiEvent {
            t_s,
            dt_s,
            sample,
            h: self.h.get(i * dim..(i + 1) * dim)?,
            gain: self.gain.get(i * dim..(i + 1) * dim)?,
            phi: self.phi.get(i * m..(i + 1) * m)?,
            r_true,
            p_filter,
        })
    }

    /// Runs the filter on one measurement stream (as [`super::filter::FilterDesign::run`]).
    pub fn run(&self, z: &[f64], z_cal: &[f64]) -> Vec<[f64; 2]> {
        let mut out = Vec::with_capacity(self.start.n_samples.saturating_sub(1));
        let (Some(&z0), Some(&z1)) = (z.first(), z.get(1)) else {
            return out;
        };
        let dim = self.start.m + 2;
        let mut x = vec![0.0; dim];
        x[0] = z1;
        x[1] = (z1 - z0) / self.start.dt_s;
        out.push([x[0], x[1]]);
        let mut cal = z_cal.iter();
        for i in 0..self.len() {
            let Some(ev) = self.event(i) else { break };
            let meas = match ev.sample {
                Some(k) => z.get(k),
                None => cal.next(),
            };
            let Some(&zk) = meas else { break };
            ev.update(&mut x, zk);
            if ev.sample.is_some() {
                out.push([x[0], x[1]]);
            }
        }
        out
    }
}
