//! The conditioning monitor (`analysis::conditioning`): what it flags, and that its flag
//! agrees with the perturbation behaviour it stands for.

use svme_lab::analysis::conditioning::{conditioning, is_reliable};
use svme_lab::analysis::exact::exact_curves;
use svme_lab::estimate::filter::Sym2;
use svme_lab::{EstimatorKind, Scenario, SvmeModel};

/// The app's defaults: u0 = 0, u_dot = 0.2, σ_n = 0.3, sine, Tn 60, σ_am 1, 10 Hz, q 0, n_max 100.
fn app_defaults() -> Scenario {
    Scenario { u0: 0.0, u_dot: 0.2, sigma_n: 0.3, ..Scenario::default() }
}

#[test]
fn nothing_is_flagged_at_the_defaults() {
    for s in [Scenario::default(), app_defaults()] {
        for kind in EstimatorKind::ALL {
            let c = conditioning(&s, kind);
            assert!(c.summary.is_reliable(), "{kind:?} at σ_n = {}: {:?}", s.sigma_n, c.summary);
            assert_eq!(c.summary.points, s.n_samples() - 1);
            assert!(c.summary.warning().is_none() && c.summary.caption().is_none());
        }
    }
}

#[test]
fn the_consider_filter_is_flagged_from_a_ratio_of_100() {
    for (sigma_am, sigma_n) in
        [(30.0, 0.3), (20.0, 0.2), (70.0, 0.3), (300.0, 1.0), (1e3, 1.0), (1e6, 1.0), (1e9, 1.0), (1e12, 1.0)]
    {
        let s = Scenario { sigma_am, sigma_n, ..app_defaults() };
        let c = conditioning(&s, EstimatorKind::Consider);
        assert!(!c.summary.is_reliable(), "σ_am/σ_n = {}: {:?}", sigma_am / sigma_n, c.summary);
        let warning = c.summary.warning().expect("a warning");
        assert!(warning.contains("unstable") && warning.contains("Consider"), "{warning}");
        let caption = c.summary.caption().expect("a caption");
        assert!(
            caption.starts_with("rounding decides this part of the consider filter's curve (σ_am/σ_n = "),
            "{caption}"
        );
        // The shaded stretches cover exactly the unreliable points.
        let spans = c.unreliable_spans();
        let inside = |t: f64| spans.iter().any(|&(a, b)| a <= t && t <= b);
        for (&t, &k) in c.t_s.iter().zip(&c.sensitivity) {
            assert_eq!(inside(t), !is_reliable(k), "t = {t}");
        }
    }
    // The lecture pair: 3 is fine, 300 is not.
    let three = conditioning(&Scenario { sigma_am: 3.0, sigma_n: 1.0, ..app_defaults() }, EstimatorKind::Consider);
    assert!(three.summary.is_reliable(), "{:?}", three.summary);
}

/// Largest relative change between two points, over the diagonals of the printed
/// covariances (total, noise part, reported: all positive when σ_n > 0).
fn change(a: &Sym2, b: &Sym2) -> f64 {
    ((a.p11 - b.p11) / a.p11).abs().max(((a.p22 - b.p22) / a.p22).abs())
}

#[test]
fn the_flag_is_the_perturbation_behaviour() {
    // A relative change of 1e-11 in σ_n: reliable points move by at most 1e-9, and every
    // point that moves more is flagged.
    let mut gm = Scenario { svme: SvmeModel::GaussMarkov, sigma_am: 2.0, sigma_n: 0.5, rate_hz: 4.0, ..app_defaults() };
    gm.estimators.q = 1e-3;
    let mut linear =
        Scenario { svme: SvmeModel::Linear, sigma_am: 5.0, sigma_n: 1.0, tn_s: 30.0, t_max_s: 30.0, ..app_defaults() };
    linear.estimators.q = 1e-2;
    linear.estimators.n_max = 20;
    let mut cases = vec![app_defaults(), gm, linear];
    for (sigma_am, sigma_n) in [(3.0, 1.0), (20.0, 0.2), (70.0, 0.3), (1e3, 1.0), (1e6, 1.0)] {
        cases.push(Scenario { sigma_am, sigma_n, ..app_defaults() });
    }
    let (mut flagged, mut checked) = (0, 0);
    for s in &cases {
        let nudged = Scenario { sigma_n: s.sigma_n * (1.0 + 1e-11), ..s.clone() };
        for kind in EstimatorKind::ALL {
            let a = exact_curves(s, kind).points;
            let b = exact_curves(&nudged, kind).points;
            let c = conditioning(s, kind);
            for ((p, q), &k) in a.iter().zip(&b).zip(&c.sensitivity) {
                let moved = change(&p.total_psin(), &q.total_psin())
                    .max(change(&p.noise_psin, &q.noise_psin))
                    .max(change(&p.reported_psin, &q.reported_psin));
                checked += 1;
                if is_reliable(k) {
                    assert!(
                        moved <= 1e-9,
                        "{kind:?} σ_am {} σ_n {} t {}: moved {moved:e}, sensitivity {k}",
                        s.sigma_am,
                        s.sigma_n,
                        p.t_s
                    );
                } else {
                    flagged += 1;
                }
            }
        }
    }
    // The consider filter at 70/0.3 moves by tens of per cent: many points are flagged.
    assert!(flagged > 1000 && flagged < checked, "{flagged} of {checked}");
}
