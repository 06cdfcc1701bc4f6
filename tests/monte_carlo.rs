//! Monte Carlo against the exact curves, NEES, determinism.
#![allow(clippy::excessive_precision)] // reference values keep the digits they were computed with

use svme_lab::analysis::monte_carlo::{McJob, monte_carlo};
use svme_lab::estimate::EstimatorKind;
use svme_lab::model::random::NormalStream;
use svme_lab::model::{Calibration, Scenario, SvmeModel};

fn base(svme: SvmeModel) -> Scenario {
    Scenario { svme, rate_hz: 2.0, sigma_n: 0.5, seed: 7, ..Scenario::default() }
}

/// Share of output times at which the exact RMS lies inside the Monte Carlo 95 % limits.
fn inside_share(s: &Scenario, kind: EstimatorKind, runs: usize) -> f64 {
    let res = monte_carlo(s, kind, runs, 1).expect("valid");
    let inside = res
        .points
        .iter()
        .filter(|p| {
            p.rms_pos_lo <= p.exact_rms_pos
                && p.exact_rms_pos <= p.rms_pos_hi
                && p.rms_vel_lo <= p.exact_rms_vel
                && p.exact_rms_vel <= p.rms_vel_hi
        })
        .count();
    inside as f64 / res.points.len() as f64
}

#[test]
fn monte_carlo_rms_brackets_the_exact_curve() {
    // Each case is an independent experiment; a 95 % interval may miss now and then, and
    // misses come in runs (one SVME amplitude per run), so allow one case in ten to miss.
    let mut cases = Vec::new();
    for svme in [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::GaussMarkov, SvmeModel::Constant] {
        for kind in EstimatorKind::ALL {
            let mut s = base(svme);
            s.seed = 11 + cases.len() as u64;
            s.estimators.q = if kind == EstimatorKind::Kalman { 0.01 } else { 0.0 };
            s.estimators.n_max = 20;
            if kind == EstimatorKind::Augmented && svme == SvmeModel::Sine {
                s.estimators.calibration = Some(Calibration { rate_hz: 0.2, sigma: 0.3 });
            }
            cases.push((svme, kind, inside_share(&s, kind, 2000)));
        }
    }
    let bad: Vec<_> = cases.iter().filter(|c| c.2 < 0.5).collect();
    assert!(bad.len() <= cases.len() / 10, "exact RMS outside the MC limits: {bad:?}");
}

#[test]
fn monte_carlo_mean_is_zero_within_its_limits() {
    let s = base(SvmeModel::Sine);
    let res = monte_carlo(&s, EstimatorKind::Recursive, 4000, 10).expect("valid");
    let outside = res.points.iter().filter(|p| p.mean_pos.abs() > 1.5 * p.mean_pos_ci).count();
    assert!(outside * 5 <= res.points.len(), "{outside} of {} means far from zero", res.points.len());
}

#[test]
fn nees_shows_the_plain_filter_overconfident_and_the_consider_filter_honest() {
    let mut s = base(SvmeModel::Sine);
    s.sigma_am = 1.0;
    s.sigma_n = 0.2;
    let plain = monte_carlo(&s, EstimatorKind::Recursive, 1000, 1).expect("valid");
    let consider = monte_carlo(&s, EstimatorKind::Consider, 1000, 1).expect("valid");
    let late = |p: &&svme_lab::analysis::monte_carlo::McPoint| p.t_s > 10.0;
    assert!(plain.points.iter().filter(late).all(|p| p.nees > p.nees_hi), "plain filter should be over-confident");
    let inside = consider.points.iter().filter(|p| p.nees_lo <= p.nees && p.nees <= p.nees_hi).count();
    assert!(
        inside * 10 >= consider.points.len() * 8,
        "consider NEES inside its χ² bounds at {inside} of {}",
        consider.points.len()
    );
    // With no SVME at all the plain filter is consistent too.
    s.sigma_am = 0.0;
    let clean = monte_carlo(&s, EstimatorKind::Recursive, 1000, 1).expect("valid");
    let inside = clean.points.iter().filter(|p| p.nees_lo <= p.nees && p.nees <= p.nees_hi).count();
    assert!(inside * 10 >= clean.points.len() * 8);
}

#[test]
fn parallel_and_serial_runs_give_the_same_bits() {
    for (svme, kind) in [
        (SvmeModel::Sine, EstimatorKind::Recursive),
        (SvmeModel::GaussMarkov, EstimatorKind::Augmented),
        (SvmeModel::Linear, EstimatorKind::FixedSample),
    ] {
        let s = base(svme);
        let mut a = McJob::new(&s, kind, 300, 3).expect("valid");
        a.run_all(true, |_| true);
        let mut b = McJob::new(&s, kind, 300, 3).expect("valid");
        b.run_all(false, |_| true);
        let mut c = McJob::new(&s, kind, 300, 3).expect("valid");
        while !c.is_done() {
            c.step(1);
        }
        assert_eq!(a.result().points, b.result().points);
        assert_eq!(a.result().points, c.result().points);
    }
}

#[test]
fn fast_kernel_matches_the_generic_simulation() {
    // The plain-filter kernel must draw the same numbers as the track simulator: compare
    // it with the memory-limited filter run through the generic path by way of a scenario
    // the kernel does not take (a calibration that plain filters ignore).
    let s = base(SvmeModel::Sine);
    let fast = monte_carlo(&s, EstimatorKind::Kalman, 200, 1).expect("valid");
    let mut s2 = s.clone();
    s2.estimators.calibration = Some(Calibration { rate_hz: 1e-4 * 2.0, sigma: 1.0 });
    let generic = monte_carlo(&s2, EstimatorKind::Kalman, 200, 1).expect("valid");
    for (a, b) in fast.points.iter().zip(&generic.points) {
        assert!((a.rms_pos - b.rms_pos).abs() <= 1e-12 * a.rms_pos, "{} vs {}", a.rms_pos, b.rms_pos);
        assert!((a.mean_vel - b.mean_vel).abs() <= 1e-12 * a.rms_vel);
    }
}

#[test]
fn seeds_change_the_numbers_and_the_same_seed_repeats_them() {
    let s = base(SvmeModel::Sine);
    let a = monte_carlo(&s, EstimatorKind::Recursive, 100, 50).expect("valid");
    let b = monte_carlo(&s, EstimatorKind::Recursive, 100, 50).expect("valid");
    let c = monte_carlo(&Scenario { seed: 8, ..s }, EstimatorKind::Recursive, 100, 50).expect("valid");
    assert_eq!(a.points, b.points);
    assert_ne!(a.points, c.points);
}

#[test]
fn normal_stream_is_standard_normal() {
    // Kolmogorov–Smirnov against Φ(x) = erfc(−x/√2)/2, plus the first four moments.
    let n = 200_000;
    let mut rng = NormalStream::new(42, 0);
    let mut xs: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let m2 = xs.iter().map(|x| x * x).sum::<f64>() / n as f64;
    let m4 = xs.iter().map(|x| x.powi(4)).sum::<f64>() / n as f64;
    assert!(mean.abs() < 4.0 / (n as f64).sqrt());
    assert!((m2 - 1.0).abs() < 4.0 * (2.0 / n as f64).sqrt());
    assert!((m4 - 3.0).abs() < 4.0 * (96.0 / n as f64).sqrt());
    xs.sort_by(f64::total_cmp);
    let d = xs
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            let f = 0.5 * libm::erfc(-x / std::f64::consts::SQRT_2);
            (f - i as f64 / n as f64).abs().max(((i + 1) as f64 / n as f64 - f).abs())
        })
        .fold(0.0, f64::max);
    // KS critical value at 0.1 %: 1.95 / √n.
    assert!(d < 1.95 / (n as f64).sqrt(), "KS distance {d}");
    // The tail beyond the ziggurat's base layer is reached and correct in size.
    let tail = xs.iter().filter(|x| x.abs() > 3.654_152_885_361_009).count() as f64 / n as f64;
    let want = libm::erfc(3.654_152_885_361_009 / std::f64::consts::SQRT_2);
    assert!((tail - want).abs() < 5.0 * (want / n as f64).sqrt(), "tail share {tail} vs {want}");
}

#[test]
fn normal_stream_matches_an_independent_implementation() {
    // The same algorithms (SplitMix64 seeding of a main and a spare wyrand, the 256-layer
    // ziggurat whose rejected candidates finish from the spare generator) written afresh
    // in Python with its own maths library: `python3 tests/reference/normal_stream.py`.
    // Its tables differ from libm's in the last bits, so values agree to rounding.
    let mut rng = NormalStream::new(1, 0);
    let want = [0.344_312_137_278_822_4, 0.038_529_182_357_925_754, -1.384_371_533_790_754_5, 1.629_101_858_047_655_5];
    let got: Vec<f64> = (0..200).map(|_| rng.normal()).collect();
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= 1e-14 * w.abs(), "{g} vs {w}");
    }
    // Deviates whose main candidate was rejected (wedge test from the spare generator).
    for (k, w) in [
        (27, 0.973_818_419_474_068_3),
        (73, 0.159_508_913_475_360_6),
        (77, 1.750_411_065_279_134_7),
        (123, 0.137_285_306_402_737_42),
        (180, 0.985_912_242_301_516_2),
        (189, 0.338_037_902_655_482_1),
        (194, -0.070_643_801_572_266_89),
    ] {
        assert!((got[k] - w).abs() <= 1e-14 * w.abs(), "deviate {k}: {} vs {w}", got[k]);
    }
    // A tail deviate (beyond the base layer, Marsaglia's tail method).
    let mut rng = NormalStream::new(3, 0);
    let tail = (0..=206).map(|_| rng.normal()).last().unwrap_or(f64::NAN);
    assert!((tail - 3.841_693_640_610_742_5).abs() <= 1e-14 * 3.85, "tail {tail}");
    let mut rng = NormalStream::new(5, 9);
    let sum: f64 = (0..100_000).map(|_| rng.normal()).sum();
    assert!((sum - 373.575_011_168_930_6).abs() < 1e-9, "sum {sum}");
}

/// χ² goodness of fit of 1,000,000 deviates in 100 equiprobable cells (cell edges from
/// the inverse normal CDF by bisection on `erfc`), with the two outer cells split further
/// so that the tails are tested too. Seeded, so the outcome is fixed; the threshold is
/// the χ² 0.1 % point for the degrees of freedom.
#[test]
fn normal_stream_passes_a_chi_square_test() {
    let phi = |x: f64| 0.5 * libm::erfc(-x / std::f64::consts::SQRT_2);
    let inverse = |p: f64| {
        let (mut lo, mut hi) = (-10.0, 10.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if phi(mid) < p { lo = mid } else { hi = mid }
        }
        0.5 * (lo + hi)
    };
    // Probabilities of the cells: 98 cells of 1 %, and the outer 1 % on each side in
    // three parts (0.9 %, 0.09 %, 0.01 %).
    let mut edges_p = vec![0.0001, 0.001, 0.01];
    edges_p.extend((2..=98).map(|i| i as f64 / 100.0));
    edges_p.extend([0.99, 0.999, 0.9999]);
    let edges: Vec<f64> = edges_p.iter().map(|&p| inverse(p)).collect();
    let mut probs = Vec::new();
    let mut prev = 0.0;
    for &p in edges_p.iter().chain(std::iter::once(&1.0)) {
        probs.push(p - prev);
        prev = p;
    }
    let n = 1_000_000;
    let mut counts = vec![0u64; probs.len()];
    // Eight runs' streams interleaved as the Monte Carlo draws them.
    let mut lanes: [NormalStream; 8] = std::array::from_fn(|l| NormalStream::new(2024, l as u64));
    let mut block = vec![[0.0; 8]; n / 8];
    svme_lab::model::random::fill_normals(&mut lanes, 1.0, &mut block);
    for x in block.iter().flatten() {
        counts[edges.partition_point(|&e| e <= *x)] += 1;
    }
    let chi2: f64 = counts
        .iter()
        .zip(&probs)
        .map(|(&c, &p)| {
            let e = p * n as f64;
            (c as f64 - e).powi(2) / e
        })
        .sum();
    let dof = (probs.len() - 1) as f64;
    let limit = svme_lab::analysis::stats::chi2_quantile(0.999, dof);
    assert!(chi2 < limit, "χ² = {chi2} with {dof} degrees of freedom (0.1 % point {limit})");
    // And it is not suspiciously good either (0.1 % lower point).
    assert!(chi2 > svme_lab::analysis::stats::chi2_quantile(0.001, dof), "χ² = {chi2}");
}

#[test]
fn work_too_large_is_refused_with_the_field_named() {
    let s = Scenario { rate_hz: 1000.0, t_max_s: 1800.0, tn_s: 1800.0, ..Scenario::default() };
    let err = McJob::new(&s, EstimatorKind::Recursive, 100_000, 1).expect_err("too large");
    assert_eq!(err.field, "runs");
    let err = McJob::new(&s, EstimatorKind::Recursive, 0, 1).expect_err("zero runs");
    assert_eq!(err.field, "runs");
}

/// Scenarios of every path through the Monte Carlo, each longer than one block of a
/// streamed design (4096 events): the plain-filter kernel, a Gauss–Markov SVME with
/// calibrations, several sources (one unmodelled), a random-phase sine.
fn long_scenarios() -> Vec<Scenario> {
    use svme_lab::model::{Source, SourceModel};
    let sine = Scenario { rate_hz: 80.0, sigma_n: 0.3, seed: 3, ..Scenario::default() };
    let mut gm = Scenario { svme: SvmeModel::GaussMarkov, rate_hz: 80.0, sigma_n: 0.5, seed: 4, ..Scenario::default() };
    gm.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.2 });
    gm.estimators.q = 1e-3;
    let source =
        |name: &str, model, tn_s, sigma_am, modelled| Source { name: name.into(), model, tn_s, sigma_am, modelled };
    let mut multi = sine.clone();
    multi.extra_sources = vec![
        source("drift", SourceModel::GaussMarkov, 20.0, 0.5, true),
        source("tilt", SourceModel::Linear, 60.0, 2.0, false),
    ];
    multi.estimators.calibration = Some(Calibration { rate_hz: 1.0, sigma: 0.2 });
    let mut phase = sine.clone();
    phase.extra_sources = vec![source("phase", SourceModel::SinePhase, 30.0, 1.0, true)];
    vec![sine, gm, multi, phase]
}

#[test]
fn a_streamed_design_gives_the_same_bits_as_a_held_one() {
    // A long track's gains are computed again block by block for every chunk of runs
    // (bounded memory); a short one's are held. Every output must add the same runs in
    // the same order either way: the same bits, on every path, across chunks and lanes.
    // A held design's runs also read the sine from the sampled shapes, a streamed one's
    // evaluate it at every sample.
    for s in long_scenarios() {
        assert!(s.n_samples() > 4096);
        for kind in EstimatorKind::ALL {
            let runs = if kind == EstimatorKind::Kalman { 70 } else { 9 };
            let mut held = McJob::with_hold(&s, kind, runs, 7, usize::MAX).expect("valid");
            held.run_all(false, |_| true);
            let mut streamed = McJob::with_hold(&s, kind, runs, 7, 0).expect("valid");
            streamed.run_all(true, |_| true);
            assert_eq!(held.result().points, streamed.result().points, "{kind:?}, {} sources", s.sources().len());
        }
    }
}

#[test]
fn the_monte_carlo_equals_a_direct_loop_over_simulated_tracks() {
    // Independently of the kernels: simulate each track whole, run the estimator on it
    // (`FilterDesign::run`, `fixed_sample::run`) and take the statistics by plain sums.
    use svme_lab::estimate::filter::FilterDesign;
    use svme_lab::estimate::fixed_sample;
    use svme_lab::model::track::simulate;
    let runs = 12;
    for s in long_scenarios() {
        for kind in EstimatorKind::ALL {
            let mut job = McJob::with_hold(&s, kind, runs, 500, 0).expect("valid");
            job.run_all(false, |_| true);
            let mc = job.result();
            let design = FilterDesign::new(&s, kind);
            let mut sums = vec![[0.0f64; 4]; mc.points.len()];
            for r in 0..runs as u64 {
                let tr = simulate(&s, r);
                let est = match &design {
                    Some(d) => d.run(&tr.z, &tr.z_cal),
                    None => fixed_sample::run(&tr.t_s, &tr.z),
                };
                for (slot, p) in mc.points.iter().enumerate() {
                    let k = (p.t_s * s.rate_hz).round() as usize;
                    let [u, v] = est[k - 1];
                    let (eu, ev) = (u - tr.truth[k], v - s.u_dot);
                    sums[slot][0] += eu;
                    sums[slot][1] += eu * eu;
                    sums[slot][2] += ev;
                    sums[slot][3] += ev * ev;
                }
            }
            let m = runs as f64;
            for (p, sm) in mc.points.iter().zip(&sums) {
                // The plain kernel filters the errors, the direct loop the estimates (U0 =
                // 10⁴ u): their rounding differs by ~1e-16 of 10⁴ per step.
                let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-9 * scale.max(1e-300);
                assert!(
                    close(p.mean_pos, sm[0] / m, p.rms_pos),
                    "{kind:?} t = {}: {} vs {}",
                    p.t_s,
                    p.mean_pos,
                    sm[0] / m
                );
                assert!(close(p.rms_pos, (sm[1] / m).sqrt(), p.rms_pos), "{kind:?} t = {}", p.t_s);
                assert!(close(p.mean_vel, sm[2] / m, p.rms_vel), "{kind:?} t = {}", p.t_s);
                assert!(close(p.rms_vel, (sm[3] / m).sqrt(), p.rms_vel), "{kind:?} t = {}", p.t_s);
            }
        }
    }
}

#[test]
fn one_pass_over_the_gains_gives_every_track_the_bits_of_its_own_run() {
    use svme_lab::estimate::filter::FilterDesign;
    use svme_lab::model::track::simulate;
    for s in long_scenarios() {
        let tracks: Vec<_> = (0..5).map(|r| simulate(&s, r)).collect();
        let streams: Vec<(&[f64], &[f64])> = tracks.iter().map(|t| (&t.z[..], &t.z_cal[..])).collect();
        for kind in EstimatorKind::ALL {
            let Some(d) = FilterDesign::new(&s, kind) else { continue };
            let many = d.run_many(&streams);
            for (t, m) in tracks.iter().zip(&many) {
                assert_eq!(&d.run(&t.z, &t.z_cal), m, "{kind:?}");
            }
        }
    }
}
