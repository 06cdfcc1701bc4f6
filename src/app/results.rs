//! Everything the views draw, computed from the settings when a parameter changes
//! (never inside drawing code). No egui here.

mod sliced;

use web_time::Instant;

use super::coincide::{self, Scale};
use super::i18n::fill;
use super::settings::Settings;
use crate::analysis::closed_form::{self, ClosedForm};
use crate::analysis::conditioning::{Conditioning, conditioning};
use crate::analysis::exact::{ErrorCurves, sources_points_with};
use crate::analysis::monte_carlo::McResult;
use crate::analysis::sources::SourcesPoint;
use crate::estimate::filter::{FilterDesign, same_filter};
use crate::estimate::{EstimatorKind, fixed_sample};
use crate::model::track::{Track, TrackShapes, simulate_with};
use crate::model::{SampleShapes, Scenario, SvmeModel};
use sliced::KindInProgress;

/// Most samples the live views compute; beyond it the rate is reduced, with a notice.
pub const LIVE_MAX_SAMPLES: usize = 100_000;
/// Most Monte Carlo run × sample steps computed in the same frame; more goes to the background.
pub const SYNC_MC_STEPS: f64 = 400_000.0;
/// Most Monte Carlo run × sample steps the app starts at all.
pub const APP_MAX_MC_STEPS: f64 = 2.0e9;
/// Faded Monte Carlo tracks drawn in the tracks view.
pub const FADED_TRACKS: usize = 8;
/// Most estimates held of a faded track: the tracks view draws no more points of a line, so
/// a faded track is held thinned to them (at the sample cap, all of them in full would
/// take ~770 bytes a sample, 40 % of the results).
pub const FADED_POINTS: usize = 1500;
/// Most per-source points held of a several-source curve ([`Results::sources`]): the error
/// view's by-source lines draw no more (every [`line_stride`]-th, and the last).
pub const SOURCE_POINTS: usize = 3000;
/// Points of the paper's continuous curve.
const CLOSED_POINTS: usize = 400;

/// An estimator's estimates along one track: `[U, U̇]` from sample 1 on, at every sample or
/// (a faded track, [`FADED_POINTS`]) at every `every`-th.
#[derive(Clone, Debug)]
pub struct TrackEstimates {
    /// The estimator.
    pub kind: EstimatorKind,
    /// `[U, U̇]` after samples 1, 1 + `every`, 1 + 2·`every`, …
    pub values: Vec<[f64; 2]>,
    /// Samples from one value to the next: 1 unless thinned.
    pub every: usize,
}

impl TrackEstimates {
    /// Estimates after every sample from sample 1 on.
    pub fn every_sample(kind: EstimatorKind, values: Vec<[f64; 2]>) -> Self {
        Self { kind, values, every: 1 }
    }

    /// The sample index (0 = the first measurement) of `values[i]`.
    pub fn sample_of(&self, i: usize) -> usize {
        1 + i * self.every
    }

    /// The estimate after sample `k`, if it is held.
    pub fn at_sample(&self, k: usize) -> Option<[f64; 2]> {
        let i = k.checked_sub(1)?;
        if i % self.every != 0 {
            return None;
        }
        self.values.get(i / self.every).copied()
    }

    /// Keeps every `⌈n / max_points⌉`-th of the `n` values (the first among them), so that
    /// at most `max_points` are left: the points the tracks view would draw of the whole.
    pub fn thin_to(&mut self, max_points: usize) {
        let stride = line_stride(self.values.len(), max_points);
        if stride == 1 {
            return;
        }
        self.values = self.values.iter().step_by(stride).copied().collect();
        self.every *= stride;
    }
}

/// Every `line_stride(n, max)`-th of `n` points (the first among them) keeps at most `max`:
/// the tracks view's lines, and the faded tracks held at the points those lines take.
pub fn line_stride(n: usize, max_points: usize) -> usize {
    n.div_ceil(max_points.max(1)).max(1)
}

/// Whether point `i` of `n` is on a line of at most `max_points` (and one more): every
/// [`line_stride`]-th, and the last, where a budget is read.
pub fn on_line(i: usize, n: usize, max_points: usize) -> bool {
    i % line_stride(n, max_points) == 0 || i + 1 == n
}

/// Results for the current settings.
#[derive(Clone, Debug)]
pub struct Results {
    /// The scenario as computed (after any cap).
    pub scenario: Scenario,
    /// Exact curves of each enabled estimator.
    pub curves: Vec<ErrorCurves>,
    /// Per curve, the first earlier estimator whose curves it coincides with to rounding
    /// ([`coincide`]): one hides the other on the screen.
    pub same_as: Vec<Option<EstimatorKind>>,
    /// The paper's continuous curve (fixed sample), where a closed form exists.
    pub closed: Vec<(f64, ClosedForm)>,
    /// The highlighted run.
    pub track: Track,
    /// Each enabled estimator on the highlighted run.
    pub estimates: Vec<TrackEstimates>,
    /// Faded Monte Carlo tracks: the estimates of each enabled estimator, thinned to
    /// [`FADED_POINTS`] (what the tracks view draws).
    pub faded: Vec<Vec<TrackEstimates>>,
    /// Per curve of several sources, each source's part of it at every
    /// [`line_stride`]`(n, SOURCE_POINTS)`-th point and the last (the by-source lines, taken
    /// with the curve so that no frame computes them); empty for a single source.
    pub sources: Vec<Vec<SourcesPoint>>,
    /// How much each enabled estimator's exact curve depends on rounding
    /// ([`crate::analysis::conditioning`]): the stretches it decides are shaded.
    pub conditioning: Vec<Conditioning>,
    /// Time the computation took, ms.
    pub compute_ms: f64,
    /// Caps applied, for the status bar.
    pub notices: Vec<Notice>,
}

/// A cap applied to the computation, for the status bar. It keeps its numbers and is
/// worded when shown ([`std::fmt::Display`]), so it follows a change of language without a
/// recomputation.
#[derive(Clone, Debug, PartialEq)]
pub enum Notice {
    /// The live views reduced the sample rate to stay within [`LIVE_MAX_SAMPLES`].
    RateCapped {
        /// The rate asked for, Hz.
        rate_hz: f64,
        /// The tracking time, s.
        t_max_s: f64,
        /// Samples at the rate asked for.
        n_samples: usize,
        /// The rate the live views use, Hz.
        live_rate_hz: f64,
    },
    /// The Monte Carlo runs were reduced to stay within [`APP_MAX_MC_STEPS`].
    McCapped {
        /// Runs asked for.
        runs: usize,
        /// Samples of a track.
        n_samples: usize,
        /// Enabled estimators.
        estimators: usize,
        /// The limit of run × sample steps.
        max_steps: f64,
        /// Runs done.
        capped_runs: usize,
    },
}

impl Notice {
    /// The text in the current language.
    pub fn text(&self) -> String {
        match *self {
            Self::RateCapped { rate_hz, t_max_s, n_samples, live_rate_hz } => fill(
                "{rate} Hz × {t_max} s would be {n} samples: live views use {live_rate} Hz (CLI computes any size)",
                &[
                    ("rate", &format!("{rate_hz:.4}")),
                    ("t_max", &format!("{t_max_s:.0}")),
                    ("n", &n_samples),
                    ("live_rate", &format!("{live_rate_hz:.4}")),
                ],
            ),
            Self::McCapped { runs, n_samples, estimators, max_steps, capped_runs } => fill(
                "Monte Carlo capped: {runs} runs × {n} samples × {k} estimators exceeds {max} steps; runs reduced to {capped}",
                &[
                    ("runs", &runs),
                    ("n", &n_samples),
                    ("k", &estimators),
                    ("max", &format!("{max_steps:.0e}")),
                    ("capped", &capped_runs),
                ],
            ),
        }
    }

    /// Whether the text (in the current language) contains `pattern`.
    pub fn contains(&self, pattern: &str) -> bool {
        self.text().contains(pattern)
    }
}

impl std::fmt::Display for Notice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text())
    }
}

/// The scenario the live views use: the settings' one, with the rate capped so that
/// the track has at most [`LIVE_MAX_SAMPLES`] samples.
pub fn live_scenario(settings: &Settings) -> (Scenario, Option<Notice>) {
    let mut s = settings.scenario.clone();
    if s.n_samples() > LIVE_MAX_SAMPLES {
        let rate = ((LIVE_MAX_SAMPLES - 1) as f64 / s.t_max_s).max(1e-3);
        let note =
            Notice::RateCapped { rate_hz: s.rate_hz, t_max_s: s.t_max_s, n_samples: s.n_samples(), live_rate_hz: rate };
        s.rate_hz = rate;
        return (s, Some(note));
    }
    (s, None)
}

/// Refuses what the live views cannot compute within a frame and that lowering the rate
/// does not fix: more than [`LIVE_MAX_SAMPLES`] calibration measurements.
pub fn check_live(s: &Scenario) -> Result<(), crate::model::ScenarioError> {
    if let Some(cal) = s.estimators.calibration {
        if cal.rate_hz * s.t_max_s > LIVE_MAX_SAMPLES as f64 {
            return Err(crate::model::ScenarioError {
                field: "calibration.rate_hz",
                value: crate::model::ranges::short_number(cal.rate_hz),
                range: "calibration.rate_hz × t_max_s must be at most 100,000 measurements in the live views (the CLI computes more)",
            });
        }
    }
    Ok(())
}

/// Runs an estimator (its gains computed once: `design`, `None` for the fixed sample) on one track.
pub fn estimate_track(kind: EstimatorKind, design: Option<&FilterDesign>, tr: &Track) -> TrackEstimates {
    let values = match design {
        Some(d) => d.run(&tr.z, &tr.z_cal),
        None => fixed_sample::run(&tr.t_s, &tr.z),
    };
    TrackEstimates::every_sample(kind, values)
}

/// [`estimate_track`] on several tracks, a recursive filter's gains read once for all.
pub fn estimate_tracks(kind: EstimatorKind, design: Option<&FilterDesign>, tracks: &[&Track]) -> Vec<TrackEstimates> {
    match design {
        Some(d) => d
            .run_many(&measurements(tracks))
            .into_iter()
            .map(|values| TrackEstimates::every_sample(kind, values))
            .collect(),
        None => tracks.iter().map(|t| estimate_track(kind, None, t)).collect(),
    }
}

/// Each track's measurements `(z, z_cal)`, as the filters take them.
fn measurements<'a>(tracks: &[&'a Track]) -> Vec<(&'a [f64], &'a [f64])> {
    tracks.iter().map(|t| (&t.z[..], &t.z_cal[..])).collect()
}

/// The paper's continuous fixed-sample curve for this SVME model, if it has one.
pub fn closed_form_of(svme: SvmeModel) -> Option<fn(f64, f64) -> ClosedForm> {
    match svme {
        SvmeModel::Sine => Some(closed_form::sine_corrected),
        SvmeModel::Linear => Some(closed_form::linear_corrected),
        SvmeModel::Constant => Some(closed_form::constant),
        SvmeModel::GaussMarkov => None,
    }
}

/// Run × sample steps of a Monte Carlo of the enabled estimators.
pub fn mc_steps(s: &Scenario, settings: &Settings) -> f64 {
    settings.mc_runs as f64 * s.n_samples() as f64 * settings.enabled_kinds().len() as f64
}

/// How many cores a recompute may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cores {
    /// This thread alone (the benches' one-core figures; always so in the browser).
    One,
    /// Every core, when the work pays for the threads ([`PARALLEL_MIN_STEPS`]; native only).
    All,
    /// Every core but one, left to the frames ([`Cores::threads`]): the app's background
    /// recompute, so that a drag's frames are not kept waiting for a core.
    BesideFrames,
}

impl Cores {
    /// Threads a recompute may use: 1, every core, or every core but one (at least 1).
    pub fn threads(self) -> usize {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        match self {
            Self::One => 1,
            Self::All => cores,
            Self::BesideFrames => cores.saturating_sub(1).max(1),
        }
    }
}

/// Fewest sample × estimator steps for which a recompute spreads its estimators over the
/// cores: below it (~2 ms of work) starting the threads costs more than it gains.
pub const PARALLEL_MIN_STEPS: usize = 60_000;

/// Computes everything but a large Monte Carlo, on every core when that pays.
pub fn compute(settings: &Settings) -> Results {
    compute_on(settings, Cores::All)
}

/// [`compute`] on the given cores: the same results either way.
pub fn compute_on(settings: &Settings, cores: Cores) -> Results {
    let mut partial = Partial::new(settings);
    partial.run_all(cores);
    partial.finish()
}

/// What [`kind_results`] gives for one estimator: its curves, their conditioning and its
/// estimates along the tracks.
pub type KindResults = (ErrorCurves, Conditioning, Vec<TrackEstimates>, Vec<SourcesPoint>);

/// An estimator's results with its curve's [`coincide::scale`].
type Computed = (KindResults, Scale);

/// Most points of an estimator that one [`Partial::step`] computes: about 1 ms of the
/// costliest estimator in the browser, so that a slice never takes a frame.
pub const SLICE_POINTS: usize = 4096;

/// A recompute in progress: everything but the estimators is computed when it is made,
/// then each distinct estimator is computed by a [`step`](Self::step) (or all of them by
/// [`run_all`](Self::run_all)), and [`finish`](Self::finish) gives the [`Results`]. The
/// same results however it is stepped.
///
/// An estimator that is the same filter as one listed before it ([`computed_as`]: the
/// Kalman filter at `q = 0` is the growing-memory filter) is computed once and its results
/// copied under its own name.
#[derive(Debug)]
pub struct Partial {
    /// Time spent computing so far, ms (a recompute stepped over frames is idle between them).
    busy_ms: f64,
    s: Scenario,
    notices: Vec<Notice>,
    /// The enabled estimators, in order.
    kinds: Vec<EstimatorKind>,
    /// Those computed (the others are copies of one of these), in order.
    own: Vec<EstimatorKind>,
    closed: Vec<(f64, ClosedForm)>,
    /// Every source's sinusoids at every sample, for the tracks; its first source's shape
    /// ([`TrackShapes::first`]) for every design too.
    track_shapes: TrackShapes,
    /// The run of the highlighted track (the faded ones are the next runs).
    first_run: u64,
    /// The highlighted track, then the faded ones: simulated one a [`step`](Self::step),
    /// before any estimator.
    tracks: Vec<Track>,
    /// The results of `own`, in order, so far, each with its curve's [`coincide::scale`]
    /// (taken beside it).
    computed: Vec<Computed>,
    /// The next of `own`, part computed by [`step`](Self::step).
    current: Option<KindInProgress>,
}

impl Partial {
    /// The recompute of `settings`, before any estimator.
    pub fn new(settings: &Settings) -> Self {
        let start = Instant::now();
        let (s, note) = live_scenario(settings);
        let mut notices: Vec<Notice> = note.into_iter().collect();
        let kinds = settings.enabled_kinds();
        let own = computed_kinds(&s, &kinds);
        let closed = closed_form_of(s.svme)
            .map(|f| {
                (1..=CLOSED_POINTS)
                    .map(|j| {
                        let t = s.t_max_s * j as f64 / CLOSED_POINTS as f64;
                        (t, f(t, s.tn_s))
                    })
                    .collect()
            })
            .unwrap_or_default();
        let track_shapes = TrackShapes::of(&s);
        if mc_steps(&s, settings) > APP_MAX_MC_STEPS {
            notices.push(Notice::McCapped {
                runs: settings.mc_runs,
                n_samples: s.n_samples(),
                estimators: kinds.len(),
                max_steps: APP_MAX_MC_STEPS,
                capped_runs: capped_runs(&s, settings),
            });
        }
        let computed = Vec::with_capacity(own.len());
        let busy_ms = ms_since(start);
        let first_run = settings.highlighted_run;
        let tracks = Vec::with_capacity(1 + FADED_TRACKS);
        Self { busy_ms, s, notices, kinds, own, closed, track_shapes, first_run, tracks, computed, current: None }
    }

    /// Estimators computed so far and in all (copies not counted).
    pub fn progress(&self) -> (usize, usize) {
        (self.computed.len(), self.own.len())
    }

    /// Whether every track is simulated and every estimator computed.
    pub fn is_done(&self) -> bool {
        self.tracks_done() && self.computed.len() == self.own.len()
    }

    fn tracks_done(&self) -> bool {
        self.tracks.len() == 1 + FADED_TRACKS
    }

    /// Simulates the next track.
    fn simulate_next(&mut self) {
        let run = self.first_run.wrapping_add(self.tracks.len() as u64);
        self.tracks.push(simulate_with(&self.s, run, self.track_shapes.clone()));
    }

    /// Simulates the next track or computes up to [`SLICE_POINTS`] more points of the
    /// next estimator, on this thread.
    pub fn step(&mut self) {
        self.step_points(SLICE_POINTS);
    }

    /// Simulates the next track or computes up to `max_points` more points of the next
    /// estimator (an estimator of several sources whole), on this thread. The same
    /// results for any `max_points`.
    pub fn step_points(&mut self, max_points: usize) {
        let start = Instant::now();
        if !self.tracks_done() {
            self.simulate_next();
        } else if let Some(&kind) = self.own.get(self.computed.len()) {
            let tracks: Vec<&Track> = self.tracks.iter().collect();
            let done = if self.s.is_single_source() {
                let k = self
                    .current
                    .get_or_insert_with(|| KindInProgress::new(&self.s, kind, &tracks, self.track_shapes.first()));
                if k.advance(&tracks, max_points) { self.current.take().map(|k| k.finish(&tracks)) } else { None }
            } else {
                Some(kind_results(&self.s, kind, &tracks, self.track_shapes.first()))
            };
            if let Some(r) = done {
                self.computed.push(held(r));
            }
        }
        self.busy_ms += ms_since(start);
    }

    /// Computes every estimator left, on the given cores.
    pub fn run_all(&mut self, cores: Cores) {
        // Tracks left and an estimator part computed by `step` are finished first.
        while !self.tracks_done() || self.current.is_some() {
            self.step_points(usize::MAX);
        }
        let start = Instant::now();
        let rest = &self.own[self.computed.len()..];
        let tracks = self.tracks();
        let done = distinct_kind_results(&self.s, rest, &tracks, self.track_shapes.first(), cores);
        self.computed.extend(done);
        self.busy_ms += ms_since(start);
    }

    fn tracks(&self) -> Vec<&Track> {
        self.tracks.iter().collect()
    }

    /// The results (every estimator computed first, on this thread, if some are left).
    pub fn finish(mut self) -> Results {
        while !self.is_done() {
            self.step();
        }
        let start = Instant::now();
        let Self { busy_ms, s, notices, kinds, own, closed, track_shapes, first_run, tracks, computed, .. } = self;
        // The loop above simulated every track; the highlighted one is the first.
        let mut tracks = tracks.into_iter();
        let track = tracks.next().unwrap_or_else(|| simulate_with(&s, first_run, track_shapes));
        let faded_tracks: Vec<Track> = tracks.collect();
        let mut curves = Vec::with_capacity(kinds.len());
        let mut conditioning = Vec::with_capacity(kinds.len());
        let mut per_kind: Vec<std::vec::IntoIter<TrackEstimates>> = Vec::with_capacity(kinds.len());
        let mut scales = Vec::with_capacity(kinds.len());
        let mut copy_of = Vec::with_capacity(kinds.len());
        let mut sources = Vec::with_capacity(kinds.len());
        for (((c, m, e, src), scale), original) in with_copies(&s, &kinds, &own, computed) {
            curves.push(c);
            sources.push(src);
            conditioning.push(m);
            per_kind.push(e.into_iter());
            scales.push(scale);
            copy_of.push(original);
        }
        let estimates = per_kind.iter_mut().filter_map(Iterator::next).collect();
        let faded = faded_tracks.iter().map(|_| per_kind.iter_mut().filter_map(Iterator::next).collect()).collect();
        let same_as = coincide::same_as(&curves, &scales, &copy_of);
        Results {
            scenario: s,
            curves,
            same_as,
            closed,
            track,
            estimates,
            faded,
            sources,
            conditioning,
            compute_ms: busy_ms + ms_since(start),
            notices,
        }
    }
}

fn ms_since(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}

/// The results of each of `kinds`, in their order, from those of `own` (the estimators of
/// `kinds` that are computed, in order, each with its curve's scale): an estimator that is
/// the same filter as one before it is a copy of that one's results (and scale) under its
/// own name, given with the original's place in `kinds`.
fn with_copies(
    s: &Scenario,
    kinds: &[EstimatorKind],
    own: &[EstimatorKind],
    computed: Vec<Computed>,
) -> Vec<(Computed, Option<usize>)> {
    let mut computed: Vec<Option<Computed>> = computed.into_iter().map(Some).collect();
    let index = |k: EstimatorKind| own.iter().position(|&o| o == k);
    // Copies first (their originals come earlier), then the originals are moved out.
    let copies: Vec<Option<(Computed, Option<usize>)>> = kinds
        .iter()
        .map(|&k| {
            let from = computed_as(s, k, kinds);
            let copy = (from != k).then(|| index(from).and_then(|i| computed[i].clone())).flatten();
            copy.map(|(r, scale)| ((relabel(r, k), scale), kinds.iter().position(|&o| o == from)))
        })
        .collect();
    kinds
        .iter()
        .zip(copies)
        .filter_map(|(&k, copy)| copy.or_else(|| index(k).and_then(|i| computed[i].take()).map(|r| (r, None))))
        .collect()
}

/// The estimator among `kinds` whose results are `kind`'s in `s`: the first listed that is
/// the same filter ([`same_filter`]), else `kind` itself.
pub fn computed_as(s: &Scenario, kind: EstimatorKind, kinds: &[EstimatorKind]) -> EstimatorKind {
    kinds.iter().copied().take_while(|&k| k != kind).find(|&k| same_filter(k, kind, s)).unwrap_or(kind)
}

/// The estimators of `kinds` that a recompute computes, in order: those that are not the
/// same filter as one listed before them ([`computed_as`]).
pub fn computed_kinds(s: &Scenario, kinds: &[EstimatorKind]) -> Vec<EstimatorKind> {
    kinds.iter().copied().filter(|&k| computed_as(s, k, kinds) == k).collect()
}

/// Results computed for another estimator, named `kind`.
fn relabel((mut curves, mut cond, mut estimates, sources): KindResults, kind: EstimatorKind) -> KindResults {
    curves.kind = kind;
    cond.summary.kind = kind;
    for e in &mut estimates {
        e.kind = kind;
    }
    (curves, cond, estimates, sources)
}

/// An estimator's results as a recompute holds them, with its curve's [`coincide::scale`]:
/// the faded tracks' estimates (all but the first track's) thinned to [`FADED_POINTS`]
/// (a recursive filter's runner kept only those already: then nothing changes here).
fn held(mut r: KindResults) -> Computed {
    for faded in r.2.iter_mut().skip(1) {
        faded.thin_to(FADED_POINTS);
    }
    let scale = coincide::scale(&r.0.points);
    (r, scale)
}

/// [`kind_results`] of each of `kinds` (distinct filters), in their order, each with its
/// curve's [`coincide::scale`]. With
/// [`Cores::All`] and enough work, the estimators are shared out over the cores (each is
/// computed whole on one thread, so the results are the same bits); the costliest (listed
/// last) are taken first.
fn distinct_kind_results(
    s: &Scenario,
    kinds: &[EstimatorKind],
    tracks: &[&Track],
    shapes: &SampleShapes,
    cores: Cores,
) -> Vec<Computed> {
    // Each curve's scale is taken on the core that computed it, while it is recent.
    let one = |k: EstimatorKind| held(kind_results(s, k, tracks, shapes));
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::atomic::{AtomicUsize, Ordering};
        let threads = cores.threads().min(kinds.len());
        if threads > 1 && s.n_samples() * kinds.len() >= PARALLEL_MIN_STEPS {
            let taken = AtomicUsize::new(0);
            // Each thread returns what it computed, with the estimators' places in `kinds`.
            let work = || {
                let mut done = Vec::new();
                while let Some(i) = kinds.len().checked_sub(1 + taken.fetch_add(1, Ordering::Relaxed)) {
                    done.push((i, one(kinds[i])));
                }
                done
            };
            let mut done = std::thread::scope(|scope| {
                let others: Vec<_> = (1..threads).map(|_| scope.spawn(work)).collect();
                let mut done = work();
                for h in others {
                    match h.join() {
                        Ok(d) => done.extend(d),
                        Err(panic) => std::panic::resume_unwind(panic),
                    }
                }
                done
            });
            done.sort_unstable_by_key(|&(i, _)| i);
            return done.into_iter().map(|(_, r)| r).collect();
        }
    }
    let _ = cores;
    kinds.iter().map(|&k| one(k)).collect()
}

/// One estimator's exact curves, their conditioning and its estimates along `tracks`
/// (`shapes`: the scenario's [`SampleShapes`]).
///
/// With a single error source this is one pass: the monitor's stream is the curve itself,
/// and a recursive filter's events run every track as they are computed (nothing of the
/// design is held). The same bits as [`crate::analysis::exact::exact_curves_with`], [`conditioning`] and
/// [`estimate_tracks`] separately (`tests` below).
pub fn kind_results(s: &Scenario, kind: EstimatorKind, tracks: &[&Track], shapes: &SampleShapes) -> KindResults {
    if !s.is_single_source() {
        let design = FilterDesign::new(s, kind);
        let all = sources_points_with(s, kind, design.as_ref()).unwrap_or_default();
        let curves = ErrorCurves::of_sources(s, kind, &all);
        let n = all.len();
        let sources =
            all.into_iter().enumerate().filter(|&(i, _)| on_line(i, n, SOURCE_POINTS)).map(|(_, p)| p).collect();
        return (curves, conditioning(s, kind), estimate_tracks(kind, design.as_ref(), tracks), sources);
    }
    let mut k = KindInProgress::new(s, kind, tracks, shapes);
    while !k.advance(tracks, usize::MAX) {}
    k.finish(tracks)
}

/// The Monte Carlo of the enabled estimators when it is small enough for the frame
/// ([`SYNC_MC_STEPS`]), else `None` (it goes to the background).
pub fn sync_monte_carlo(s: &Scenario, settings: &Settings) -> Option<Vec<McResult>> {
    if settings.mc_runs == 0 || mc_steps(s, settings) > SYNC_MC_STEPS {
        return None;
    }
    let every = (s.n_samples() / 400).max(1);
    let kinds = settings.enabled_kinds();
    let mut batch = super::mc::McBatch::of(s, &kinds, settings.mc_runs, every);
    // An estimator whose job cannot be made sends the whole Monte Carlo to the background.
    if !batch.covers(&kinds) {
        return None;
    }
    batch.run_here();
    Some(batch.results())
}

/// The Monte Carlo the views show, and whether it belongs to the current settings.
#[derive(Clone, Debug, Default)]
pub struct McShown {
    /// The last complete result (of these settings or, when stale, of earlier ones).
    pub result: Option<Vec<McResult>>,
    /// The scenario the result was computed for.
    pub computed_for: Option<Scenario>,
    /// What is happening to it.
    pub status: McStatus,
}

/// The state of the Monte Carlo the views show.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum McStatus {
    /// The result belongs to the current settings (or there is none to show).
    #[default]
    Current,
    /// A new run is under way; the result shown is of earlier settings.
    Updating,
    /// The new run was cancelled; the result shown is of earlier settings.
    Cancelled,
}

impl McShown {
    /// Whether the result shown is of earlier settings.
    pub fn is_stale(&self) -> bool {
        self.result.is_some() && self.status != McStatus::Current
    }
}

/// The fields (by their labels) in which two scenarios differ: the "age" of a stale result.
pub fn changed_fields(old: &Scenario, new: &Scenario) -> Vec<&'static str> {
    let (a, b) = (&old.estimators, &new.estimators);
    [
        (old.svme != new.svme, "SVME model"),
        (old.tn_s != new.tn_s, "Tn"),
        (old.sigma_am != new.sigma_am, "σ_am"),
        (old.rate_hz != new.rate_hz, "rate"),
        (old.sigma_n != new.sigma_n, "σ_n"),
        (old.t_max_s != new.t_max_s, "tracking time"),
        (old.u0 != new.u0 || old.u_dot != new.u_dot, "true track"),
        (a.n_max != b.n_max, "n_max"),
        (a.q != b.q, "q"),
        (a.calibration != b.calibration, "calibration"),
        (old.seed != new.seed, "seed"),
        (old.sources() != new.sources() && old.n_sources() + new.n_sources() > 2, "error sources"),
    ]
    .into_iter()
    .filter_map(|(differs, name)| differs.then_some(name))
    .collect()
}

/// Runs the app will actually do: the setting, capped by [`APP_MAX_MC_STEPS`].
pub fn capped_runs(s: &Scenario, settings: &Settings) -> usize {
    let per_run = s.n_samples() as f64 * settings.enabled_kinds().len().max(1) as f64;
    let cap = (APP_MAX_MC_STEPS / per_run).floor().max(1.0) as usize;
    settings.mc_runs.min(cap)
}

#[cfg(test)]
mod tests {
    use super::super::background::Job;
    use super::super::mc::McBatch;
    use super::*;
    use crate::analysis::exact::exact_curves_with;
    use crate::model::Calibration;
    use crate::model::track::simulate;

    /// Shared out over the cores or not, a recompute gives the same results.
    #[test]
    fn every_core_gives_the_one_core_results() {
        let mut settings = Settings { enabled: crate::estimate::EstimatorSet::ALL, ..Settings::default() };
        settings.scenario.rate_hz = 200.0;
        settings.scenario.sigma_n = 0.3;
        assert!(settings.scenario.n_samples() * settings.enabled_kinds().len() >= PARALLEL_MIN_STEPS);
        let one = compute_on(&settings, Cores::One);
        for cores in [Cores::All, Cores::BesideFrames] {
            let all = compute_on(&settings, cores);
            assert_eq!(one.curves.len(), 6);
            for (a, b) in one.curves.iter().zip(&all.curves) {
                assert_eq!((a.kind, &a.points), (b.kind, &b.points));
            }
            for (a, b) in one.conditioning.iter().zip(&all.conditioning) {
                assert_eq!((&a.t_s, &a.sensitivity, &a.summary), (&b.t_s, &b.sensitivity, &b.summary));
            }
            let values = |r: &Results| -> Vec<(EstimatorKind, Vec<[f64; 2]>)> {
                r.estimates.iter().chain(r.faded.iter().flatten()).map(|e| (e.kind, e.values.clone())).collect()
            };
            assert_eq!(values(&one), values(&all));
            assert_eq!(values(&one).len(), 6 * (1 + FADED_TRACKS));
            assert_eq!(one.same_as, all.same_as);
        }
    }

    /// The background recompute leaves the frames a core: every core but one, never none.
    #[test]
    fn beside_the_frames_is_every_core_but_one() {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        assert_eq!(Cores::One.threads(), 1);
        assert_eq!(Cores::All.threads(), cores);
        assert_eq!(Cores::BesideFrames.threads(), if cores > 1 { cores - 1 } else { 1 });
    }

    /// A recompute stepped a few points at a time (the browser's), or part stepped and
    /// then run to the end, gives the results of one pass: every estimator, a
    /// calibration, several sources, and a track shorter than a slice.
    #[test]
    fn slices_of_any_size_give_the_results_of_one_pass() {
        let mut base = Settings { enabled: crate::estimate::EstimatorSet::ALL, ..Settings::default() };
        base.scenario.rate_hz = 20.0;
        base.scenario.sigma_n = 0.3;
        base.scenario.estimators.q = 1e-3;
        let mut calibrated = base.clone();
        calibrated.scenario.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.1 });
        let mut short = base.clone();
        short.scenario.t_max_s = 0.3;
        let mut sources = base.clone();
        let mut second = sources.scenario.sources()[0].clone();
        second.name = "second".into();
        second.sigma_am *= 0.5;
        second.tn_s *= 0.7;
        sources.scenario.extra_sources.push(second);
        assert!(!sources.scenario.is_single_source());
        let same = |a: &Results, b: &Results, what: &str| {
            assert_eq!(a.curves.len(), b.curves.len(), "{what}");
            for (x, y) in a.curves.iter().zip(&b.curves) {
                assert_eq!((x.kind, &x.points), (y.kind, &y.points), "{what}");
            }
            for (x, y) in a.conditioning.iter().zip(&b.conditioning) {
                assert_eq!((&x.t_s, &x.sensitivity, &x.summary), (&y.t_s, &y.sensitivity, &y.summary), "{what}");
            }
            let values = |r: &Results| -> Vec<(EstimatorKind, Vec<[f64; 2]>)> {
                r.estimates.iter().chain(r.faded.iter().flatten()).map(|e| (e.kind, e.values.clone())).collect()
            };
            assert_eq!(values(a), values(b), "{what}");
            assert_eq!(a.same_as, b.same_as, "{what}");
        };
        for (name, settings) in [("base", &base), ("calibrated", &calibrated), ("short", &short), ("sources", &sources)]
        {
            let want = compute_on(settings, Cores::One);
            assert!(want.curves.iter().all(|c| !c.points.is_empty()), "{name}: every estimator has points");
            for slice in [1, 7, 600, SLICE_POINTS] {
                let mut p = Partial::new(settings);
                let mut steps = 0;
                while !p.is_done() {
                    p.step_points(slice);
                    steps += 1;
                }
                // A single-source estimator takes a slice per `slice` points (and one to
                // see its end when they divide exactly).
                if name != "sources" {
                    let n = settings.scenario.n_samples() - 1;
                    assert!(steps >= p.own.len() * n.div_ceil(slice), "{name}, slices of {slice}: {steps} steps");
                }
                same(&p.finish(), &want, &format!("{name}, slices of {slice}"));
            }
            // Three slices, then the rest on every core.
            let mut p = Partial::new(settings);
            for _ in 0..3 {
                p.step_points(5);
            }
            p.run_all(Cores::All);
            assert!(p.is_done());
            same(&p.finish(), &want, &format!("{name}, part stepped"));
        }
    }

    /// Which curves coincide is what reading every pair in full gives, with copies among
    /// the estimators (the Kalman filter at q = 0 is the growing-memory filter) and
    /// without, whether the recompute is stepped or shared out over the cores.
    #[test]
    fn the_coinciding_curves_are_those_of_the_definition() {
        use EstimatorKind::*;
        for q in [0.0, 1e-3] {
            let mut settings = Settings { enabled: crate::estimate::EstimatorSet::ALL, ..Settings::default() };
            settings.scenario.rate_hz = 200.0;
            settings.scenario.sigma_n = 0.3;
            settings.scenario.estimators.q = q;
            let copies = computed_kinds(&settings.scenario, &settings.enabled_kinds()).len() < 6;
            assert_eq!(copies, q == 0.0);
            let mut stepped = Partial::new(&settings);
            while !stepped.is_done() {
                stepped.step();
            }
            for r in [compute_on(&settings, Cores::All), compute_on(&settings, Cores::One), stepped.finish()] {
                assert_eq!(r.same_as, coincide::by_definition(&r.curves), "q = {q}");
                // The growing-memory filter is the fixed sample computed sample by sample.
                assert_eq!(r.same_as[1], Some(FixedSample));
                // At q = 0 the Kalman filter is a copy of it.
                assert_eq!(r.same_as[3] == Some(FixedSample), q == 0.0, "q = {q}");
            }
        }
    }

    /// An estimator that is the same filter as one before it (the Kalman filter at q = 0,
    /// a memory-limited filter that never freezes) is copied from it: the same bits as
    /// computing it alone, under its own name, in the curves, the monitor, the tracks and
    /// the Monte Carlo.
    #[test]
    fn a_copied_estimator_equals_the_estimator_computed_alone() {
        let mut settings = Settings { enabled: crate::estimate::EstimatorSet::ALL, mc_runs: 30, ..Settings::default() };
        settings.scenario.rate_hz = 20.0;
        settings.scenario.sigma_n = 0.3;
        settings.scenario.estimators.n_max = settings.scenario.n_samples();
        let kinds = settings.enabled_kinds();
        let s = &settings.scenario;
        assert_eq!(computed_as(s, EstimatorKind::Kalman, &kinds), EstimatorKind::Recursive);
        assert_eq!(computed_as(s, EstimatorKind::MemoryLimited, &kinds), EstimatorKind::Recursive);
        assert_eq!(computed_as(s, EstimatorKind::Consider, &kinds), EstimatorKind::Consider);
        let without = [EstimatorKind::MemoryLimited, EstimatorKind::Kalman];
        assert_eq!(computed_as(s, EstimatorKind::Kalman, &without), EstimatorKind::MemoryLimited);
        let all = compute_on(&settings, Cores::One);
        let all_mc = sync_monte_carlo(&settings.scenario, &settings).expect("small");
        for kind in [EstimatorKind::MemoryLimited, EstimatorKind::Kalman] {
            let alone_settings = Settings { enabled: crate::estimate::EstimatorSet::of(&[kind]), ..settings.clone() };
            let alone = compute_on(&alone_settings, Cores::One);
            let at = kinds.iter().position(|&k| k == kind).expect("enabled");
            assert_eq!((all.curves[at].kind, &all.curves[at].points), (kind, &alone.curves[0].points));
            let (a, b) = (&all.conditioning[at], &alone.conditioning[0]);
            assert_eq!((&a.t_s, &a.sensitivity, &a.summary), (&b.t_s, &b.sensitivity, &b.summary));
            let values = |r: &Results, i: usize| -> Vec<(EstimatorKind, Vec<[f64; 2]>)> {
                std::iter::once(&r.estimates[i])
                    .chain(r.faded.iter().map(|f| &f[i]))
                    .map(|e| (e.kind, e.values.clone()))
                    .collect()
            };
            assert_eq!(values(&all, at), values(&alone, 0));
            let alone_mc = sync_monte_carlo(&alone_settings.scenario, &alone_settings).expect("small");
            assert_eq!((all_mc[at].kind, &all_mc[at].points), (kind, &alone_mc[0].points));
            let mut batch = McBatch::of(s, &kinds, 30, 1);
            let mut batch_alone = McBatch::of(s, &[kind], 30, 1);
            assert!(batch.run_all(&mut |_| true) && batch_alone.run_all(&mut |_| true));
            let (out, out_alone) = (batch.output(), batch_alone.output());
            assert_eq!(out.len(), kinds.len());
            assert_eq!((out[at].kind, &out[at].points), (kind, &out_alone[0].points));
        }
    }

    /// The one-pass results against the three computations they replace, bit for bit.
    #[test]
    fn one_pass_equals_the_separate_computations() {
        let mut cases = Vec::new();
        for svme in [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::GaussMarkov] {
            let mut s = Scenario { svme, sigma_n: 0.3, rate_hz: 20.0, ..Scenario::default() };
            s.estimators.q = 0.01;
            s.estimators.n_max = 30;
            cases.push(s.clone());
            s.estimators.calibration = Some(Calibration { rate_hz: 0.7, sigma: 0.1 });
            s.sigma_n = 0.0;
            cases.push(s);
        }
        // Several sources: their curves are the sum of the per-source points.
        let mut multi = Scenario { sigma_n: 0.3, rate_hz: 20.0, ..Scenario::default() };
        multi.extra_sources = vec![
            crate::model::Source::new("b", crate::model::SourceModel::GaussMarkov, 20.0, 0.5),
            crate::model::Source::new("c", crate::model::SourceModel::Sine, 7.0, 0.3),
        ];
        cases.push(multi);
        // More samples than the faded tracks keep (3,300 estimates, every third kept).
        cases.push(Scenario { sigma_n: 0.3, rate_hz: 55.0, ..Scenario::default() });
        for s in &cases {
            let shapes = SampleShapes::of(s);
            let tracks: Vec<Track> = (0..3).map(|r| simulate(s, r)).collect();
            for (r, t) in tracks.iter().enumerate() {
                let t2 = simulate_with(s, r as u64, TrackShapes::with_first(s, shapes.clone()));
                assert_eq!((&t.z, &t.z_cal, &t.svme), (&t2.z, &t2.z_cal, &t2.svme));
            }
            let all: Vec<&Track> = tracks.iter().collect();
            for kind in EstimatorKind::ALL {
                let (c, m, e, src) = kind_results(s, kind, &all, &shapes);
                // What the by-source lines read: each source's part at every stride-th
                // point and the last, held for several sources only.
                if s.is_single_source() {
                    assert!(src.is_empty());
                } else {
                    let every = crate::analysis::sources::sources_curves(s, kind);
                    let step = line_stride(every.len(), SOURCE_POINTS);
                    let want: Vec<&SourcesPoint> = every
                        .iter()
                        .enumerate()
                        .filter(|(i, _)| i % step == 0 || i + 1 == every.len())
                        .map(|(_, p)| p)
                        .collect();
                    assert_eq!(src.iter().collect::<Vec<_>>(), want, "{kind:?}");
                }
                let design = FilterDesign::new(s, kind);
                let c2 = exact_curves_with(s, kind, design.as_ref());
                let m2 = conditioning(s, kind);
                let e2 = estimate_tracks(kind, design.as_ref(), &all);
                assert_eq!(c.points, c2.points, "{kind:?} {s:?}");
                assert_eq!(m.t_s, m2.t_s);
                assert_eq!(m.sensitivity, m2.sensitivity);
                assert_eq!(m.summary, m2.summary);
                assert_eq!(e.len(), e2.len());
                // As the recompute holds them (`held`): the faded tracks thinned.
                for (i, (a, b)) in e.iter().zip(&e2).enumerate() {
                    let (mut a, mut b) = (a.clone(), b.clone());
                    if i > 0 {
                        a.thin_to(FADED_POINTS);
                        b.thin_to(FADED_POINTS);
                    }
                    assert_eq!((&a.values, a.every), (&b.values, b.every), "{kind:?} track {i}");
                }
            }
        }
    }
}
