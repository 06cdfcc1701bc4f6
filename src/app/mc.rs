//! The app's Monte Carlo as background work: one job per enabled estimator, run one
//! after the other (each in parallel on native, a chunk at a time in the browser).

use super::background::{Job, Runner};
use crate::analysis::monte_carlo::{McJob, McResult};

/// The Monte Carlo of every enabled estimator.
pub struct McBatch {
    jobs: Vec<McJob>,
}

impl McBatch {
    /// A batch of jobs, run in order.
    pub fn new(jobs: Vec<McJob>) -> Self {
        Self { jobs }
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

    fn output(&self) -> Vec<McResult> {
        self.jobs.iter().map(McJob::result).collect()
    }
}

/// A Monte Carlo in progress.
pub type McRunner = Runner<McBatch>;
