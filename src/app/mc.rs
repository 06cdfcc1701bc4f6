//! The app's Monte Carlo as background work: one job per enabled estimator, run one
//! after the other (each in parallel on native, a chunk at a time in the browser).

use super::background::{Job, Runner};
use super::results::computed_as;
use crate::analysis::monte_carlo::{McJob, McResult};
use crate::estimate::EstimatorKind;
use crate::model::Scenario;

/// The Monte Carlo of every enabled estimator.
pub struct McBatch {
    jobs: Vec<McJob>,
    /// Each estimator of the result, in order, with the job that computes it (one job
    /// serves every estimator that is the same filter: [`computed_as`]).
    shown: Vec<(EstimatorKind, usize)>,
}

impl McBatch {
    /// The Monte Carlo of `kinds` in `s`: `runs` runs, every `every`-th sample reported.
    /// An estimator whose job cannot be made is left out.
    pub fn of(s: &Scenario, kinds: &[EstimatorKind], runs: usize, every: usize) -> Self {
        let (mut jobs, mut shown) = (Vec::new(), Vec::<(EstimatorKind, usize)>::new());
        for &k in kinds {
            let from = computed_as(s, k, kinds);
            if let Some(&(_, j)) = shown.iter().find(|&&(shown_kind, _)| from != k && shown_kind == from) {
                shown.push((k, j));
            } else if let Ok(job) = McJob::new(s, k, runs, every) {
                shown.push((k, jobs.len()));
                jobs.push(job);
            }
        }
        Self { jobs, shown }
    }

    /// True when there is nothing to run.
    pub fn is_empty(&self) -> bool {
        self.jobs.is_empty()
    }

    /// True when the batch has a result for each of `kinds` (none was left out).
    pub fn covers(&self, kinds: &[EstimatorKind]) -> bool {
        self.shown.len() == kinds.len()
    }

    /// Runs every job to its end on this thread (a Monte Carlo small enough for the frame).
    pub fn run_here(&mut self) {
        for job in &mut self.jobs {
            job.step(usize::MAX);
        }
    }

    /// The results, one per estimator in order (each copy under its own name).
    pub fn results(&self) -> Vec<McResult> {
        let results: Vec<McResult> = self.jobs.iter().map(McJob::result).collect();
        self.shown.iter().map(|&(kind, j)| McResult { kind, ..results[j].clone() }).collect()
    }
}

impl Job for McBatch {
    type Output = Vec<McResult>;

    fn total(&self) -> usize {
        self.jobs.iter().map(McJob::runs).sum()
    }

    fn done(&self) -> usize {
        self.jobs.iter().map(McJob::runs_done).sum()
    }

    fn is_done(&self) -> bool {
        self.jobs.iter().all(McJob::is_done)
    }

    fn step(&mut self) {
        if let Some(job) = self.jobs.iter_mut().find(|j| !j.is_done()) {
            job.step(1);
        }
    }

    fn run_all(&mut self, progress: &mut dyn FnMut(usize) -> bool) -> bool {
        let mut base = 0;
        for job in &mut self.jobs {
            let runs = job.runs();
            if !job.run_all(true, |n| progress(base + n)) {
                return false;
            }
            base += runs;
        }
        true
    }

    fn output(self) -> Vec<McResult> {
        self.results()
    }
}

/// A Monte Carlo in progress.
pub type McRunner = Runner<McBatch>;
