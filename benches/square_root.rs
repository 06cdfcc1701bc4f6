//! Cost per sample of the filters' design and exact curves (issue 14: square-root design;
//! issue 17's targets are ≤ 20 ns per sample per recursive estimator for the exact curves):
//! `cargo bench --no-default-features --bench square_root`.
//! Each case is 60,001 samples (Tn 60 s at 1 kHz, sine SVME, σ_n = 0.3, q = 0.01): divide by 60,000.

use criterion::{Criterion, criterion_group, criterion_main};
use svme_lab::analysis::exact::exact_curves;
use svme_lab::estimate::EstimatorKind;
use svme_lab::estimate::filter::FilterDesign;
use svme_lab::model::Scenario;

const RECURSIVE: [EstimatorKind; 5] = [
    EstimatorKind::Recursive,
    EstimatorKind::MemoryLimited,
    EstimatorKind::Kalman,
    EstimatorKind::Augmented,
    EstimatorKind::Consider,
];

fn workload() -> Scenario {
    let mut s = Scenario { rate_hz: 1000.0, sigma_n: 0.3, ..Scenario::default() };
    s.estimators.q = 0.01;
    s
}

fn design(c: &mut Criterion) {
    let s = workload();
    let mut g = c.benchmark_group("design 60k samples");
    g.sample_size(20);
    for kind in RECURSIVE {
        g.bench_function(kind.name(), |b| b.iter(|| std::hint::black_box(FilterDesign::new(&s, kind))));
    }
    g.finish();
}

fn curves(c: &mut Criterion) {
    let s = workload();
    let mut g = c.benchmark_group("exact curves 60k samples");
    g.sample_size(20);
    for kind in RECURSIVE {
        g.bench_function(kind.name(), |b| b.iter(|| std::hint::black_box(exact_curves(&s, kind))));
    }
    g.finish();
}

fn monitored(c: &mut Criterion) {
    let s = workload();
    let mut g = c.benchmark_group("monitored stream 60k samples");
    g.sample_size(20);
    for kind in RECURSIVE {
        g.bench_function(kind.name(), |b| {
            b.iter(|| {
                let total: f64 =
                    svme_lab::analysis::exact::CurveStream::monitored(&s, kind).map(|p| p.sensitivity).sum();
                std::hint::black_box(total)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, design, curves, monitored);
criterion_main!(benches);
