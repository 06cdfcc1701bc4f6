//! Property tests: no valid scenario gives NaN, infinity or a negative variance; bad ones are refused by name.

use proptest::prelude::*;
use svme_lab::analysis::exact::exact_curves;
use svme_lab::analysis::monte_carlo::McJob;
use svme_lab::estimate::EstimatorKind;
use svme_lab::estimate::filter::Sym2;
use svme_lab::model::{Calibration, Scenario, SvmeModel};

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

fn scenario() -> impl Strategy<Value = Scenario> {
    (
        log_uniform(0.01, 1e5),
        prop_oneof![Just(0.0), log_uniform(1e-6, 1e6)],
        log_uniform(0.01, 1e3),
        prop_oneof![Just(0.0), log_uniform(1e-6, 1e6)],
        0.05f64..3.0,
        0usize..4,
        prop_oneof![Just(0.0), log_uniform(1e-8, 1e8)],
        2usize..500,
        proptest::option::of((log_uniform(1e-3, 10.0), log_uniform(1e-6, 1e3))),
        any::<u64>(),
    )
        .prop_filter_map("too many samples", |(tn, sam, rate, sn, frac, m, q, n_max, cal, seed)| {
            let s = Scenario {
                tn_s: tn,
                sigma_am: sam,
                rate_hz: rate,
                sigma_n: sn,
                t_max_s: (tn * frac).max(2.0 / rate),
                svme: SvmeModel::ALL[m],
                seed,
                estimators: svme_lab::model::EstimatorSettings {
                    n_max,
                    q,
                    calibration: cal.map(|(rate_hz, sigma)| Calibration { rate_hz, sigma }),
                },
                ..Scenario::default()
            };
            (s.validate().is_ok() && s.n_samples() <= 3000).then_some(s)
        })
}

fn sane(p: &Sym2) -> bool {
    p.p11.is_finite() && p.p12.is_finite() && p.p22.is_finite() && p.p11 >= 0.0 && p.p22 >= 0.0
}

proptest! {
    // A fixed seed keeps CI repeatable; change it locally to explore further.
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_213), ..ProptestConfig::default() })]

    #[test]
    fn exact_curves_are_finite_with_non_negative_variances(s in scenario()) {
        for kind in EstimatorKind::ALL {
            let c = exact_curves(&s, kind);
            prop_assert_eq!(c.points.len(), s.n_samples() - 1);
            for p in &c.points {
                prop_assert!(p.e0.is_finite() && p.v.is_finite() && p.en.is_finite(), "{kind:?} at {}", p.t_s);
                for m in [p.svme_psi0, p.svme_psin, p.noise_psin, p.reported_psin, p.total_psin(), p.total_psi0()] {
                    prop_assert!(sane(&m), "{kind:?} at {}: {m:?}", p.t_s);
                }
            }
        }
    }

    #[test]
    fn monte_carlo_is_finite(s in scenario(), k in 0usize..6) {
        let kind = EstimatorKind::ALL[k];
        let mut job = McJob::new(&s, kind, 20, 7).expect("valid scenario");
        job.run_all(false, |_| true);
        for p in job.result().points {
            for x in [p.mean_pos, p.rms_pos, p.rms_pos_lo, p.rms_pos_hi, p.mean_vel, p.rms_vel, p.exact_rms_pos, p.exact_rms_vel, p.nees, p.nees_lo, p.nees_hi] {
                prop_assert!(x.is_finite(), "{kind:?} at {}: {p:?}", p.t_s);
            }
        }
    }

    #[test]
    fn bad_values_are_refused_by_field(v in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(-1.0), Just(0.0), Just(-1e300)], which in 0usize..5) {
        let mut s = Scenario::default();
        let field = match which {
            0 => { s.tn_s = v; "tn_s" }
            1 => { s.rate_hz = v; "rate_hz" }
            2 => { s.t_max_s = v; "t_max_s" }
            3 => { s.sigma_am = if v == 0.0 { -0.5 } else { v }; "sigma_am" }
            _ => { s.sigma_n = if v == 0.0 { f64::NEG_INFINITY } else { v }; "sigma_n" }
        };
        let err = s.validate().expect_err("must be refused");
        prop_assert_eq!(err.field, field);
        prop_assert!(!err.range.is_empty());
    }
}

#[test]
fn saved_scenarios_round_trip_and_bad_files_name_the_field() {
    let mut s = Scenario::default();
    s.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.1 });
    s.svme = SvmeModel::GaussMarkov;
    assert_eq!(Scenario::from_json(&s.to_json()).expect("round trip"), s);
    let bad = [
        (r#"{"tn_s": -3}"#, "tn_s"),
        (r#"{"tn_s": "sixty"}"#, "tn_s"),
        (r#"{"estimators": {"q": -1}}"#, "q"),
        (r#"{"estimators": {"calibration": {"sigma": 0}}}"#, "calibration.sigma"),
        (r#"{"svme": "square"}"#, "svme"),
        (r#"{"rate_hz": 10, "bogus": 1}"#, "bogus"),
        (r#"{"rate_hz": 10"#, "(file)"),
    ];
    for (text, field) in bad {
        let err = Scenario::from_json(text).expect_err(text).to_string();
        assert!(err.contains(field), "{text}: '{err}' should name {field}");
    }
}
