//! The guided tour says what to look at; these tests check that what it says is true of
//! the scenario each step sets up, computed independently of the views (exact curves,
//! the LS noise formula, the NEES of the exact covariances).
#![cfg(feature = "gui")]

use svme_lab::analysis::closed_form::sine_corrected;
use svme_lab::analysis::exact::{CurvePoint, exact_curves};
use svme_lab::app::i18n::Lang;
use svme_lab::app::settings::PaperPage;
use svme_lab::app::settings::{Settings, View};
use svme_lab::app::tour::{STEPS, Tour};
use svme_lab::app::views::paper::{Fig3, fig3_scenario};
use svme_lab::estimate::EstimatorKind;
use svme_lab::model::SvmeModel;

fn step(i: usize) -> Settings {
    let mut s = Settings { lang: Lang::Uk, export_dir: "/tmp/x".to_owned(), ..Settings::default() };
    let mut tour = Tour::default();
    tour.go(i, &mut s);
    assert_eq!(tour.step, Some(i));
    s
}

fn last(s: &Settings, kind: EstimatorKind) -> CurvePoint {
    *exact_curves(&s.scenario, kind).points.last().expect("points")
}

/// Expected NEES of (U, U̇): tr(P⁻¹ Σ) with P the estimator's covariance, Σ the true one.
fn nees(p: &CurvePoint) -> f64 {
    let (r, s) = (p.reported_psin, p.total_psin());
    let det = r.p11 * r.p22 - r.p12 * r.p12;
    (r.p22 * s.p11 - 2.0 * r.p12 * s.p12 + r.p11 * s.p22) / det
}

#[test]
fn every_step_is_a_valid_scenario_and_keeps_the_language() {
    assert!((5..=8).contains(&STEPS.len()));
    for i in 0..STEPS.len() {
        let s = step(i);
        s.scenario.validate().unwrap_or_else(|e| panic!("step {i}: {e}"));
        assert_eq!(s.lang, Lang::Uk, "step {i}");
        assert_eq!(s.export_dir, "/tmp/x", "step {i}");
        assert!(!s.enabled_kinds().is_empty(), "step {i}");
    }
}

#[test]
fn step_1_every_line_tracker_returns_the_linear_drift_exactly() {
    let s = step(0);
    assert_eq!(s.scenario.svme, SvmeModel::Linear);
    assert_eq!(s.view, View::Tracks);
    let tn = s.scenario.tn_s;
    for kind in s.enabled_kinds() {
        for p in exact_curves(&s.scenario, kind).points {
            // The SVME part of the current-position error is the drift itself, eq. 1.
            assert!((p.en - (1.0 - 2.0 * p.t_s / tn)).abs() < 1e-9, "{kind:?} at {}", p.t_s);
            assert!((p.v + 2.0 / tn).abs() < 1e-9, "{kind:?} rate at {}", p.t_s);
        }
    }
}

#[test]
fn step_2_recursive_equals_fixed_sample_and_memory_limited_departs() {
    let s = step(1);
    let fixed = exact_curves(&s.scenario, EstimatorKind::FixedSample).points;
    let rec = exact_curves(&s.scenario, EstimatorKind::Recursive).points;
    let mem = exact_curves(&s.scenario, EstimatorKind::MemoryLimited).points;
    let n_max = s.scenario.estimators.n_max;
    for (i, (f, r)) in fixed.iter().zip(&rec).enumerate() {
        assert!((f.en - r.en).abs() < 1e-9 && (f.noise_psin.p11 - r.noise_psin.p11).abs() < 1e-9, "sample {i}");
    }
    let (f, m) = (fixed.last().expect("fixed"), mem.last().expect("memory"));
    assert!((f.en - m.en).abs() > 0.05, "memory-limited departs: {} vs {}", m.en, f.en);
    // Before n_max the two coincide.
    let early = n_max / 2;
    assert!((fixed[early].en - mem[early].en).abs() < 1e-9);
}

#[test]
fn steps_3_4_the_rate_moves_the_noise_part_not_the_svme_part() {
    let (slow, fast) = (step(2), step(3));
    assert_eq!((slow.scenario.rate_hz, fast.scenario.rate_hz), (1.0, 100.0));
    let (a, b) = (last(&slow, EstimatorKind::FixedSample), last(&fast, EstimatorKind::FixedSample));
    // The SVME part tends to the continuous fit (eq. 10 corrected): within 10 % at 1 Hz.
    let cont = sine_corrected(slow.scenario.t_max_s, slow.scenario.tn_s).v;
    assert!((a.v - b.v).abs() < 0.1 * cont.abs(), "SVME part {} vs {} (continuous {cont})", a.v, b.v);
    // LS slope variance 12σ²/(Δ²·n(n²−1)) with n samples: ratio of the two RMS.
    let ls_sd = |rate: f64, n: f64| (12.0 * rate * rate / (n * (n * n - 1.0))).sqrt();
    let (na, nb) = (slow.scenario.n_samples() as f64, fast.scenario.n_samples() as f64);
    let expect = ls_sd(100.0, nb) / ls_sd(1.0, na);
    let got = (b.noise_psin.p22 / a.noise_psin.p22).sqrt();
    assert!((got / expect - 1.0).abs() < 1e-6, "noise ratio {got} vs {expect}");
    assert!((got - 0.1).abs() < 0.01, "about √(1/100): {got}");
}

#[test]
fn step_5_processing_the_svme_in_the_filter_cuts_the_error() {
    let s = step(4);
    let plain = last(&s, EstimatorKind::Recursive).total_psin().p11.sqrt();
    let augmented = last(&s, EstimatorKind::Augmented).total_psin().p11.sqrt();
    assert!(augmented < 0.5 * plain, "augmented {augmented} vs recursive {plain}");
}

#[test]
fn step_6_the_plain_filter_is_over_confident_and_the_svme_aware_ones_are_not() {
    let s = step(5);
    assert!(s.mc_runs > 0, "the NEES plot needs Monte Carlo runs");
    assert!(nees(&last(&s, EstimatorKind::Recursive)) > 20.0);
    for kind in [EstimatorKind::Augmented, EstimatorKind::Consider] {
        let n = nees(&last(&s, kind));
        assert!((n - 2.0).abs() < 0.05, "{kind:?}: {n}");
    }
}

#[test]
fn step_7_fig3_at_50_s_gives_the_verdicts_the_step_states() {
    let s = step(6);
    assert_eq!((s.view, s.paper_page), (View::Paper, PaperPage::Figure));
    let fig = Fig3::compute(&fig3_scenario(&s.scenario));
    let c = fig.continuous_conclusions.expect("continuous");
    // docs/errata.md: max |en| = 1.200791 at 0.301436 Tn; sup |v|·Tn = 2π.
    assert!((c.max_abs_en.0 - 1.200791).abs() < 1e-5);
    assert!((c.max_abs_en.1 / 50.0 - 0.301436).abs() < 1e-3);
    assert!(c.position_claim_holds() && !c.rate_claim_holds_per_tn() && c.rate_claim_holds_per_second());
    assert_eq!(c.late_claim_holds_per_second(), Some(true));
    let d = fig.conclusions.expect("discrete");
    assert!(d.position_claim_holds() && !d.rate_claim_holds_per_tn() && d.rate_claim_holds_per_second());
}

#[test]
fn step_8_rounding_decides_the_consider_filter_at_300_and_not_at_3() {
    use svme_lab::analysis::conditioning::conditioning;
    let s = step(7);
    assert_eq!(s.view, View::Errors);
    assert!((s.scenario.sigma_am / s.scenario.sigma_n - 300.0).abs() < 1e-9);
    assert!(!conditioning(&s.scenario, EstimatorKind::Consider).summary.is_reliable(), "flagged at 300");
    assert!(conditioning(&s.scenario, EstimatorKind::Kalman).summary.is_reliable(), "plain Kalman well-conditioned");
    // The same scenario at σ_am/σ_n = 3, as the Paper view's note offers.
    let calm = svme_lab::paper::stability::lecture_scenario(3.0);
    assert!(conditioning(&calm, EstimatorKind::Consider).summary.is_reliable(), "not flagged at 3");
    // Independently of the monitor: a relative 1e-11 change of σ_n moves the consider
    // filter's total RMS position error by far more than 1e-9 somewhere at 300 …
    let moved = |sc: &svme_lab::model::Scenario| {
        let mut p = sc.clone();
        p.sigma_n *= 1.0 + 1e-11;
        let (a, b) = (exact_curves(sc, EstimatorKind::Consider), exact_curves(&p, EstimatorKind::Consider));
        a.points
            .iter()
            .zip(&b.points)
            .map(|(x, y)| {
                let (u, v) = (x.total_psin().p11.sqrt(), y.total_psin().p11.sqrt());
                (u - v).abs() / u.abs().max(1e-300)
            })
            .fold(0.0, f64::max)
    };
    assert!(moved(&s.scenario) > 1e-6, "at 300: {}", moved(&s.scenario));
    // … and by less than 1e-9 everywhere at 3.
    assert!(moved(&calm) < 1e-9, "at 3: {}", moved(&calm));
}
