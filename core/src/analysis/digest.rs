//! A fingerprint of a fixed set of computations (Monte Carlo streams and statistics,
//! exact curves, closed forms, a sweep), so that two builds can be checked to compute the
//! same bits: `svme-lab digest` natively, `#selftest` in the browser (`web/check.sh`
//! compares them). Every transcendental function in the core comes from `libm`, and Rust
//! does not contract or reorder floating-point arithmetic, so x86_64 and wasm32 agree.

use super::closed_form;
use super::csv;
use super::exact::exact_curves;
use super::monte_carlo::McJob;
use super::sweep::{AxisScale, Metric, SweepAxis, SweepJob, SweepParam, SweepSpec};
use crate::estimate::EstimatorKind;
use crate::model::{Calibration, Scenario, SvmeModel};

/// 64-bit FNV-1a hash.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// The computations, as CSV text (numbers in shortest round-trip form, so the text pins every bit).
pub fn reference_text() -> String {
    let mut text = String::new();
    let sine = Scenario { sigma_n: 0.3, ..Scenario::default() };
    let mut gm = Scenario { svme: SvmeModel::GaussMarkov, sigma_n: 0.5, rate_hz: 4.0, seed: 7, ..Scenario::default() };
    gm.estimators.calibration = Some(Calibration { rate_hz: 0.2, sigma: 0.1 });
    gm.estimators.q = 1e-3;
    for (s, kind, runs) in [
        (&sine, EstimatorKind::Kalman, 64),
        (&sine, EstimatorKind::Consider, 64),
        (&gm, EstimatorKind::Augmented, 40),
        (&gm, EstimatorKind::FixedSample, 40),
    ] {
        if let Ok(mut job) = McJob::new(s, kind, runs, 20) {
            job.step(usize::MAX);
            text.push_str(&csv::mc_csv(&job.result()));
        }
    }
    for kind in [EstimatorKind::MemoryLimited, EstimatorKind::Augmented] {
        text.push_str(&csv::curves_csv(&exact_curves(&gm, kind), 25));
    }
    // The fixed sample of a shape model: its points are computed a block at a time in
    // SIMD lanes (since issue 17, stop 25), so the browser's lanes are checked too.
    text.push_str(&csv::curves_csv(&exact_curves(&sine, EstimatorKind::FixedSample), 25));
    text.push_str(&csv::closed_form_csv(&sine, closed_form::sine_corrected, 60));
    let spec = SweepSpec {
        base: sine,
        x: SweepAxis { param: SweepParam::Tn, lo: 10.0, hi: 300.0, scale: AxisScale::Log, n: 6 },
        y: SweepAxis { param: SweepParam::Rate, lo: 0.5, hi: 20.0, scale: AxisScale::Log, n: 5 },
        metric: Metric::MeanNees,
        estimator: EstimatorKind::Kalman,
        t_max_follows_tn: true,
    };
    if let Ok(mut job) = SweepJob::new(spec) {
        job.step(usize::MAX);
        text.push_str(&csv::sweep_csv(&job.result()));
    }
    text
}

/// `fnv1a64=<16 hex digits> bytes=<length>` of [`reference_text`].
pub fn reference_digest() -> String {
    let text = reference_text();
    format!("fnv1a64={:016x} bytes={}", fnv1a64(text.as_bytes()), text.len())
}

#[cfg(test)]
mod tests {
    use super::fnv1a64;

    #[test]
    fn fnv1a64_known_vectors() {
        // From the FNV reference test suite.
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }
}
