//! The frames first: the app's background work (recomputes, the Monte Carlo, sweeps) runs
//! at a lower scheduling priority than the thread that draws.
//!
//! On two cores a drag at 1 kHz had four threads wanting a core: the frames, the
//! recompute and the Monte Carlo's two. The frame thread then spent about half of its long
//! frames waiting for a core (`/proc/thread-self/schedstat`: 20–40 ms frames with only
//! 8–20 ms of them on a core). With the work at a higher nice value the frame thread takes
//! a core when it wants one, and the work still has every core the frames leave.
//!
//! Linux only: there the nice value belongs to each thread, and a thread starts with its
//! creator's (so the threads a job spawns inherit it). Elsewhere the work keeps the
//! frames' priority.

/// The nice value of the app's background threads (the frames keep 0; 19 is the lowest).
#[cfg(not(target_arch = "wasm32"))]
pub const WORK_NICE: i32 = 10;

/// Lowers the calling thread's priority to [`WORK_NICE`] (Linux; a no-op elsewhere or if
/// the system refuses, which costs only the frames' smoothness).
#[cfg(not(target_arch = "wasm32"))]
pub fn lower_this_thread() {
    // On Linux `PRIO_PROCESS` with a thread id sets that thread alone; raising a nice
    // value needs no privilege.
    #[cfg(target_os = "linux")]
    let _ = rustix::process::setpriority_process(Some(rustix::thread::gettid()), WORK_NICE);
}

/// The calling thread's nice value (Linux; `None` elsewhere).
#[cfg(not(target_arch = "wasm32"))]
pub fn this_thread_nice() -> Option<i32> {
    #[cfg(target_os = "linux")]
    return rustix::process::getpriority_process(Some(rustix::thread::gettid())).ok();
    #[cfg(not(target_os = "linux"))]
    None
}

/// Makes rayon's global pool, which the app's Monte Carlo and sweeps run on, out of
/// threads at [`WORK_NICE`]. Call before anything uses rayon (the app's start); if the
/// pool already exists it is kept as it is (the work then runs at its priority).
#[cfg(not(target_arch = "wasm32"))]
pub fn lower_rayon_pool() {
    let _ = rayon::ThreadPoolBuilder::new().start_handler(|_| lower_this_thread()).build_global();
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    /// A lowered thread reads back the work's nice value, and a thread it spawns starts
    /// with it (the recompute's estimator threads rely on that); the caller is untouched.
    #[test]
    fn a_lowered_thread_and_its_children_run_at_the_works_nice() {
        let before = this_thread_nice();
        let (own, child) = std::thread::spawn(|| {
            lower_this_thread();
            let own = this_thread_nice();
            let child = std::thread::spawn(this_thread_nice).join().ok().flatten();
            (own, child)
        })
        .join()
        .expect("the thread runs");
        // A test runner started at a nice value above the work's cannot go below it.
        let want = before.map(|b| b.max(WORK_NICE));
        assert_eq!(own, want);
        assert_eq!(child, want);
        assert_eq!(this_thread_nice(), before);
    }
}
