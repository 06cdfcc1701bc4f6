//! Long work off the UI thread: a worker thread (all cores, below the frames' priority:
//! [`super::priority`]) on native, a slice per frame
//! in the browser (no threads there). A result carries the generation of the settings it
//! was started for, so the app can drop a stale one. Used for the Monte Carlo, sweeps and
//! recomputes too large for a frame.

#[cfg(not(target_arch = "wasm32"))]
use std::sync::{
    Arc,
    atomic::{AtomicBool, AtomicUsize, Ordering},
    mpsc,
};

/// Work that can run to the end with progress reports, or a small slice at a time.
// Each target uses part of it: native runs call `run_all`, the browser's frame stepping
// calls `done`, `is_done` and `step`.
#[allow(dead_code)]
pub trait Job: Send + 'static {
    /// What the finished work gives.
    type Output: Send + 'static;
    /// Units of work in all (runs, grid points).
    fn total(&self) -> usize;
    /// Units done so far.
    fn done(&self) -> usize;
    /// Is it finished?
    fn is_done(&self) -> bool;
    /// Does a small slice (the browser calls this until its frame budget is spent).
    fn step(&mut self);
    /// Runs to the end (in parallel where it can), calling `progress(done)` between
    /// batches; returns `false` if `progress` asked to stop.
    fn run_all(&mut self, progress: &mut dyn FnMut(usize) -> bool) -> bool;
    /// The result (the job is done with: a large result is moved out, not copied).
    fn output(self) -> Self::Output;
}

/// A job in progress.
pub struct Runner<J: Job> {
    generation: u64,
    total: usize,
    #[cfg(not(target_arch = "wasm32"))]
    worker: Option<Worker<J::Output>>,
    #[cfg(target_arch = "wasm32")]
    job: Option<J>,
}

#[cfg(not(target_arch = "wasm32"))]
struct Worker<T> {
    cancel: Arc<AtomicBool>,
    done: Arc<AtomicUsize>,
    result: mpsc::Receiver<T>,
}

impl<J: Job> Default for Runner<J> {
    fn default() -> Self {
        Self {
            generation: 0,
            total: 0,
            #[cfg(not(target_arch = "wasm32"))]
            worker: None,
            #[cfg(target_arch = "wasm32")]
            job: None,
        }
    }
}

impl<J: Job> Drop for Runner<J> {
    fn drop(&mut self) {
        self.cancel();
    }
}

impl<J: Job> Runner<J> {
    /// Starts `job` for settings generation `generation`, cancelling any running work.
    pub fn start(&mut self, job: J, generation: u64) {
        self.cancel();
        self.generation = generation;
        self.total = job.total();
        #[cfg(not(target_arch = "wasm32"))]
        {
            let mut job = job;
            let cancel = Arc::new(AtomicBool::new(false));
            let done = Arc::new(AtomicUsize::new(0));
            let (tx, rx) = mpsc::channel();
            let (c, d) = (cancel.clone(), done.clone());
            let spawned = std::thread::Builder::new().name("background".into()).spawn(move || {
                // Below the frames: a drag stays smooth while this runs.
                super::priority::lower_this_thread();
                let finished = job.run_all(&mut |n| {
                    d.store(n, Ordering::Relaxed);
                    !c.load(Ordering::Relaxed)
                });
                if finished {
                    let _ = tx.send(job.output());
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

    /// Stops the work in progress; its result will not be delivered.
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

    /// Is work in progress?
    pub fn is_running(&self) -> bool {
        #[cfg(not(target_arch = "wasm32"))]
        return self.worker.is_some();
        #[cfg(target_arch = "wasm32")]
        return self.job.is_some();
    }

    /// Units done and units in all.
    pub fn progress(&self) -> (usize, usize) {
        #[cfg(not(target_arch = "wasm32"))]
        let done = self.worker.as_ref().map_or(0, |w| w.done.load(Ordering::Relaxed));
        #[cfg(target_arch = "wasm32")]
        let done = self.job.as_ref().map_or(0, J::done);
        (done, self.total)
    }

    /// Advances the work (in the browser, for about `budget_ms`) and returns a finished
    /// result with its generation.
    pub fn poll(&mut self, budget_ms: f64) -> Option<(u64, J::Output)> {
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
                job.step();
            }
            if job.is_done() {
                return self.job.take().map(|job| (self.generation, job.output()));
            }
            None
        }
    }
}
