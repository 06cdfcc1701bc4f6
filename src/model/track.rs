//! One simulated track: the true straight trajectory, the SVME, the measurements.
//!
//! Measurements are truth + SVME + white noise at `t_i = i / rate_hz`; calibration
//! measurements (when enabled) see the SVME + their own noise. Random draws, in this
//! order, from the run's own stream: the SVME amplitude (or the Gauss–Markov state at
//! `t = 0`), then for every event in time order (calibrations before a main sample at
//! a later time) the Gauss–Markov innovation (that model only) and the event's noise.
//!
//! Further error sources (`Scenario::extra_sources`) each draw from their own stream
//! (`random::source_seed`), in the same order (amplitudes, or the process at `t = 0`,
//! then the process's innovation at every event); the first source's stream is the
//! scenario's, unchanged. A random-phase sine draws its sine then its cosine amplitude.

use super::random::{NormalStream, source_seed};
use super::source::{Component, Source};
use super::{Scenario, SourceModel, SvmeModel};

/// One further source along a track: its stream, its amplitudes or process state.
struct ExtraSource<'a> {
    src: &'a Source,
    rng: NormalStream,
    amplitudes: [f64; 2],
    b: f64,
    t_prev: f64,
}

impl<'a> ExtraSource<'a> {
    fn new(src: &'a Source, seed: u64, index: usize, run: u64) -> Self {
        let mut rng = NormalStream::new(source_seed(seed, index), run);
        let sd = src.sigma_am * src.model.component_fraction().sqrt();
        let mut amplitudes = [0.0; 2];
        for a in amplitudes.iter_mut().take(src.model.components().len()) {
            *a = sd * rng.normal();
        }
        Self { src, rng, amplitudes, b: amplitudes[0], t_prev: 0.0 }
    }

    /// The source's error at `t_s` (called in time order).
    fn value(&mut self, t_s: f64) -> f64 {
        let src = self.src;
        if src.model == SourceModel::GaussMarkov {
            if t_s > self.t_prev {
                let phi = Component::GaussMarkov.transition(t_s - self.t_prev, src.tn_s);
                self.b = phi * self.b + src.sigma_am * (1.0 - phi * phi).max(0.0).sqrt() * self.rng.normal();
            }
            self.t_prev = t_s;
            return self.b;
        }
        src.model.components().iter().zip(self.amplitudes).map(|(c, a)| a * c.shape(t_s, src.tn_s)).sum()
    }
}

/// A simulated track.
#[derive(Clone, Debug, Default)]
pub struct Track {
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// True coordinate `U0 + U̇·t`, u.
    pub truth: Vec<f64>,
    /// SVME at each sample, u.
    pub svme: Vec<f64>,
    /// Measurements, u.
    pub z: Vec<f64>,
    /// Calibration measurement times, s.
    pub cal_t_s: Vec<f64>,
    /// Calibration measurements (SVME + calibration noise), u.
    pub z_cal: Vec<f64>,
    /// The run's SVME amplitude `ΔUmax` (shape models), u.
    pub amplitude: f64,
}

/// Simulates run `run` of the scenario's seed.
pub fn simulate(s: &Scenario, run: u64) -> Track {
    let mut rng = NormalStream::new(s.seed, run);
    let n = s.n_samples();
    let cal_t_s = s.calibration_times();
    let cal_sigma = s.estimators.calibration.map_or(0.0, |c| c.sigma);
    let gm = s.svme == SvmeModel::GaussMarkov;
    let mut tr = Track {
        t_s: Vec::with_capacity(n),
        truth: Vec::with_capacity(n),
        svme: Vec::with_capacity(n),
        z: Vec::with_capacity(n),
        z_cal: Vec::with_capacity(cal_t_s.len()),
        ..Track::default()
    };
    let phase = s.first_model() == SourceModel::SinePhase;
    let first = s.sigma_am * rng.normal();
    // The random-phase sine: a·sin + b·cos, each amplitude of variance σ_am²/2.
    let cos_amp = if phase { s.sigma_am * rng.normal() } else { 0.0 };
    let first_at = |t: f64| {
        if phase {
            std::f64::consts::FRAC_1_SQRT_2
                * (first * Component::Sin.shape(t, s.tn_s) + cos_amp * Component::Cos.shape(t, s.tn_s))
        } else {
            first * s.svme.shape(t, s.tn_s)
        }
    };
    let mut extras: Vec<ExtraSource<'_>> =
        s.extra_sources.iter().enumerate().map(|(j, src)| ExtraSource::new(src, s.seed, j + 1, run)).collect();
    let mut extra_at = |t: f64| extras.iter_mut().map(|x| x.value(t)).sum::<f64>();
    tr.amplitude = if gm { 0.0 } else { first };
    let mut b = first;
    let mut t_prev = 0.0;
    let gm_step = |rng: &mut NormalStream, t: f64, t_prev: f64, b: &mut f64| {
        if gm && t > t_prev {
            let phi = s.svme.transition(t - t_prev, s.tn_s);
            *b = phi * *b + s.sigma_am * (1.0 - phi * phi).max(0.0).sqrt() * rng.normal();
        }
    };
    let mut cal = cal_t_s.iter().copied().peekable();
    for i in 0..n {
        let t = s.t_s(i);
        while let Some(tc) = cal.next_if(|&tc| tc < t) {
            gm_step(&mut rng, tc, t_prev, &mut b);
            t_prev = tc;
            let e = if gm { b } else { first_at(tc) };
            let e = if s.extra_sources.is_empty() { e } else { e + extra_at(tc) };
            tr.z_cal.push(e + cal_sigma * rng.normal());
        }
        if i > 0 {
            gm_step(&mut rng, t, t_prev, &mut b);
        }
        t_prev = t;
        let e = if gm { b } else { first_at(t) };
        let e = if s.extra_sources.is_empty() { e } else { e + extra_at(t) };
        let truth = s.u0 + s.u_dot * t;
        tr.t_s.push(t);
        tr.truth.push(truth);
        tr.svme.push(e);
        tr.z.push(truth + e + s.sigma_n * rng.normal());
    }
    tr.cal_t_s = cal_t_s;
    tr
}
