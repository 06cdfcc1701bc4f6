//! A sweep as background work: all cores on native, a few grid points per step in the browser.

use crate::analysis::sweep::{SweepJob, SweepResult};
use crate::app::background::{Job, Runner};

impl Job for SweepJob {
    type Output = SweepResult;

    fn total(&self) -> usize {
        self.cells()
    }

    fn done(&self) -> usize {
        self.cells_done()
    }

    fn is_done(&self) -> bool {
        SweepJob::is_done(self)
    }

    fn step(&mut self) {
        SweepJob::step(self, 4);
    }

    fn run_all(&mut self, progress: &mut dyn FnMut(usize) -> bool) -> bool {
        SweepJob::run_all(self, true, progress)
    }

    fn output(self) -> SweepResult {
        self.result()
    }
}

/// A sweep in progress.
pub type SweepRunner = Runner<SweepJob>;
