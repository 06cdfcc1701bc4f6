//! Radar geometry: the linearised Cartesian covariance against Monte Carlo, where the
//! linearisation holds and where it stops holding.

use svme_lab::analysis::stats::chi2_quantile;
use svme_lab::estimate::EstimatorKind;
use svme_lab::estimate::filter::Sym2;
use svme_lab::model::SvmeModel;
use svme_lab::radar::plan::{PlanEstimator, ellipse, ellipse_at, linearised_cov, measurements, to_xy};
use svme_lab::radar::{Channel, RadarScenario};

/// Monte Carlo at revisit `k`: the mean of the estimates, and the mean NEES of their
/// deviations from the ellipse centre against the linearised total covariance.
fn monte_carlo(rs: &RadarScenario, kind: EstimatorKind, k: usize, runs: u64) -> ([f64; 2], f64) {
    let est = PlanEstimator::new(rs, kind);
    let e = ellipse_at(rs, &est, k);
    let mut mean = [0.0; 2];
    let mut nees = 0.0;
    for run in 0..runs {
        let (t, r, b) = measurements(rs, run);
        let p = est.track(&t, &r, &b)[k - 1];
        let d = [p[0] - e.centre[0], p[1] - e.centre[1]];
        nees += e.total.quad_inverse(d[0], d[1]).expect("positive definite");
        mean[0] += p[0];
        mean[1] += p[1];
    }
    let n = runs as f64;
    ([mean[0] / n, mean[1] / n], nees / n)
}

/// 99.9 % limits of the mean of `runs` χ²(2) values.
fn nees_limits(runs: u64) -> (f64, f64) {
    let dof = 2.0 * runs as f64;
    (chi2_quantile(0.0005, dof) / runs as f64, chi2_quantile(0.9995, dof) / runs as f64)
}

#[test]
fn jacobian_conversion_matches_finite_differences() {
    let (r, b) = (23_000.0, 640.0); // m, mrad
    let (var_r, var_b) = (400.0, 2.25);
    let p = linearised_cov(r, b, var_r, var_b);
    let h = [1e-3, 1e-6];
    let d_dr = {
        let (a, c) = (to_xy(r + h[0], b), to_xy(r - h[0], b));
        [(a[0] - c[0]) / (2.0 * h[0]), (a[1] - c[1]) / (2.0 * h[0])]
    };
    let d_db = {
        let (a, c) = (to_xy(r, b + h[1]), to_xy(r, b - h[1]));
        [(a[0] - c[0]) / (2.0 * h[1]), (a[1] - c[1]) / (2.0 * h[1])]
    };
    let want = Sym2 {
        p11: d_dr[0] * d_dr[0] * var_r + d_db[0] * d_db[0] * var_b,
        p12: d_dr[0] * d_dr[1] * var_r + d_db[0] * d_db[1] * var_b,
        p22: d_dr[1] * d_dr[1] * var_r + d_db[1] * d_db[1] * var_b,
    };
    for (a, w) in [(p.p11, want.p11), (p.p12, want.p12), (p.p22, want.p22)] {
        assert!((a - w).abs() <= 1e-6 * want.p11.max(want.p22), "{a} vs {w}");
    }
    // Area of the 1-sigma ellipse: π·σ_r·r·σ_β (the Jacobian's determinant is −r).
    let det = p.p11 * p.p22 - p.p12 * p.p12;
    assert!((det.sqrt() - r * var_r.sqrt() * var_b.sqrt() * 1e-3).abs() < 1e-6 * det.sqrt());
}

#[test]
fn ellipse_points_lie_on_the_k_sigma_contour() {
    let p = Sym2 { p11: 9.0, p12: -2.0, p22: 4.0 };
    for k in [1.0, 2.0] {
        let pts = ellipse([5.0, -3.0], &p, k, 64);
        assert_eq!(pts.first(), pts.last());
        for q in &pts {
            let d = p.quad_inverse(q[0] - 5.0, q[1] + 3.0).expect("pd");
            assert!((d - k * k).abs() < 1e-9, "{d}");
        }
    }
}

#[test]
fn a_crossing_target_keeps_a_continuous_azimuth() {
    // Due south of the radar, heading west: the azimuth crosses ±π.
    let rs = RadarScenario { x0_m: 3000.0, y0_m: -20_000.0, heading_deg: 270.0, ..RadarScenario::default() };
    rs.validate().expect("valid");
    let b: Vec<f64> = (0..rs.n_samples()).map(|i| rs.range_azimuth(rs.t_s(i)).1).collect();
    assert!(b.windows(2).all(|w| (w[1] - w[0]).abs() < 50.0), "no 2π jump");
    assert!(b.last().expect("samples").abs() > std::f64::consts::PI * 1e3, "past ±π");
}

#[test]
fn bad_geometry_is_named() {
    let through = RadarScenario { x0_m: 0.0, y0_m: 5000.0, heading_deg: 180.0, speed_mps: 200.0, ..Default::default() };
    assert_eq!(through.validate().map_err(|e| e.field), Err("heading_deg"));
    let fast = RadarScenario { rate_hz: 0.0, ..Default::default() };
    assert_eq!(fast.validate().map_err(|e| e.field), Err("rate_hz"));
    let noisy = RadarScenario { azimuth: Channel { sigma_n: -1.0, ..Channel::default() }, ..Default::default() };
    assert_eq!(noisy.validate().map_err(|e| e.field), Err("azimuth.sigma_n"));
}

/// At 20 km with milliradian azimuth errors the conversion is nearly linear over the error
/// spread: the Monte Carlo NEES against the linearised covariance is inside its 99.9 %
/// limits and the Monte Carlo mean sits on the ellipse centre.
#[test]
fn linearised_covariance_agrees_with_monte_carlo_where_linearisation_holds() {
    let rs = RadarScenario::default();
    rs.validate().expect("valid");
    let runs = 3000;
    for (kind, k) in [(EstimatorKind::Recursive, 59), (EstimatorKind::FixedSample, 30), (EstimatorKind::Consider, 45)] {
        let (mean, nees) = monte_carlo(&rs, kind, k, runs);
        let (lo, hi) = nees_limits(runs);
        assert!(lo < nees && nees < hi, "{kind:?}: mean NEES {nees} outside [{lo}, {hi}]");
        let e = ellipse_at(&rs, &PlanEstimator::new(&rs, kind), k);
        let se = (e.total.p11 / runs as f64).sqrt().max((e.total.p22 / runs as f64).sqrt());
        let off = ((mean[0] - e.centre[0]).powi(2) + (mean[1] - e.centre[1]).powi(2)).sqrt();
        assert!(off < 5.0 * se, "{kind:?}: mean {mean:?} is {off} m from the centre (se {se})");
    }
}

/// At 300 km with a 0.3 rad azimuth error the plots spread over a curved band: the
/// linearised ellipse no longer describes them. The mean estimate moves towards the radar
/// (E[cos δ] = exp(−σ²/2) < 1) by many standard errors and the NEES leaves its limits.
#[test]
fn linearisation_breaks_down_at_long_range_and_large_azimuth_error() {
    let rs = RadarScenario {
        x0_m: 0.0,
        y0_m: 300_000.0,
        heading_deg: 90.0,
        speed_mps: 300.0,
        azimuth: Channel { svme: SvmeModel::Constant, tn_s: 60.0, sigma_am: 300.0, sigma_n: 20.0 },
        ..RadarScenario::default()
    };
    rs.validate().expect("valid");
    let runs = 3000;
    let k = 59;
    let (mean, nees) = monte_carlo(&rs, EstimatorKind::Recursive, k, runs);
    let e = ellipse_at(&rs, &PlanEstimator::new(&rs, EstimatorKind::Recursive), k);
    let (lo, hi) = nees_limits(runs);
    let radial_shift =
        (e.centre[0] * e.centre[0] + e.centre[1] * e.centre[1]).sqrt() - (mean[0] * mean[0] + mean[1] * mean[1]).sqrt();
    let se = (e.total.p11.min(e.total.p22) / runs as f64).sqrt();
    assert!(radial_shift > 10.0 * se, "mean moved {radial_shift} m towards the radar (se {se})");
    assert!(!(lo < nees && nees < hi), "mean NEES {nees} should leave [{lo}, {hi}]");
}
