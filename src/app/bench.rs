//! The recompute benchmark of the browser's `#bench` and of `svme-lab bench`: the same
//! cases, the same warm-up and the same median, so that the two can be compared in one
//! session (issue 17: the browser within 1.5× of native).

use super::results::{Cores, Partial, compute_on};
use super::settings::Settings;
use crate::estimate::{EstimatorKind, EstimatorSet};

/// One benchmark case: a full recompute of these settings.
pub struct BenchCase {
    /// What it is, as printed.
    pub name: &'static str,
    /// The settings recomputed.
    pub settings: Settings,
    /// Timed runs (the median is reported).
    pub runs: usize,
    /// The cores it may use (one, as in the browser, unless the case says otherwise).
    pub cores: Cores,
}

/// The cases: the defaults (what every control change costs), and the edge of the live
/// range, 1 kHz × 60 s (60,001 samples, all six estimators, σ_n = 0.3), on one core as
/// in the browser; natively also the latter on every core (the app's background recompute
/// takes every core but the frames' one, [`Cores::BesideFrames`]: on two cores, one).
pub fn cases() -> Vec<BenchCase> {
    let mut fast = Settings { enabled: EstimatorSet::ALL, ..Settings::default() };
    fast.scenario.rate_hz = 1000.0;
    fast.scenario.sigma_n = 0.3;
    let mut cases = vec![
        BenchCase { name: "full recompute at defaults", settings: Settings::default(), runs: 31, cores: Cores::One },
        BenchCase { name: "at 1 kHz × 60 s", settings: fast.clone(), runs: 7, cores: Cores::One },
    ];
    if cfg!(not(target_arch = "wasm32")) {
        cases.push(BenchCase { name: "at 1 kHz × 60 s on every core", settings: fast, runs: 7, cores: Cores::All });
    }
    cases
}

/// Median time of `case.runs` recomputes, ms, after `warm_s` seconds of warm-up (the
/// browser first runs new wasm in a baseline tier and optimises hot code after a while).
pub fn median_ms(case: &BenchCase, warm_s: f64) -> f64 {
    let warm = web_time::Instant::now();
    while warm.elapsed().as_secs_f64() < warm_s {
        std::hint::black_box(compute_on(&case.settings, case.cores));
    }
    let mut times: Vec<f64> = (0..case.runs.max(1))
        .map(|_| {
            let start = web_time::Instant::now();
            std::hint::black_box(compute_on(&case.settings, case.cores));
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// The recompute of `settings` stepped as the browser steps it between frames (the
/// tracks, then [`Partial::step`] slices, then the results): the longest of those pieces
/// and their number, median over `runs` recomputes. A frame of the browser waits for at
/// most one piece.
pub fn longest_slice_ms(settings: &Settings, runs: usize) -> (f64, usize) {
    let since = |start: web_time::Instant| start.elapsed().as_secs_f64() * 1e3;
    let mut longest: Vec<f64> = Vec::with_capacity(runs.max(1));
    let mut pieces = 0;
    for _ in 0..runs.max(1) {
        let start = web_time::Instant::now();
        let mut p = Partial::new(settings);
        let mut worst = since(start);
        pieces = 1;
        while !p.is_done() {
            let start = web_time::Instant::now();
            p.step();
            worst = worst.max(since(start));
            pieces += 1;
        }
        let start = web_time::Instant::now();
        std::hint::black_box(p.finish());
        longest.push(worst.max(since(start)));
        pieces += 1;
    }
    longest.sort_by(f64::total_cmp);
    (longest.get(longest.len() / 2).copied().unwrap_or(f64::NAN), pieces)
}

/// The README's sweep ([`SweepSpec::readme_case`](crate::analysis::sweep::SweepSpec::readme_case))
/// for the consider filter, stepped as the browser
/// steps it (`SweepJob::step`, 4 cells at a time as the app's runner does), on one core:
/// the median of `runs` whole sweeps and the longest step (what a browser frame may wait
/// for), ms. The consider filter's cells are each their own recursion.
pub fn stepped_sweep_ms(runs: usize) -> (f64, f64) {
    use crate::analysis::sweep::{SweepJob, SweepSpec};
    let spec = SweepSpec::readme_case(EstimatorKind::Consider);
    let since = |start: web_time::Instant| start.elapsed().as_secs_f64() * 1e3;
    let mut longest: f64 = 0.0;
    let mut times: Vec<f64> = (0..runs.max(1))
        .filter_map(|_| {
            let start = web_time::Instant::now();
            let mut job = SweepJob::new(spec.clone()).ok()?;
            while !job.is_done() {
                let step = web_time::Instant::now();
                job.step(4);
                longest = longest.max(since(step));
            }
            std::hint::black_box(job.result());
            Some(since(start))
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (times.get(times.len() / 2).copied().unwrap_or(f64::NAN), longest)
}

/// Runs every case and returns the one-line report ("SVME Lab bench: full recompute at
/// defaults, median 1.234 ms (31 runs); at 1 kHz × 60 s, median 123.4 ms (7 runs); …;
/// stepped as in the browser, longest slice 4.5 ms of 80; consider sweep 100 × 100
/// stepped as in the browser, 1234 ms (3 runs), longest step 3.1 ms") and the recompute
/// medians, ms.
pub fn run() -> (String, Vec<f64>) {
    let mut parts = Vec::new();
    let mut medians = Vec::new();
    let cases = cases();
    for (i, case) in cases.iter().enumerate() {
        let m = median_ms(case, if i == 0 { 1.0 } else { 0.0 });
        parts.push(format!("{}, median {m:.3} ms ({} runs)", case.name, case.runs));
        medians.push(m);
    }
    if let Some(fast) = cases.get(1) {
        let (longest, pieces) = longest_slice_ms(&fast.settings, 3);
        parts.push(format!("{} stepped as in the browser, longest slice {longest:.1} ms of {pieces}", fast.name));
    }
    let runs = 3;
    let (sweep_ms, longest_step_ms) = stepped_sweep_ms(runs);
    parts.push(format!(
        "consider sweep 100 × 100 stepped as in the browser, {sweep_ms:.0} ms ({runs} runs), longest step {longest_step_ms:.1} ms"
    ));
    (format!("SVME Lab bench: {}", parts.join("; ")), medians)
}
