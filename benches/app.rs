//! App benchmarks: `cargo bench --bench app`.
//!
//! * a full recompute at the default settings (what every control change costs), and at
//!   1 kHz × 60 s (60,000 samples, all six estimators, σ_n = 0.3: the edge of the live range),
//!   on one core; the latter also on every core, as the app computes it;
//! * one whole egui frame of the app at 1440 × 900 (layout and plot building, no GPU), at
//!   the defaults and at 1 kHz × 60 s;
//! * one frame of a drag at 1 kHz × 60 s (a new setting every frame).

use criterion::{Criterion, criterion_group, criterion_main};
use egui_kittest::Harness;
use svme_lab::app::SvmeApp;
use svme_lab::app::results::{Cores, compute_on};
use svme_lab::app::settings::{Settings, View};

/// The binary's allocator (`src/main.rs`), so that the recompute allocates as in the app.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn recompute(c: &mut Criterion) {
    // One core: the targets, and what the browser has.
    let settings = Settings::default();
    c.bench_function("app: full recompute at defaults", |b| {
        b.iter(|| std::hint::black_box(compute_on(&settings, Cores::One)))
    });
    // The same case as `svme-lab bench` and the browser's `#bench`.
    let cases = svme_lab::app::bench::cases();
    let fast = &cases[1].settings;
    assert_eq!(fast.scenario.n_samples(), 60_001);
    let mut group = c.benchmark_group("app");
    group.sample_size(10);
    group.bench_function("full recompute at 1 kHz × 60 s", |b| {
        b.iter(|| std::hint::black_box(compute_on(fast, Cores::One)))
    });
    // As the app computes it: the estimators shared out over the cores.
    group.bench_function("full recompute at 1 kHz × 60 s, every core", |b| {
        b.iter(|| std::hint::black_box(compute_on(fast, Cores::All)))
    });
    group.finish();
}

/// The app at 1440 × 900 with its own fonts, after its first frames.
fn app_harness(settings: Settings) -> Harness<'static, SvmeApp> {
    // As the app starts: its Monte Carlo's threads below the frames (once; later calls keep
    // the pool).
    svme_lab::app::priority::lower_rayon_pool();
    let mut h = Harness::builder()
        .with_size(egui::vec2(1440.0, 900.0))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(settings));
    h.run_steps(3);
    h
}

fn frame(c: &mut Criterion) {
    let fast = svme_lab::app::bench::cases()[1].settings.clone();
    for (at, base) in [("", Settings::default()), (" at 1 kHz", fast)] {
        for view in [View::Errors, View::Tracks] {
            let mut h = app_harness(Settings { view, ..base.clone() });
            c.bench_function(&format!("app: one frame{at}, {view:?} view"), |b| b.iter(|| h.step()));
        }
    }
}

/// A drag at 1 kHz × 60 s: every frame a new Tn, as a slider gives, so every frame asks
/// for a recompute (the app's: all six estimators, on every core).
fn drag(c: &mut Criterion) {
    let cases = svme_lab::app::bench::cases();
    let mut h = app_harness(Settings { view: View::Errors, ..cases[1].settings.clone() });
    let mut i = 0u64;
    // The next step of the drag.
    let mut drag_step = |h: &mut Harness<'static, SvmeApp>| {
        i += 1;
        h.state_mut().settings.scenario.tn_s = 60.0 + (i % 10_000) as f64 * 1e-3;
        h.step();
    };
    let mut group = c.benchmark_group("app");
    group.sample_size(20);
    group.bench_function("one frame of a drag at 1 kHz, Errors view", |b| b.iter(|| drag_step(&mut h)));
    group.finish();
    // How often the curves follow the drag, in 3 s of it: the frames without and with new
    // results, each as count, total and longest time, ms.
    let mut stats = [(0usize, 0.0_f64, 0.0_f64); 2];
    let start = std::time::Instant::now();
    while start.elapsed().as_secs_f64() < 3.0 {
        let shown = h.state().results.scenario.tn_s;
        let frame = std::time::Instant::now();
        drag_step(&mut h);
        let ms = frame.elapsed().as_secs_f64() * 1e3;
        let st = &mut stats[usize::from(h.state().results.scenario.tn_s != shown)];
        *st = (st.0 + 1, st.1 + ms, st.2.max(ms));
    }
    let [(n0, t0, l0), (n1, t1, l1)] = stats;
    println!(
        "a drag at 1 kHz for 3 s: {n0} frames without new results (mean {:.1} ms, longest {l0:.0} ms), {n1} with (mean {:.1} ms, longest {l1:.0} ms)",
        t0 / n0.max(1) as f64,
        t1 / n1.max(1) as f64
    );
}

criterion_group!(benches, recompute, frame, drag);
criterion_main!(benches);
