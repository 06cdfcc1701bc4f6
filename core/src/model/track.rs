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

use std::sync::Arc;

use super::random::{NormalStream, source_seed};
use super::source::{Component, Source};
use super::{SampleShapes, Scenario, SourceModel, SvmeModel};
use crate::estimate::filter::CalClock;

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

    /// The source's error at `t_s`, main sample `sample` or a calibration (called in time
    /// order), its components read from `tables` at a main sample where they are held.
    fn value(&mut self, t_s: f64, sample: Option<usize>, tables: &ComponentTables) -> f64 {
        let src = self.src;
        if src.model == SourceModel::GaussMarkov {
            if t_s > self.t_prev {
                let phi = Component::GaussMarkov.transition(t_s - self.t_prev, src.tn_s);
                self.b = phi * self.b + src.sigma_am * (1.0 - phi * phi).max(0.0).sqrt() * self.rng.normal();
            }
            self.t_prev = t_s;
            return self.b;
        }
        src.model
            .components()
            .iter()
            .zip(self.amplitudes)
            .zip(tables)
            .map(|((c, a), table)| a * held_or(table, sample, || c.shape(t_s, src.tn_s)))
            .sum()
    }
}

/// One source's components at the main samples (`None`: not held).
type ComponentTables = [Option<Arc<[f64]>>; 2];

/// `table[k]` at main sample `k` where it is held, else `shape()`.
#[inline(always)]
fn held_or(table: &Option<Arc<[f64]>>, sample: Option<usize>, shape: impl FnOnce() -> f64) -> f64 {
    match (table.as_deref(), sample) {
        (Some(v), Some(k)) if k < v.len() => v[k],
        _ => shape(),
    }
}

/// Every sinusoid a track reads at its main samples, evaluated once for many runs of one
/// scenario (the Monte Carlo's): the first source's shape ([`SampleShapes`]), the
/// random-phase sine's cosine, and each further source's sine and cosine components. The
/// same values as evaluating them ([`Component::shape`]): the same tracks, bit for bit. A
/// linear or constant shape costs less than reading it, and is not held.
#[derive(Clone, Debug, Default)]
pub struct TrackShapes {
    first: SampleShapes,
    /// `cos(2πt/Tn)` of the first source when it is the random-phase sine.
    first_cos: Option<Arc<[f64]>>,
    /// Each further source's components, in `Scenario::extra_sources`' order.
    extras: Arc<[ComponentTables]>,
}

impl TrackShapes {
    /// The sinusoids of a valid scenario's main samples (`n_samples × 8` bytes for each).
    pub fn of(s: &Scenario) -> Self {
        Self::with_first(s, SampleShapes::of(s))
    }

    /// The first source's shape ([`SampleShapes`]).
    pub fn first(&self) -> &SampleShapes {
        &self.first
    }

    /// [`Self::of`] with the first source's shape already sampled (`first`, of `s`).
    pub fn with_first(s: &Scenario, first: SampleShapes) -> Self {
        let table = |c: Component, tn_s: f64| -> Option<Arc<[f64]>> {
            matches!(c, Component::Sin | Component::Cos)
                .then(|| (0..s.n_samples()).map(|k| c.shape(s.t_s(k), tn_s)).collect())
        };
        let first_cos = (s.first_model() == SourceModel::SinePhase).then(|| table(Component::Cos, s.tn_s)).flatten();
        let extras = s
            .extra_sources
            .iter()
            .map(|src| {
                let mut t: ComponentTables = [None, None];
                for (slot, &c) in t.iter_mut().zip(src.model.components()) {
                    *slot = table(c, src.tn_s);
                }
                t
            })
            .collect();
        Self { first, first_cos, extras }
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

/// One measurement of a [`TrackStream`], in time order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Measurement {
    /// A calibration measurement (SVME + calibration noise) at `t_s`.
    Calibration {
        /// Time, s.
        t_s: f64,
        /// The measurement, u.
        z: f64,
    },
    /// Main sample `k`.
    Sample {
        /// Sample index.
        k: usize,
        /// Time, s.
        t_s: f64,
        /// True coordinate `U0 + U̇·t`, u.
        truth: f64,
        /// SVME, u.
        svme: f64,
        /// The measurement, u.
        z: f64,
    },
}

/// Run `run` of a scenario's seed generated one measurement at a time, in constant memory
/// (the Monte Carlo of a long track): the same numbers as [`simulate`], which collects it.
pub struct TrackStream<'a> {
    s: &'a Scenario,
    rng: NormalStream,
    n: usize,
    /// Next main sample.
    i: usize,
    cal: Option<CalClock>,
    cal_sigma: f64,
    gm: bool,
    phase: bool,
    first: f64,
    cos_amp: f64,
    extras: Vec<ExtraSource<'a>>,
    b: f64,
    t_prev: f64,
    shapes: TrackShapes,
}

impl<'a> TrackStream<'a> {
    /// Starts run `run` of a valid scenario (draws its amplitudes).
    pub fn new(s: &'a Scenario, run: u64) -> Self {
        let mut rng = NormalStream::new(s.seed, run);
        let phase = s.first_model() == SourceModel::SinePhase;
        let first = s.sigma_am * rng.normal();
        // The random-phase sine: a·sin + b·cos, each amplitude of variance σ_am²/2.
        let cos_amp = if phase { s.sigma_am * rng.normal() } else { 0.0 };
        let extras =
            s.extra_sources.iter().enumerate().map(|(j, src)| ExtraSource::new(src, s.seed, j + 1, run)).collect();
        Self {
            s,
            rng,
            n: s.n_samples(),
            i: 0,
            cal: CalClock::of(s),
            cal_sigma: s.estimators.calibration.map_or(0.0, |c| c.sigma),
            gm: s.svme == SvmeModel::GaussMarkov,
            phase,
            first,
            cos_amp,
            extras,
            b: first,
            t_prev: 0.0,
            shapes: TrackShapes::default(),
        }
    }

    /// The same run reading every sinusoid at the main samples from `shapes` (of the same
    /// scenario) instead of evaluating it: the same measurements.
    pub fn with_track_shapes(mut self, shapes: TrackShapes) -> Self {
        self.shapes = shapes;
        self
    }

    /// The run's SVME amplitude `ΔUmax` (shape models; 0 for Gauss–Markov), u.
    pub fn amplitude(&self) -> f64 {
        if self.gm { 0.0 } else { self.first }
    }

    /// The SVME at `t_s`, main sample `sample` or a calibration (called in time order: it
    /// advances the processes).
    fn svme_at(&mut self, t_s: f64, sample: Option<usize>, step: bool) -> f64 {
        let s = self.s;
        if self.gm && step && t_s > self.t_prev {
            let phi = s.svme.transition(t_s - self.t_prev, s.tn_s);
            self.b = phi * self.b + s.sigma_am * (1.0 - phi * phi).max(0.0).sqrt() * self.rng.normal();
        }
        self.t_prev = t_s;
        let e = if self.gm {
            self.b
        } else if self.phase {
            // `SampleShapes` holds the sine of a random-phase sine too (`svme` is Sine).
            let sin = match sample {
                Some(k) => self.shapes.first.at(s, k, t_s),
                None => Component::Sin.shape(t_s, s.tn_s),
            };
            let cos = held_or(&self.shapes.first_cos, sample, || Component::Cos.shape(t_s, s.tn_s));
            std::f64::consts::FRAC_1_SQRT_2 * (self.first * sin + self.cos_amp * cos)
        } else {
            let shape = match sample {
                Some(k) => self.shapes.first.at(s, k, t_s),
                None => s.svme.shape(t_s, s.tn_s),
            };
            self.first * shape
        };
        if self.extras.is_empty() {
            return e;
        }
        let tables = &self.shapes.extras;
        e + self
            .extras
            .iter_mut()
            .enumerate()
            .map(|(j, x)| x.value(t_s, sample, tables.get(j).unwrap_or(&[None, None])))
            .sum::<f64>()
    }
}

impl Iterator for TrackStream<'_> {
    type Item = Measurement;

    fn next(&mut self) -> Option<Measurement> {
        if self.i >= self.n {
            return None;
        }
        let t = self.s.t_s(self.i);
        // A calibration strictly before this sample comes first.
        if let Some(clock) = self.cal.as_mut()
            && let Some(tc) = clock.peek()
            && tc < t
        {
            clock.next_j += 1;
            let e = self.svme_at(tc, None, true);
            return Some(Measurement::Calibration { t_s: tc, z: e + self.cal_sigma * self.rng.normal() });
        }
        let k = self.i;
        self.i += 1;
        let e = self.svme_at(t, Some(k), k > 0);
        let truth = self.s.u0 + self.s.u_dot * t;
        Some(Measurement::Sample { k, t_s: t, truth, svme: e, z: truth + e + self.s.sigma_n * self.rng.normal() })
    }
}

/// Simulates run `run` of the scenario's seed.
pub fn simulate(s: &Scenario, run: u64) -> Track {
    simulate_with(s, run, TrackShapes::default())
}

/// [`simulate`] reading the sinusoids at the main samples from `shapes` (of the same
/// scenario): the same track.
pub fn simulate_with(s: &Scenario, run: u64, shapes: TrackShapes) -> Track {
    let n = s.n_samples();
    let mut stream = TrackStream::new(s, run).with_track_shapes(shapes);
    let mut tr = Track {
        t_s: Vec::with_capacity(n),
        truth: Vec::with_capacity(n),
        svme: Vec::with_capacity(n),
        z: Vec::with_capacity(n),
        amplitude: stream.amplitude(),
        ..Track::default()
    };
    for m in stream.by_ref() {
        match m {
            Measurement::Calibration { t_s, z } => {
                tr.cal_t_s.push(t_s);
                tr.z_cal.push(z);
            }
            Measurement::Sample { t_s, truth, svme, z, .. } => {
                tr.t_s.push(t_s);
                tr.truth.push(truth);
                tr.svme.push(svme);
                tr.z.push(z);
            }
        }
    }
    tr
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::scenario::Calibration;

    /// Tracks reading their sinusoids from [`TrackShapes`] are the tracks that evaluate
    /// them, bit for bit: the first source plain or of random phase, further sources of
    /// every model, calibrations between the samples (read by evaluation).
    #[test]
    fn held_sinusoids_give_the_evaluated_tracks_bits() {
        let source = |name: &str, model, tn_s| Source { name: name.into(), model, tn_s, sigma_am: 0.7, modelled: true };
        let base = Scenario { rate_hz: 7.0, tn_s: 13.0, t_max_s: 40.0, sigma_n: 0.2, ..Scenario::default() };
        let mut phase = Scenario { random_phase: true, ..base.clone() };
        phase.extra_sources = vec![
            source("sine", SourceModel::Sine, 5.5),
            source("phase", SourceModel::SinePhase, 9.0),
            source("tilt", SourceModel::Linear, 30.0),
            source("offset", SourceModel::Constant, 30.0),
            source("drift", SourceModel::GaussMarkov, 11.0),
        ];
        let mut calibrated = phase.clone();
        calibrated.estimators.calibration = Some(Calibration { rate_hz: 0.9, sigma: 0.2 });
        let linear = Scenario { svme: SvmeModel::Linear, extra_sources: phase.extra_sources.clone(), ..base.clone() };
        for s in [base, phase, calibrated, linear] {
            assert!(s.validate().is_ok(), "{s:?}");
            let shapes = TrackShapes::of(&s);
            // What is held: the sinusoids, nothing else.
            assert_eq!(shapes.first_cos.is_some(), s.first_model() == SourceModel::SinePhase);
            for (tables, src) in shapes.extras.iter().zip(&s.extra_sources) {
                let sinusoids = src.model.components().iter().filter(|c| matches!(c, Component::Sin | Component::Cos));
                assert_eq!(tables.iter().filter(|t| t.is_some()).count(), sinusoids.count(), "{:?}", src.model);
            }
            for run in 0..3 {
                let evaluated: Vec<Measurement> = TrackStream::new(&s, run).collect();
                let held: Vec<Measurement> = TrackStream::new(&s, run).with_track_shapes(shapes.clone()).collect();
                assert_eq!(evaluated.len(), held.len());
                for (a, b) in evaluated.iter().zip(&held) {
                    // Debug prints every f64 exactly (shortest round trip).
                    assert_eq!(format!("{a:?}"), format!("{b:?}"));
                }
            }
        }
    }
}
