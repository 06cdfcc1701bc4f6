//! A sweep off the UI thread: a worker thread (all cores) on native, a few grid points
//! per frame in the browser. Like the Monte Carlo runner, a result carries the generation it
//! was started for, so a stale one is dropped.

use crate::analysis::sweep::{SweepJob, SweepResult};

#[cfg(not(target_arch = "wasm32"))]
use std::sync::{
    Arc,
    atomic::{AtomicBool, AtomicUsize, Ordering},
    mpsc,
};

/// A sweep in progress.
#[derive(Default)]
pub struct SweepRunner {
    generation: u64,
    cells: usize,
    #[cfg(not(target_arch = "wasm32"))]
    worker: Option<Worker>,
    #[cfg(target_arch = "wasm32")]
    job: Option<SweepJob>,
}

#[cfg(not(target_arch = "wasm32"))]
struct Worker {
    cancel: Arc<AtomicBool>,
    done: Arc<AtomicUsize>,
    result: mpsc::Receiver<SweepResult>,
}

impl Drop for SweepRunner {
    fn drop(&mut self) {
        self.cancel();
    }
}

impl SweepRunner {
    /// Starts `job` for generation `generation`, cancelling any running sweep.
    pub fn start(&mut self, job: SweepJob, generation: u64) {
        self.cancel();
        self.generation = generation;
        self.cells = job.cells();
        #[cfg(not(target_arch = "wasm32"))]
        {
            let mut job = job;
            let cancel = Arc::new(AtomicBool::new(false));
            let done = Arc::new(AtomicUsize::new(0));
            let (tx, rx) = mpsc::channel();
            let (c, d) = (cancel.clone(), done.clone());
            let spawned = std::thread::Builder::new().name("sweep".into()).spawn(move || {
                let finished = job.run_all(true, |cells| {
                    d.store(cells, Ordering::Relaxed);
                    !c.load(Ordering::Relaxed)
                });
                if finished {
                    let _ = tx.send(job.result());
                }
            });
            if spawned.is_ok() {
                self.worker = Some(Worker { cancel, done, result: rx });
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.job = Some(job);
        }
    }

    /// Stops the sweep in progress; its result will not be delivered.
    pub fn cancel(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(w) = self.worker.take() {
            w.cancel.store(true, Ordering::Relaxed);
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.job = None;
        }
    }

    /// Is a sweep in progress?
    pub fn is_running(&self) -> bool {
        #[cfg(not(target_arch = "wasm32"))]
        return self.worker.is_some();
        #[cfg(target_arch = "wasm32")]
        return self.job.is_some();
    }

    /// Grid points done and in all.
    pub fn progress(&self) -> (usize, usize) {
        #[cfg(not(target_arch = "wasm32"))]
        let done = self.worker.as_ref().map_or(0, |w| w.done.load(Ordering::Relaxed));
        #[cfg(target_arch = "wasm32")]
        let done = self.job.as_ref().map_or(0, SweepJob::cells_done);
        (done, self.cells)
    }

    /// Advances the sweep (in the browser, for about `budget_ms`) and returns a finished
    /// result with its generation.
    pub fn poll(&mut self, budget_ms: f64) -> Option<(u64, SweepResult)> {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = budget_ms;
            let w = self.worker.as_ref()?;
            match w.result.try_recv() {
                Ok(res) => {
                    self.worker = None;
                    Some((self.generation, res))
                }
                Err(mpsc::TryRecvError::Empty) => None,
                Err(mpsc::TryRecvError::Disconnected) => {
                    self.worker = None;
                    None
                }
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            let start = web_time::Instant::now();
            let job = self.job.as_mut()?;
            while !job.is_done() && start.elapsed().as_secs_f64() * 1e3 < budget_ms {
                job.step(4);
            }
            if job.is_done() {
                let res = job.result();
                self.job = None;
                return Some((self.generation, res));
            }
            None
        }
    }
}
