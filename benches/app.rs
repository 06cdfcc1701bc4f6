//! App benchmarks: `cargo bench --bench app`.
//!
//! * a full recompute at the default settings (what every control change costs), and at
//!   1 kHz × 60 s (60,000 samples, all six estimators, σ_n = 0.3: the edge of the live range),
//!   on one core; the latter also on every core, as the app computes it;
//! * one whole egui frame of the app at 1440 × 900 (layout and plot building, no GPU).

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

fn frame(c: &mut Criterion) {
    for view in [View::Errors, View::Tracks] {
        let settings = Settings { view, ..Settings::default() };
        let mut h = Harness::builder()
            .with_size(egui::vec2(1440.0, 900.0))
            .with_context_setup(svme_lab::app::fonts::install)
            .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(settings));
        h.run_steps(3);
        c.bench_function(&format!("app: one frame, {view:?} view"), |b| b.iter(|| h.step()));
    }
}

criterion_group!(benches, recompute, frame);
criterion_main!(benches);
