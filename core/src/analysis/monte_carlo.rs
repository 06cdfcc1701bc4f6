//! Monte Carlo: simulated tracks through the real estimators, with statistics per output time.
//!
//! Run `r` of seed `S` always draws from its own stream (`NormalStream::new(S, r)`),
//! runs are grouped in fixed chunks of [`CHUNK_RUNS`], each chunk sums its runs in
//! order, and chunk sums are added in chunk order. So a parallel run gives the same bits
//! as a serial one, and native the same as wasm32 (the arithmetic is IEEE and the
//! random stream uses `libm`).

use std::sync::Arc;

use super::exact::{CurvePoint, CurveStream};
use super::stats::chi2_quantile;
use crate::estimate::EstimatorKind;
use crate::estimate::filter::{CovarianceForm, DesignSteps, Event, FilterDesign, Sym2};
use crate::estimate::fixed_sample;
use crate::estimate::multi::{MultiDesign, MultiSteps};
use crate::model::random::NormalStream;
use crate::model::scenario::{MAX_RUN_SAMPLES, SizeCheck};
use crate::model::track::{Measurement, TrackShapes, TrackStream};
use crate::model::{Scenario, ScenarioError, SvmeModel};

/// Runs per chunk: the unit of work between threads and between UI frames.
pub const CHUNK_RUNS: usize = 64;

/// Largest number of runs.
pub const MAX_RUNS: usize = 1_000_000;

/// Statistics of the current-time position error and the velocity error at one output
/// time, over the runs. Error = estimate − truth, total (SVME + noise).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct McPoint {
    /// Time of the last sample used, s.
    pub t_s: f64,
    /// Mean position error, u.
    pub mean_pos: f64,
    /// Half-width of the 95 % confidence interval of the mean position error, u.
    pub mean_pos_ci: f64,
    /// RMS position error, u.
    pub rms_pos: f64,
    /// 95 % confidence limits of the RMS position error, u.
    pub rms_pos_lo: f64,
    /// Upper limit, u.
    pub rms_pos_hi: f64,
    /// Mean velocity error, u/s.
    pub mean_vel: f64,
    /// Half-width of the 95 % confidence interval of the mean velocity error, u/s.
    pub mean_vel_ci: f64,
    /// RMS velocity error, u/s.
    pub rms_vel: f64,
    /// 95 % confidence limits of the RMS velocity error, u/s.
    pub rms_vel_lo: f64,
    /// Upper limit, u/s.
    pub rms_vel_hi: f64,
    /// Exact RMS position error from the exact curves, u.
    pub exact_rms_pos: f64,
    /// Exact RMS velocity error, u/s.
    pub exact_rms_vel: f64,
    /// Mean normalised estimation error squared of `[U, U̇]` against the estimator's own covariance.
    pub nees: f64,
    /// 95 % limits of the mean NEES of a consistent estimator (χ² with 2·runs degrees of freedom, / runs).
    pub nees_lo: f64,
    /// Upper limit.
    pub nees_hi: f64,
}

/// The result of a Monte Carlo.
#[derive(Clone, Debug)]
pub struct McResult {
    /// The estimator.
    pub kind: EstimatorKind,
    /// Number of runs.
    pub runs: usize,
    /// One point per output time.
    pub points: Vec<McPoint>,
}

/// Sums over runs at each output time: e, e², v, v², e·v (the NEES follows from the second moments).
#[derive(Clone, Debug)]
struct Sums {
    data: Vec<[f64; 5]>,
}

impl Sums {
    fn new(n: usize) -> Self {
        Self { data: vec![[0.0; 5]; n] }
    }
    fn add(&mut self, other: &Self) {
        for (a, b) in self.data.iter_mut().zip(&other.data) {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
    }
}

/// Largest number of output times (their sums are held until the last run).
pub const MAX_OUTPUTS: usize = 2_000_000;

/// Number of output times of a track of `n` samples reporting every `every`-th (from
/// sample 1) and the last.
pub fn output_count(n: usize, every: usize) -> usize {
    if n < 2 || every == 0 {
        return 0;
    }
    (n - 2) / every + 1 + usize::from((n - 2) % every != 0)
}

/// What every run of one Monte Carlo shares: the scenario, gains, output times, exact curves.
#[derive(Debug)]
struct Prepared {
    s: Scenario,
    kind: EstimatorKind,
    /// Number of main samples.
    n: usize,
    /// Every `every`-th sample is reported (and the last).
    every: usize,
    /// Sample indices (≥ 1) reported.
    out_samples: Vec<usize>,
    /// `P⁻¹` of the estimator's reported covariance at each output, as (i11, i12, i22).
    p_inv: Vec<[f64; 3]>,
    /// The exact curves at the output samples only (streamed: a long track with a sparse
    /// output holds only what is written).
    exact: Vec<CurvePoint>,
    /// True when the plain-filter kernel applies.
    plain_kernel: bool,
    /// Size of a recursive filter's state `[U, U̇, β…]`.
    state_dim: usize,
    /// The gains, held when the track is short enough ([`HOLD_EVENTS`]); a longer track's
    /// design is streamed again for every chunk of runs, block by block.
    held: Held,
    /// Every source's sinusoids at every main sample, for the runs whose tracks are
    /// simulated (not the plain kernel's: its table has the shape), held with the design
    /// (with [`HOLD_EVENTS`]): a sine evaluated once, not once a run (the same bits).
    shapes: TrackShapes,
}

/// Events of a design held in memory at most (~31 MB of [`crate::estimate::filter::Event`]s);
/// a longer track's gains are computed again for every chunk of [`CHUNK_RUNS`] runs, in
/// blocks of [`BLOCK_EVENTS`], so that memory is bounded by the output, not the track.
/// Both give the same bits (tested): each output's sums add the same runs in the same order.
pub const HOLD_EVENTS: usize = 1 << 18;

/// Events per block of a streamed design (a multiple of the kernel's noise block).
const BLOCK_EVENTS: usize = 4096;

/// A design held for every chunk of runs.
#[derive(Debug)]
enum Held {
    /// Not held: the fixed sample (no gains), or a track longer than [`HOLD_EVENTS`].
    Nothing,
    /// The plain-filter kernel's per-sample table.
    Plain(Vec<PlainStep>),
    /// A single-source design.
    Single(Vec<Event>),
    /// A multi-source design.
    Multi(Arc<MultiDesign>),
}

/// One block of a design's events.
enum Block<'a> {
    Plain(&'a [PlainStep]),
    Single(&'a [Event]),
    Multi(&'a MultiDesign),
}

/// What the plain-filter kernel needs per sample, packed (the full [`crate::estimate::filter::Event`]
/// is five times larger and would stream from memory once per block of runs).
#[derive(Clone, Copy, Debug)]
struct PlainStep {
    shape: f64,
    k1: f64,
    k2: f64,
    slot: u32,
}

/// A Monte Carlo in progress, advanced chunk by chunk (for a UI that must keep drawing)
/// or all at once ([`McJob::run_all`], parallel on native).
#[derive(Debug)]
pub struct McJob {
    prep: Arc<Prepared>,
    runs: usize,
    next_chunk: usize,
    total: Sums,
}

/// `P⁻¹` as (i11, i12, i22) of the estimator's reported covariance, guarded so that it is
/// always finite: a variance is floored at 1e-12 of the true one (`scale`) and the
/// correlation at 1 − 1e-12. Below that a reported covariance is rounding noise: a filter
/// whose SVME direction is unobservable (a linear or constant SVME in the augmented
/// filter, with `σ_am ≫ σ_n`) loses its small entries to cancellation.
fn inverse(p: &Sym2, scale: &Sym2) -> [f64; 3] {
    let p11 = p.p11.max(1e-12 * scale.p11).max(1e-200);
    let p22 = p.p22.max(1e-12 * scale.p22).max(1e-200);
    // √p11·√p22, not √(p11·p22): the product of two tiny variances underflows.
    let s12 = p11.sqrt() * p22.sqrt();
    let rho = (p.p12 / s12).clamp(-1.0 + 1e-12, 1.0 - 1e-12);
    let one_minus = 1.0 - rho * rho;
    [1.0 / (p11 * one_minus), -rho / (s12 * one_minus), 1.0 / (p22 * one_minus)]
}

impl McJob {
    /// Prepares a Monte Carlo of `runs` runs of `kind`, reporting every `every`-th sample
    /// (and the last). Checks the scenario and the size of the work.
    pub fn new(s: &Scenario, kind: EstimatorKind, runs: usize, every: usize) -> Result<Self, ScenarioError> {
        Self::with_hold(s, kind, runs, every, HOLD_EVENTS)
    }

    /// [`McJob::new`] holding the design only when the track has at most `hold_events`
    /// events (the tests stream short tracks too, to check both give the same bits).
    #[doc(hidden)]
    pub fn with_hold(
        s: &Scenario,
        kind: EstimatorKind,
        runs: usize,
        every: usize,
        hold_events: usize,
    ) -> Result<Self, ScenarioError> {
        // Tracks are streamed: no sample cap, only the outputs' sums are held.
        s.validate_with(SizeCheck::Streamed)?;
        if runs == 0 || runs > MAX_RUNS {
            return Err(ScenarioError {
                field: "runs",
                value: runs.to_string(),
                range: "must be between 1 and 1,000,000",
            });
        }
        if every == 0 {
            return Err(ScenarioError { field: "every", value: "0".into(), range: "must be a whole number ≥ 1" });
        }
        let n = s.n_samples();
        if output_count(n, every) > MAX_OUTPUTS {
            return Err(ScenarioError {
                field: "every",
                value: every.to_string(),
                range: "the rows written (samples ÷ every) must stay at most 2,000,000",
            });
        }
        let events = n + s.calibration_count();
        if runs as f64 * events as f64 > MAX_RUN_SAMPLES {
            return Err(ScenarioError {
                field: "runs",
                value: runs.to_string(),
                range: "runs × samples must stay below 2e10 (reduce the runs, the rate or the tracking time)",
            });
        }
        let out_samples: Vec<usize> = (1..n).filter(|&k| (k - 1) % every == 0 || k == n - 1).collect();
        // Point j of the stream is sample j + 1.
        let exact: Vec<CurvePoint> = CurveStream::new(s, kind)
            .enumerate()
            .filter(|(j, _)| {
                let k = j + 1;
                (k - 1) % every == 0 || k == n - 1
            })
            .map(|(_, p)| p.point)
            .collect();
        let p_inv = exact.iter().map(|p| inverse(&p.reported_psin, &p.total_psin())).collect();
        let plain_kernel = s.is_single_source()
            && s.svme != SvmeModel::GaussMarkov
            && s.estimators.calibration.is_none()
            && matches!(kind, EstimatorKind::Recursive | EstimatorKind::MemoryLimited | EstimatorKind::Kalman);
        let state_dim =
            if s.is_single_source() { 3 } else { MultiSteps::new(s, kind, 1.0).map_or(2, |m| m.start.m + 2) };
        let mut prep = Prepared {
            s: s.clone(),
            kind,
            n,
            every,
            out_samples,
            p_inv,
            exact,
            plain_kernel,
            state_dim,
            held: Held::Nothing,
            shapes: TrackShapes::default(),
        };
        if events <= hold_events {
            if !plain_kernel {
                prep.shapes = TrackShapes::of(s);
            }
            prep.held = match FilterDesign::new(s, kind) {
                None => Held::Nothing,
                Some(FilterDesign { multi: Some(m), .. }) => Held::Multi(m),
                Some(d) if plain_kernel => Held::Plain(d.events.iter().filter_map(|ev| prep.plain_step(ev)).collect()),
                Some(d) => Held::Single(d.events),
            };
        }
        let n_out = prep.out_samples.len();
        Ok(Self { prep: Arc::new(prep), runs, next_chunk: 0, total: Sums::new(n_out) })
    }

    /// Number of chunks in all.
    pub fn chunks(&self) -> usize {
        self.runs.div_ceil(CHUNK_RUNS)
    }

    /// Runs finished so far.
    pub fn runs_done(&self) -> usize {
        (self.next_chunk * CHUNK_RUNS).min(self.runs)
    }

    /// Total runs.
    pub fn runs(&self) -> usize {
        self.runs
    }

    /// True when every run is done.
    pub fn is_done(&self) -> bool {
        self.next_chunk >= self.chunks()
    }

    /// Runs the next `max_chunks` chunks on this thread.
    pub fn step(&mut self, max_chunks: usize) {
        for _ in 0..max_chunks {
            if self.is_done() {
                return;
            }
            let part = run_chunk(&self.prep, self.next_chunk, self.runs);
            self.total.add(&part);
            self.next_chunk += 1;
        }
    }

    /// Runs every remaining chunk, in parallel on native when `parallel`, calling
    /// `progress(runs_done)` between batches; stops early (returning `false`) when
    /// `keep_going` returns false.
    pub fn run_all(&mut self, parallel: bool, mut progress: impl FnMut(usize) -> bool) -> bool {
        while !self.is_done() {
            let batch = if parallel { 4 * threads() } else { 1 };
            let first = self.next_chunk;
            let last = (first + batch).min(self.chunks());
            let parts = chunks_in(&self.prep, first..last, self.runs, parallel);
            for part in &parts {
                self.total.add(part);
            }
            self.next_chunk = last;
            if !progress(self.runs_done()) {
                return false;
            }
        }
        true
    }

    /// The statistics of the runs done so far (all of them once [`McJob::is_done`]).
    pub fn result(&self) -> McResult {
        let m = self.runs_done().max(1) as f64;
        let chi_lo = chi2_quantile(0.025, m);
        let chi_hi = chi2_quantile(0.975, m);
        let nees_lo = chi2_quantile(0.025, 2.0 * m) / m;
        let nees_hi = chi2_quantile(0.975, 2.0 * m) / m;
        let prep = &self.prep;
        let points = prep
            .out_samples
            .iter()
            .zip(&self.total.data)
            .zip(&prep.p_inv)
            .zip(&prep.exact)
            .map(|(((&k, sums), p_inv), ex)| {
                let total = ex.total_psin();
                let [se, see, sv, svv, sev] = *sums;
                let [i11, i12, i22] = *p_inv;
                let snees = i11 * see + 2.0 * i12 * sev + i22 * svv;
                let (mean_pos, rms_pos) = (se / m, (see / m).sqrt());
                let (mean_vel, rms_vel) = (sv / m, (svv / m).sqrt());
                let ci = |mean: f64, ss: f64| {
                    if m < 2.0 {
                        return 0.0;
                    }
                    let var = ((ss - m * mean * mean) / (m - 1.0)).max(0.0);
                    1.959_963_984_540_054 * (var / m).sqrt()
                };
                McPoint {
                    t_s: prep.s.t_s(k),
                    mean_pos,
                    mean_pos_ci: ci(mean_pos, see),
                    rms_pos,
                    rms_pos_lo: rms_pos * (m / chi_hi).sqrt(),
                    rms_pos_hi: rms_pos * (m / chi_lo).sqrt(),
                    mean_vel,
                    mean_vel_ci: ci(mean_vel, svv),
                    rms_vel,
                    rms_vel_lo: rms_vel * (m / chi_hi).sqrt(),
                    rms_vel_hi: rms_vel * (m / chi_lo).sqrt(),
                    exact_rms_pos: total.p11.max(0.0).sqrt(),
                    exact_rms_vel: total.p22.max(0.0).sqrt(),
                    nees: snees / m,
                    nees_lo,
                    nees_hi,
                }
            })
            .collect();
        McResult { kind: prep.kind, runs: self.runs_done(), points }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn threads() -> usize {
    rayon::current_num_threads()
}

#[cfg(target_arch = "wasm32")]
fn threads() -> usize {
    1
}

fn chunks_in(prep: &Arc<Prepared>, range: std::ops::Range<usize>, runs: usize, parallel: bool) -> Vec<Sums> {
    #[cfg(not(target_arch = "wasm32"))]
    if parallel {
        use rayon::prelude::*;
        return range.into_par_iter().map(|c| run_chunk(prep, c, runs)).collect();
    }
    let _ = parallel;
    range.map(|c| run_chunk(prep, c, runs)).collect()
}

/// Convenience: a whole Monte Carlo, parallel on native.
pub fn monte_carlo(s: &Scenario, kind: EstimatorKind, runs: usize, every: usize) -> Result<McResult, ScenarioError> {
    let mut job = McJob::new(s, kind, runs, every)?;
    job.run_all(true, |_| true);
    Ok(job.result())
}

impl Prepared {
    /// Output slot of main sample `k`, `u32::MAX` where it is not reported.
    fn slot_of(&self, k: usize) -> u32 {
        if k == 0 || k >= self.n {
            u32::MAX
        } else if (k - 1) % self.every == 0 {
            ((k - 1) / self.every) as u32
        } else if k == self.n - 1 {
            (self.out_samples.len() - 1) as u32
        } else {
            u32::MAX
        }
    }

    /// The plain kernel's entry of a main-sample event.
    fn plain_step(&self, ev: &Event) -> Option<PlainStep> {
        let k = ev.sample?;
        Some(PlainStep { shape: ev.h[2], k1: ev.gain[0], k2: ev.gain[1], slot: self.slot_of(k) })
    }

    /// Calls `f` with the design's events block by block, in time order: once with the
    /// whole design when it is held, else computed afresh in blocks of [`BLOCK_EVENTS`].
    /// Nothing is called for the fixed sample (it has no gains).
    fn for_each_block(&self, mut f: impl FnMut(Block<'_>)) {
        match &self.held {
            Held::Plain(steps) => return f(Block::Plain(steps)),
            Held::Single(events) => return f(Block::Single(events)),
            Held::Multi(m) => return f(Block::Multi(m)),
            Held::Nothing => {}
        }
        let s = &self.s;
        if !s.is_single_source() {
            let Some(mut steps) = MultiSteps::new(s, self.kind, 1.0) else { return };
            loop {
                let block = MultiDesign::take(&mut steps, BLOCK_EVENTS);
                if block.is_empty() {
                    return;
                }
                f(Block::Multi(&block));
            }
        }
        let Some(mut steps) = DesignSteps::new(s, self.kind, CovarianceForm::SquareRoot, 1.0) else { return };
        let mut events: Vec<Event> = Vec::with_capacity(BLOCK_EVENTS);
        let mut plain: Vec<PlainStep> = Vec::new();
        loop {
            events.clear();
            events.extend(steps.by_ref().take(BLOCK_EVENTS));
            if events.is_empty() {
                return;
            }
            if self.plain_kernel {
                plain.clear();
                plain.extend(events.iter().filter_map(|ev| self.plain_step(ev)));
                f(Block::Plain(&plain));
            } else {
                f(Block::Single(&events));
            }
        }
    }
}

fn run_chunk(prep: &Prepared, chunk: usize, runs: usize) -> Sums {
    let first = chunk * CHUNK_RUNS;
    let last = (first + CHUNK_RUNS).min(runs);
    let mut sums = Sums::new(prep.out_samples.len());
    if prep.kind == EstimatorKind::FixedSample {
        for r in first..last {
            fixed_sample_run(prep, r as u64, &mut sums);
        }
        return sums;
    }
    if prep.plain_kernel {
        // Groups of LANES runs side by side, then the rest one by one, each group's state
        // kept from block to block.
        let dt = prep.s.dt_s();
        let wide = (last - first) / LANES;
        let mut groups: Vec<PlainLanes<LANES>> =
            (0..wide).map(|g| PlainLanes::start(prep, (first + g * LANES) as u64, &mut sums)).collect();
        let mut singles: Vec<PlainLanes<1>> =
            (first + wide * LANES..last).map(|r| PlainLanes::start(prep, r as u64, &mut sums)).collect();
        prep.for_each_block(|block| {
            let Block::Plain(steps) = block else { return };
            for g in &mut groups {
                g.advance(prep, dt, steps, &mut sums);
            }
            for g in &mut singles {
                g.advance(prep, dt, steps, &mut sums);
            }
        });
        return sums;
    }
    let mut states: Vec<FilterRun<'_>> = (first..last).map(|r| FilterRun::start(prep, r as u64, &mut sums)).collect();
    prep.for_each_block(|block| {
        for st in &mut states {
            st.advance(prep, &block, &mut sums);
        }
    });
    sums
}

#[inline(always)]
fn accumulate(sums: &mut [f64; 5], eu: f64, ev: f64) {
    sums[0] += eu;
    sums[1] += eu * eu;
    sums[2] += ev;
    sums[3] += ev * ev;
    sums[4] += eu * ev;
}

/// Adds one run's errors at main sample `k` to its output's sums (when `k` is reported).
fn record_one(prep: &Prepared, sums: &mut Sums, k: usize, u: f64, v: f64, truth: f64) {
    if let Some(acc) = sums.data.get_mut(prep.slot_of(k) as usize) {
        accumulate(acc, u - truth, v - prep.s.u_dot);
    }
}

/// The fixed sample on one run, by [`fixed_sample::Running`], the track streamed.
fn fixed_sample_run(prep: &Prepared, run: u64, sums: &mut Sums) {
    let mut fit = fixed_sample::Running::default();
    for m in TrackStream::new(&prep.s, run).with_track_shapes(prep.shapes.clone()) {
        let Measurement::Sample { k, t_s, truth, z, .. } = m else { continue };
        if let Some([u, v]) = fit.add(t_s, z) {
            record_one(prep, sums, k, u, v, truth);
        }
    }
}

/// One run of a recursive filter (any model, any sources) with its track streamed: the
/// same arithmetic as [`FilterDesign::run`], carried from one block of events to the next.
struct FilterRun<'a> {
    track: TrackStream<'a>,
    /// The state `[U, U̇, β…]`.
    x: Vec<f64>,
    /// False once the track is exhausted (never before the design's last event).
    live: bool,
}

impl<'a> FilterRun<'a> {
    /// The two-point start from the first two samples (reported at sample 1).
    fn start(prep: &'a Prepared, run: u64, sums: &mut Sums) -> Self {
        let mut track = TrackStream::new(&prep.s, run).with_track_shapes(prep.shapes.clone());
        let mut z = [0.0; 2];
        let mut truth1 = 0.0;
        let mut got = 0;
        while got < 2 {
            match track.next() {
                Some(Measurement::Sample { k, z: zk, truth, .. }) => {
                    z[k.min(1)] = zk;
                    truth1 = truth;
                    got += 1;
                }
                Some(Measurement::Calibration { .. }) => {}
                None => break,
            }
        }
        let mut x = vec![0.0; prep.state_dim];
        x[0] = z[1];
        x[1] = (z[1] - z[0]) / prep.s.dt_s();
        let live = got == 2;
        if live {
            record_one(prep, sums, 1, x[0], x[1], truth1);
        }
        Self { track, x, live }
    }

    /// The next measurement the filter uses: main sample `k` (calibrations on the way are
    /// skipped: this filter has none), or the next calibration.
    fn measurement(&mut self, sample: Option<usize>) -> Option<(f64, f64)> {
        loop {
            match (self.track.next()?, sample) {
                (Measurement::Sample { k, z, truth, .. }, Some(want)) if k == want => return Some((z, truth)),
                (Measurement::Calibration { z, .. }, None) => return Some((z, 0.0)),
                (Measurement::Calibration { .. }, Some(_)) => {}
                // The design and the track list the same events in the same order.
                _ => return None,
            }
        }
    }

    fn advance(&mut self, prep: &Prepared, block: &Block<'_>, sums: &mut Sums) {
        if !self.live {
            return;
        }
        match block {
            Block::Single(events) => {
                let mut x = nalgebra::Vector3::new(self.x[0], self.x[1], self.x[2]);
                for ev in *events {
                    let Some((zk, truth)) = self.measurement(ev.sample) else {
                        self.live = false;
                        break;
                    };
                    x = ev.update(&x, zk);
                    if let Some(k) = ev.sample {
                        record_one(prep, sums, k, x[0], x[1], truth);
                    }
                }
                self.x.copy_from_slice(x.as_slice());
            }
            Block::Multi(design) => {
                for i in 0..design.len() {
                    let Some(ev) = design.event(i) else { break };
                    let Some((zk, truth)) = self.measurement(ev.sample) else {
                        self.live = false;
                        break;
                    };
                    ev.update(&mut self.x, zk);
                    if let Some(k) = ev.sample {
                        record_one(prep, sums, k, self.x[0], self.x[1], truth);
                    }
                }
            }
            Block::Plain(_) => {}
        }
    }
}

/// Sum of `L` values (a power of two) as a balanced tree.
#[inline(always)]
fn tree_sum<const L: usize>(mut x: [f64; L]) -> f64 {
    let mut width = L;
    while width > 1 {
        width /= 2;
        for i in 0..width {
            x[i] += x[i + width];
        }
    }
    x[0]
}

/// Adds `L` runs' errors at one output slot to the sums (pairwise over the lanes: short
/// dependency chains, a fixed order). Inlined: as a call it would stop the vectorisation.
#[inline(always)]
fn record<const L: usize>(sums: &mut Sums, slot: u32, eu: &[f64; L], ev: &[f64; L]) {
    let Some(acc) = sums.data.get_mut(slot as usize) else {
        return;
    };
    acc[0] += tree_sum(*eu);
    acc[1] += tree_sum::<L>(std::array::from_fn(|l| eu[l] * eu[l]));
    acc[2] += tree_sum(*ev);
    acc[3] += tree_sum::<L>(std::array::from_fn(|l| ev[l] * ev[l]));
    acc[4] += tree_sum::<L>(std::array::from_fn(|l| eu[l] * ev[l]));
}

/// Runs processed side by side by the plain-filter kernel.
const LANES: usize = 8;

/// The plain two-state filters on a shape SVME, `L` runs in lock step. Draws the same
/// numbers in the same order as [`crate::model::track::simulate`] (amplitude, then one
/// noise per sample).
///
/// The filter runs on the errors (estimate − truth) rather than on the estimates: the
/// filters are linear and the truth is a straight line, so the error obeys the same
/// recursion with the measurement error `ΔUmax·s(t) + noise` as its input. That saves
/// the truth's additions and keeps the 10⁴ u offset of `U0` out of the rounding.
struct PlainLanes<const L: usize> {
    rng: [NormalStream; L],
    amp: [f64; L],
    /// Position errors, u.
    a: [f64; L],
    /// Velocity errors, u/s.
    b: [f64; L],
}

impl<const L: usize> PlainLanes<L> {
    /// Runs `first_run …` through their first two samples (reported at sample 1).
    fn start(prep: &Prepared, first_run: u64, sums: &mut Sums) -> Self {
        let s = &prep.s;
        let dt = s.dt_s();
        let mut rng: [NormalStream; L] = std::array::from_fn(|l| NormalStream::new(s.seed, first_run + l as u64));
        let mut amp = [0.0; L];
        let mut a = [0.0; L];
        let mut b = [0.0; L];
        let shape = |k: usize| s.svme.shape(s.t_s(k), s.tn_s);
        let (s0, s1) = (shape(0), shape(1));
        for l in 0..L {
            amp[l] = s.sigma_am * rng[l].normal();
            let e0 = amp[l] * s0 + s.sigma_n * rng[l].normal();
            let e1 = amp[l] * s1 + s.sigma_n * rng[l].normal();
            a[l] = e1;
            b[l] = (e1 - e0) / dt;
        }
        record(sums, prep.slot_of(1), &a, &b);
        Self { rng, amp, a, b }
    }

    /// The runs through the next steps of the design.
    fn advance(&mut self, prep: &Prepared, dt: f64, steps: &[PlainStep], sums: &mut Sums) {
        let sigma_n = prep.s.sigma_n;
        let (amp, mut a, mut b) = (self.amp, self.a, self.b);
        // Draw a block of noise first, then filter it: the filter loop has no calls in it
        // and vectorises across the lanes. The deviates are drawn one at a time: the
        // block fill across lanes (`random::fill_normals`, the same bits) is slower here,
        // because wyrand's 128-bit multiply stays scalar (measured: the Monte Carlo bench
        // 29–31 → 27–28 ms, `normal deviates` 3.3 against 2.0 ns a deviate).
        const BLOCK: usize = 64;
        let mut noise = [[0.0; L]; BLOCK];
        for block in steps.chunks(BLOCK) {
            for row in &mut noise[..block.len()] {
                for (x, rng) in row.iter_mut().zip(&mut self.rng) {
                    *x = sigma_n * rng.normal();
                }
            }
            for (st, row) in block.iter().zip(&noise) {
                for l in 0..L {
                    let m = amp[l] * st.shape + row[l];
                    let up = a[l] + b[l] * dt;
                    let innov = m - up;
                    a[l] = up + st.k1 * innov;
                    b[l] += st.k2 * innov;
                }
                record(sums, st.slot, &a, &b);
            }
        }
        (self.a, self.b) = (a, b);
    }
}
