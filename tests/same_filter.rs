//! Estimators that are the same filter in a scenario (`filter::same_filter_as`): each is
//! computed in full here, and the two give the same bits everywhere; where they are not
//! the same filter, the results differ.

use svme_lab::analysis::conditioning::conditioning;
use svme_lab::analysis::exact::exact_curves;
use svme_lab::analysis::monte_carlo::monte_carlo;
use svme_lab::estimate::EstimatorKind as K;
use svme_lab::estimate::filter::{FilterDesign, same_filter, same_filter_as};
use svme_lab::model::track::simulate;
use svme_lab::model::{Calibration, Scenario, Source, SourceModel, SvmeModel};

/// Scenarios that exercise every code path: each SVME model, several sources, no noise,
/// a calibration (used by the bias-augmented filter only), non-default rates.
fn scenarios() -> Vec<Scenario> {
    let base = Scenario { rate_hz: 4.0, t_max_s: 30.0, tn_s: 40.0, sigma_n: 0.7, seed: 3, ..Scenario::default() };
    let mut out = Vec::new();
    for svme in [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::GaussMarkov, SvmeModel::Constant] {
        out.push(Scenario { svme, ..base.clone() });
    }
    out.push(Scenario { sigma_n: 0.0, ..base.clone() });
    let mut calibrated = base.clone();
    calibrated.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.2 });
    out.push(calibrated);
    let mut multi = base.clone();
    multi.extra_sources =
        vec![Source { name: "offset".into(), model: SourceModel::Constant, tn_s: 30.0, sigma_am: 0.3, modelled: true }];
    out.push(multi);
    out
}

/// Asserts that `a` and `b` give the same bits in `s`: exact curves, the monitor's
/// sensitivities, the estimates along a simulated track and a Monte Carlo.
fn assert_same_bits(s: &Scenario, a: K, b: K) {
    let (ca, cb) = (exact_curves(s, a), exact_curves(s, b));
    assert!(!ca.points.is_empty());
    assert_eq!(ca.points, cb.points, "{a:?} and {b:?} curves in {s:?}");
    let (ma, mb) = (conditioning(s, a), conditioning(s, b));
    assert_eq!(ma.sensitivity, mb.sensitivity, "{a:?} and {b:?} sensitivities");
    assert_eq!(ma.summary.worst_sensitivity, mb.summary.worst_sensitivity);
    let track = simulate(s, 5);
    let run = |k| FilterDesign::new(s, k).expect("recursive").run(&track.z, &track.z_cal);
    assert_eq!(run(a), run(b), "{a:?} and {b:?} on a track");
    let (ra, rb) = (monte_carlo(s, a, 40, 1).expect("valid"), monte_carlo(s, b, 40, 1).expect("valid"));
    assert_eq!(ra.points, rb.points, "{a:?} and {b:?} Monte Carlo");
}

#[test]
fn the_kalman_filter_without_process_noise_is_the_growing_memory_filter() {
    for s in scenarios() {
        assert_eq!(same_filter_as(K::Kalman, &s), Some(K::Recursive));
        assert_same_bits(&s, K::Recursive, K::Kalman);
        // With process noise it is another filter, and its curves differ.
        let mut noisy = s.clone();
        noisy.estimators.q = 1e-4;
        assert_eq!(same_filter_as(K::Kalman, &noisy), None);
        assert_ne!(exact_curves(&noisy, K::Kalman).points, exact_curves(&noisy, K::Recursive).points);
    }
}

#[test]
fn a_memory_limited_filter_that_never_freezes_is_the_growing_memory_filter() {
    for s in scenarios() {
        let n = s.n_samples();
        // Its gains freeze after sample n_max − 1: at or after the last sample (n − 1) they never act.
        let mut never = s.clone();
        never.estimators.n_max = n;
        assert_eq!(same_filter_as(K::MemoryLimited, &never), Some(K::Recursive));
        assert_same_bits(&never, K::Recursive, K::MemoryLimited);
        // One sample fewer: the frozen gain acts at the last sample alone.
        let mut last = s.clone();
        last.estimators.n_max = n - 1;
        assert_eq!(same_filter_as(K::MemoryLimited, &last), None);
        let (m, r) = (exact_curves(&last, K::MemoryLimited).points, exact_curves(&last, K::Recursive).points);
        assert_eq!(m[..m.len() - 1], r[..r.len() - 1]);
        assert_ne!(m.last(), r.last());
        // The default memory (100 samples) freezes well before the end here.
        assert_eq!(same_filter_as(K::MemoryLimited, &s), None);
    }
}

#[test]
fn the_other_estimators_have_no_twin() {
    for s in scenarios() {
        for k in [K::FixedSample, K::Recursive, K::Augmented, K::Consider] {
            assert_eq!(same_filter_as(k, &s), None, "{k:?}");
        }
        // A Kalman filter at q = 0 is listed after both; it is the first of them.
        let mut never = s.clone();
        never.estimators.n_max = s.n_samples();
        assert_eq!(same_filter_as(K::Kalman, &never), Some(K::Recursive));
        // Without the growing-memory filter the other two are still one filter.
        assert!(same_filter(K::MemoryLimited, K::Kalman, &never));
        assert_same_bits(&never, K::MemoryLimited, K::Kalman);
        assert!(!same_filter(K::MemoryLimited, K::Kalman, &s));
        assert!(!same_filter(K::FixedSample, K::FixedSample, &s));
    }
}
