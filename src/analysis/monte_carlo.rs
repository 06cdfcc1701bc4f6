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
use crate::estimate::filter::{FilterDesign, Sym2};
use crate::estimate::fixed_sample;
use crate::model::random::{NormalStream, fill_normals};
use crate::model::scenario::MAX_RUN_SAMPLES;
use crate::model::track::simulate;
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

/// What every run of one Monte Carlo shares: the scenario, gains, output times, exact curves.
#[derive(Debug)]
struct Prepared {
    s: Scenario,
    kind: EstimatorKind,
    design: Option<FilterDesign>,
    /// Sample indices (≥ 1) reported.
    out_samples: Vec<usize>,
    /// Output slot of each sample (`u32::MAX` where not reported).
    slot: Vec<u32>,
    /// `P⁻¹` of the estimator's reported covariance at each output, as (i11, i12, i22).
    p_inv: Vec<[f64; 3]>,
    /// The exact curves at the output samples only (streamed: a long track with a sparse
    /// output holds only what is written).
    exact: Vec<CurvePoint>,
    /// The plain-filter kernel's per-sample table, when that kernel applies.
    plain: Option<Vec<PlainStep>>,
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
        s.validate()?;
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
        let events = n + s.calibration_times().len();
        if runs as f64 * events as f64 > MAX_RUN_SAMPLES {
            return Err(ScenarioError {
                field: "runs",
                value: runs.to_string(),
                range: "runs × samples must stay below 2e10 (reduce the runs, the rate or the tracking time)",
            });
        }
        let design = FilterDesign::new(s, kind);
        let mut slot = vec![u32::MAX; n];
        let mut out_samples = Vec::new();
        for (k, slot_k) in slot.iter_mut().enumerate().skip(1) {
            if (k - 1) % every == 0 || k == n - 1 {
                *slot_k = out_samples.len() as u32;
                out_samples.push(k);
            }
        }
        // Point j of the stream is sample j + 1.
        let exact: Vec<CurvePoint> = CurveStream::new(s, kind)
            .enumerate()
            .filter(|(j, _)| slot.get(j + 1).is_some_and(|&sl| sl != u32::MAX))
            .map(|(_, p)| p.point)
            .collect();
        let p_inv = exact.iter().map(|p| inverse(&p.reported_psin, &p.total_psin())).collect();
        let kernel = s.is_single_source()
            && s.svme != SvmeModel::GaussMarkov
            && s.estimators.calibration.is_none()
            && matches!(kind, EstimatorKind::Recursive | EstimatorKind::MemoryLimited | EstimatorKind::Kalman);
        let plain = design.as_ref().filter(|_| kernel).map(|d| {
            d.events
                .iter()
                .filter_map(|ev| {
                    let k = ev.sample?;
                    Some(PlainStep { shape: ev.h[2], k1: ev.gain[0], k2: ev.gain[1], slot: slot[k] })
                })
                .collect()
        });
        let prep = Prepared { s: s.clone(), kind, design, out_samples, slot, p_inv, exact, plain };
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

fn run_chunk(prep: &Prepared, chunk: usize, runs: usize) -> Sums {
    let first = chunk * CHUNK_RUNS;
    let last = (first + CHUNK_RUNS).min(runs);
    let mut sums = Sums::new(prep.out_samples.len());
    match (&prep.design, &prep.plain) {
        (Some(design), Some(steps)) => {
            let mut r = first;
            while r + LANES <= last {
                plain_filter_block::<LANES>(prep, design.dt_s, steps, r as u64, &mut sums);
                r += LANES;
            }
            for run in r..last {
                plain_filter_block::<1>(prep, design.dt_s, steps, run as u64, &mut sums);
            }
        }
        _ => {
            for r in first..last {
                generic_run(prep, r as u64, &mut sums);
            }
        }
    }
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

/// Any estimator: simulate the track, run the estimator on it.
fn generic_run(prep: &Prepared, run: u64, sums: &mut Sums) {
    let s = &prep.s;
    let tr = simulate(s, run);
    let est = match &prep.design {
        Some(d) => d.run(&tr.z, &tr.z_cal),
        None => fixed_sample::run(&tr.t_s, &tr.z),
    };
    for (slot, &k) in prep.out_samples.iter().enumerate() {
        let Some(&[u, v]) = est.get(k - 1) else { continue };
        let Some(acc) = sums.data.get_mut(slot) else { continue };
        accumulate(acc, u - tr.truth[k], v - s.u_dot);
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
/// numbers in the same order as [`simulate`] (amplitude, then one noise per sample).
///
/// The filter runs on the errors (estimate − truth) rather than on the estimates: the
/// filters are linear and the truth is a straight line, so the error obeys the same
/// recursion with the measurement error `ΔUmax·s(t) + noise` as its input. That saves
/// the truth's additions and keeps the 10⁴ u offset of `U0` out of the rounding.
fn plain_filter_block<const L: usize>(prep: &Prepared, dt: f64, steps: &[PlainStep], first_run: u64, sums: &mut Sums) {
    let s = &prep.s;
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
    record(sums, prep.slot[1], &a, &b);
    // Draw a block of noise first (vectorised across the lanes), then filter it: the
    // filter loop has no calls in it and vectorises too.
    const BLOCK: usize = 64;
    let mut noise = [[0.0; L]; BLOCK];
    for block in steps.chunks(BLOCK) {
        fill_normals(&mut rng, s.sigma_n, &mut noise[..block.len()]);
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
}
