//! Large Monte Carlo work off the UI thread: a worker thread on native, a few chunks per
//! frame in the browser. Results carry the generation of the settings they were started
//! for; the app drops those of an older generation.

use crate::analysis::monte_carlo::{McJob, McResult};

#[cfg(not(target_arch = "wasm32"))]
use std::sync::{
    Arc,
    atomic::{AtomicBool, AtomicUsize, Ordering},
    mpsc,
};

/// A Monte Carlo in progress.
#[derive(Default)]
pub struct McRunner {
    generation: u64,
    total_runs: usize,
    #[cfg(not(target_arch = "wasm32"))]
    worker: Option<Worker>,
    #[cfg(target_arch = "wasm32")]
    jobs: Option<(Vec<McJob>, usize)>,
}

#[cfg(not(target_arch = "wasm32"))]
struct Worker {
    cancel: Arc<AtomicBool>,
    done: Arc<AtomicUsize>,
    result: mpsc::Receiver<Vec<McResult>>,
}

impl Drop for McRunner {
    fn drop(&mut self) {
        self.cancel();
    }
}

impl McRunner {
    /// Starts `jobs` for settings generation `generation`, cancelling any running work.
    pub fn start(&mut self, jobs: Vec<McJob>, generation: u64) {
        self.cancel();
        self.generation = generation;
        self.total_runs = jobs.iter().map(McJob::runs).sum();
        #[cfg(not(target_arch = "wasm32"))]
        {
            let cancel = Arc::new(AtomicBool::new(false));
            let done = Arc::new(AtomicUsize::new(0));
            let (tx, rx) = mpsc::channel();
            let (c, d) = (cancel.clone(), done.clone());
            let spawned = std::thread::Builder::new().name("monte-carlo".into()).spawn(move || {
                let mut results = Vec::with_capacity(jobs.len());
                let mut base = 0;
                for mut job in jobs {
                    let runs = job.runs();
                    let finished = job.run_all(true, |n| {
                        d.store(base + n, Ordering::Relaxed);
                        !c.load(Ordering::Relaxed)
                    });
                    if !finished {
                        return;
                    }
                    base += runs;
                    results.push(job.result());
                }
                let _ = tx.send(results);
            });
            if spawned.is_ok() {
                self.worker = Some(Worker { cancel, done, result: rx });
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.jobs = Some((jobs, 0));
        }
    }

    /// Stops the work in progress; its result will not be delivered.
    pub fn cancel(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(w) = self.worker.take() {
            w.cancel.store(true, Ordering::Relaxed);
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.jobs = None;
        }
    }

    /// Is work in progress?
    pub fn is_running(&self) -> bool {
        #[cfg(not(target_arch = "wasm32"))]
        return self.worker.is_some();
        #[cfg(target_arch = "wasm32")]
        return self.jobs.is_some();
    }

    /// Runs done and runs in all.
    pub fn progress(&self) -> (usize, usize) {
        #[cfg(not(target_arch = "wasm32"))]
        let done = self.worker.as_ref().map_or(0, |w| w.done.load(Ordering::Relaxed));
        #[cfg(target_arch = "wasm32")]
        let done = self.jobs.as_ref().map_or(0, |(jobs, _)| jobs.iter().map(McJob::runs_done).sum());
        (done, self.total_runs)
    }

    /// Advances the work (in the browser, for about `budget_ms`) and returns a finished
    /// result with its generation.
    pub fn poll(&mut self, budget_ms: f64) -> Option<(u64, Vec<McResult>)> {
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
            let (jobs, current) = self.jobs.as_mut()?;
            while start.elapsed().as_secs_f64() * 1e3 < budget_ms {
                let Some(job) = jobs.get_mut(*current) else { break };
                if job.is_done() {
                    *current += 1;
                    continue;
                }
                job.step(1);
            }
            if jobs.iter().all(McJob::is_done) {
                let res = jobs.iter().map(McJob::result).collect();
                self.jobs = None;
                return Some((self.generation, res));
            }
            None
        }
    }
}
