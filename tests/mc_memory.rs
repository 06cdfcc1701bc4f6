//! The Monte Carlo of a long track in memory bounded by its output (issue 14): the peak
//! resident memory of this process (one test, so nothing else runs beside it) grows by
//! far less than the track's gains would take (2 million events × 120 bytes = 240 MB).

use svme_lab::analysis::monte_carlo::monte_carlo;
use svme_lab::estimate::EstimatorKind;
use svme_lab::model::{Calibration, Scenario, Source, SourceModel, SvmeModel};

/// Peak resident set size of this process so far, bytes (Linux `VmHWM`).
#[cfg(target_os = "linux")]
fn peak_rss_bytes() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("procfs");
    let line = status.lines().find(|l| l.starts_with("VmHWM:")).expect("VmHWM line");
    let kb: u64 = line.split_whitespace().nth(1).and_then(|v| v.parse().ok()).expect("a number of kB");
    kb * 1024
}

#[cfg(target_os = "linux")]
#[test]
fn a_two_million_sample_monte_carlo_stays_within_a_few_megabytes() {
    // `svme-lab mc --runs 1 --rate 1e5 --t-max 19.99 --every 100000`, and the same
    // through the other paths: the plain kernel, a filter that estimates the SVME with
    // calibrations, several sources, the fixed sample.
    let base = Scenario { rate_hz: 1e5, t_max_s: 19.99, sigma_n: 1.0, ..Scenario::default() };
    let mut gm = Scenario { svme: SvmeModel::GaussMarkov, ..base.clone() };
    gm.estimators.calibration = Some(Calibration { rate_hz: 1.0, sigma: 0.2 });
    let mut multi = base.clone();
    multi.extra_sources = vec![Source::new("drift", SourceModel::GaussMarkov, 20.0, 0.5)];
    for (s, kind) in [
        (&base, EstimatorKind::Kalman),
        (&gm, EstimatorKind::Augmented),
        (&multi, EstimatorKind::Consider),
        (&base, EstimatorKind::FixedSample),
    ] {
        assert!(s.n_samples() > 1_900_000);
        let before = peak_rss_bytes();
        let res = monte_carlo(s, kind, 1, 100_000).expect("valid");
        let grown = peak_rss_bytes().saturating_sub(before);
        assert_eq!(res.points.len(), 21, "{kind:?}");
        assert!(res.points.iter().all(|p| p.rms_pos.is_finite() && p.exact_rms_pos.is_finite()), "{kind:?}");
        assert!(grown < 32 << 20, "{kind:?}: the peak memory grew by {} MB", grown >> 20);
    }
}
