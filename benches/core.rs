//! Benchmarks of the numerical core: `cargo bench --no-default-features --bench core`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use svme_lab::analysis::exact::exact_curves;
use svme_lab::analysis::monte_carlo::McJob;
use svme_lab::analysis::sweep::{Metric, SweepJob, SweepSpec};
use svme_lab::estimate::EstimatorKind;
use svme_lab::model::{Scenario, SvmeModel};

fn exact_default(c: &mut Criterion) {
    let s = Scenario::default();
    c.bench_function("exact curves, default scenario, all 6 estimators", |b| {
        b.iter(|| {
            for kind in EstimatorKind::ALL {
                std::hint::black_box(exact_curves(&s, kind));
            }
        })
    });
}

/// The workload: 1000 runs × 6001 samples (Tn 60 s at 100 Hz), sine SVME, σ_n = 1, Kalman q = 0.
fn mc_workload() -> Scenario {
    Scenario { tn_s: 60.0, t_max_s: 60.0, rate_hz: 100.0, sigma_n: 1.0, svme: SvmeModel::Sine, ..Scenario::default() }
}

fn monte_carlo(c: &mut Criterion) {
    let s = mc_workload();
    let mut g = c.benchmark_group("monte carlo 1000 runs x 6001 samples, Kalman q=0");
    g.sample_size(20);
    for (name, parallel) in [("one core", false), ("all cores", true)] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut job = McJob::new(&s, EstimatorKind::Kalman, 1000, 1).expect("valid");
                job.run_all(parallel, |_| true);
                std::hint::black_box(job.result())
            })
        });
    }
    g.finish();
}

/// The sweep ([`SweepSpec::readme_case`]) for four estimators and the design
/// comparison, on one core and all, and the consider filter stepped as in the browser.
fn sweeps(c: &mut Criterion) {
    let mut g = c.benchmark_group("sweep 100x100, Tn 10..600 s x noise, 10 Hz");
    g.sample_size(10);
    let kinds =
        [EstimatorKind::FixedSample, EstimatorKind::Recursive, EstimatorKind::Augmented, EstimatorKind::Consider];
    let mut cases: Vec<(String, SweepSpec)> = kinds.map(|k| (k.name().to_owned(), SweepSpec::readme_case(k))).into();
    // The design comparison: plain Kalman ÷ bias-augmented, RMS velocity.
    let comparison = SweepSpec { metric: Metric::AugmentedGainVel, ..SweepSpec::readme_case(EstimatorKind::Augmented) };
    cases.push(("augmented_gain_vel".to_owned(), comparison));
    // The browser's way: a few cells a frame (`SweepJob::step`, 4 at a time as the app's
    // runner steps it), on one core.
    let stepped = SweepSpec::readme_case(EstimatorKind::Consider);
    g.bench_function("consider, stepped 4 cells at a time", |b| {
        b.iter(|| {
            let mut job = SweepJob::new(stepped.clone()).expect("valid");
            while !job.is_done() {
                job.step(4);
            }
            std::hint::black_box(job.result())
        })
    });
    for (name, spec) in &cases {
        for (mode, parallel) in [("one core", false), ("all cores", true)] {
            g.bench_function(format!("{name}, {mode}"), |b| {
                b.iter(|| {
                    let mut job = SweepJob::new(spec.clone()).expect("valid");
                    job.run_all(parallel, |_| true);
                    std::hint::black_box(job.result())
                })
            });
        }
    }
    g.finish();
}

/// Exact curves at 1 kHz over 60 s (60,000 samples, σ_n > 0), one estimator at a time:
/// criterion's throughput is samples per second, so 1 / throughput is ns per sample.
fn exact_per_sample(c: &mut Criterion) {
    let s = Scenario { rate_hz: 1000.0, sigma_n: 0.3, ..Scenario::default() };
    let mut g = c.benchmark_group("exact curves per sample, 60000 samples");
    g.sample_size(20);
    g.throughput(Throughput::Elements(s.n_samples() as u64));
    for kind in EstimatorKind::ALL {
        g.bench_function(kind.name(), |b| b.iter(|| std::hint::black_box(exact_curves(&s, kind))));
    }
    g.finish();
}

criterion_group!(benches, exact_default, monte_carlo, sweeps);

/// Normal deviates, the bound of the Monte Carlo: the stream one deviate at a time, the
/// block fill across 16 runs that the Monte Carlo uses, and `rand_distr`'s ziggurat on
/// `rand`'s small generator for scale. Throughput in deviates per second.
fn normals(c: &mut Criterion) {
    use svme_lab::model::random::{NormalStream, fill_normals};
    const N: usize = 6_001_000;
    // Under its old name too, so that it compares with baselines saved before the group.
    c.bench_function("6,001,000 normal deviates", |b| {
        b.iter(|| {
            let mut rng = NormalStream::new(1, 0);
            let mut acc = 0.0;
            for _ in 0..N {
                acc += rng.normal();
            }
            std::hint::black_box(acc)
        })
    });
    let mut g = c.benchmark_group("normal deviates");
    g.sample_size(20);
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("one at a time", |b| {
        b.iter(|| {
            let mut rng = NormalStream::new(1, 0);
            let mut acc = 0.0;
            for _ in 0..N {
                acc += rng.normal();
            }
            std::hint::black_box(acc)
        })
    });
    // 5860 blocks of 64 rows × 16 runs: 6,000,640 deviates.
    g.throughput(Throughput::Elements((N / 1024 * 1024) as u64));
    g.bench_function("block fill, 16 runs side by side", |b| {
        let mut block = vec![[0.0; 16]; 64];
        b.iter(|| {
            let mut rng: [NormalStream; 16] = std::array::from_fn(|l| NormalStream::new(1, l as u64));
            let mut acc = 0.0;
            for _ in 0..N / (16 * 64) {
                fill_normals(&mut rng, 1.0, &mut block);
                acc += block[63][15];
            }
            std::hint::black_box(acc)
        })
    });
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("rand_distr StandardNormal, SmallRng", |b| {
        use rand::{Rng, SeedableRng};
        b.iter(|| {
            let mut rng = rand::rngs::SmallRng::seed_from_u64(1);
            let mut acc = 0.0;
            for _ in 0..N {
                let x: f64 = rng.sample(rand_distr::StandardNormal);
                acc += x;
            }
            std::hint::black_box(acc)
        })
    });
    g.finish();
}
criterion_group!(extra, normals, exact_per_sample);
criterion_main!(benches, extra);
