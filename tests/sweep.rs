//! Parameter sweeps and their contour lines, against single-scenario and independent values.

use nalgebra::DMatrix;
use svme_lab::analysis::contour::contour_lines;
use svme_lab::analysis::exact::{exact_curves, exact_end_point};
use svme_lab::analysis::information::{AugmentedGeometry, applies};
use svme_lab::analysis::sweep::{
    AxisScale, CELL_COST, Metric, SweepAxis, SweepError, SweepJob, SweepParam, SweepSpec, sweep,
};
use svme_lab::estimate::EstimatorKind;
use svme_lab::model::{Calibration, Scenario, SvmeModel};

fn axis(param: SweepParam, lo: f64, hi: f64, scale: AxisScale, n: usize) -> SweepAxis {
    SweepAxis { param, lo, hi, scale, n }
}

fn spec(base: Scenario, x: SweepAxis, y: SweepAxis, metric: Metric, estimator: EstimatorKind) -> SweepSpec {
    SweepSpec { base, x, y, metric, estimator, t_max_follows_tn: true }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn axis_values_span_the_range_evenly() {
    let lin = axis(SweepParam::Rate, 1.0, 3.0, AxisScale::Linear, 5).values();
    assert_eq!(lin, vec![1.0, 1.5, 2.0, 2.5, 3.0]);
    let log = axis(SweepParam::Tn, 10.0, 1000.0, AxisScale::Log, 3).values();
    assert!(close(log[1], 100.0, 1e-14) && log[0] == 10.0 && log[2] == 1000.0, "{log:?}");
    let parsed = SweepAxis::parse("tn:10..600:log:40").expect("valid");
    assert_eq!(parsed, axis(SweepParam::Tn, 10.0, 600.0, AxisScale::Log, 40));
    assert_eq!(SweepAxis::parse(&parsed.spec()).expect("round trip"), parsed);
}

#[test]
fn bad_axes_name_what_is_wrong() {
    for (text, needle) in [
        ("tn:10..600:log", "expected name:lo..hi"),
        ("speed:1..2:lin:3", "unknown parameter 'speed'"),
        ("tn:10-600:log:4", "range"),
        ("tn:a..600:log:4", "'a' is not a number"),
        ("tn:600..10:log:4", "lo must be below hi"),
        ("noise:0..1:log:4", "log axis needs lo > 0"),
        ("tn:1..2:cubic:4", "must be lin or log"),
        ("tn:1..2:lin:1", "between 2 and 1000"),
        ("tn:1..2:lin:x", "not a whole number"),
        ("tn:1..inf:lin:3", "finite"),
    ] {
        match SweepAxis::parse(text) {
            Err(e @ SweepError::Axis { .. }) => assert!(e.to_string().contains(needle), "{text}: {e}"),
            other => panic!("{text}: {other:?}"),
        }
    }
}

#[test]
fn a_grid_point_outside_the_scenario_ranges_is_named() {
    let s = spec(
        Scenario::default(),
        axis(SweepParam::Tn, 1e-4, 10.0, AxisScale::Log, 3),
        axis(SweepParam::Rate, 1.0, 10.0, AxisScale::Linear, 2),
        Metric::TotalRmsVel,
        EstimatorKind::Recursive,
    );
    match s.validate() {
        Err(SweepError::Cell { at, error }) => {
            assert_eq!(error.field, "tn_s");
            assert!(at.contains("tn = 0.0001"), "{at}");
        }
        other => panic!("{other:?}"),
    }
    let same = SweepSpec { y: axis(SweepParam::Tn, 10.0, 20.0, AxisScale::Linear, 2), ..s.clone() };
    assert!(matches!(same.validate(), Err(SweepError::Axis { .. })));
}

/// The sweep's cells equal the last points of the single-scenario exact curves, for
/// every metric and several estimators, and the x/y layout is row by row.
#[test]
fn sweep_values_equal_single_scenario_values() {
    let base = Scenario { sigma_n: 0.3, estimators: Default::default(), ..Scenario::default() };
    let mut base_cal = base.clone();
    base_cal.estimators.calibration = Some(Calibration { rate_hz: 0.2, sigma: 0.1 });
    base_cal.estimators.q = 1e-4;
    for (b, kind) in [
        (&base, EstimatorKind::FixedSample),
        (&base, EstimatorKind::MemoryLimited),
        (&base_cal, EstimatorKind::Augmented),
        (&base_cal, EstimatorKind::Consider),
    ] {
        for metric in Metric::ALL {
            let sp = spec(
                b.clone(),
                axis(SweepParam::Tn, 10.0, 200.0, AxisScale::Log, 4),
                axis(SweepParam::Rate, 0.5, 8.0, AxisScale::Log, 3),
                metric,
                kind,
            );
            let r = sweep(sp.clone()).expect("valid");
            assert_eq!(r.values.len(), 12);
            for (iy, &y) in r.ys.iter().enumerate() {
                for (ix, &x) in r.xs.iter().enumerate() {
                    let s = Scenario { tn_s: x, t_max_s: x, rate_hz: y, ..b.clone() };
                    let single = |k| *exact_curves(&s, k).points.last().expect("points");
                    let want = if metric.is_comparison() {
                        let (p, a) = (single(EstimatorKind::Kalman), single(EstimatorKind::Augmented));
                        let (p, a) = (p.total_psin(), a.total_psin());
                        if metric == Metric::AugmentedGainPos { (p.p11 / a.p11).sqrt() } else { (p.p22 / a.p22).sqrt() }
                    } else {
                        metric.of_point(&single(kind))
                    };
                    let got = r.get(ix, iy);
                    assert!(
                        got == want || (got.is_nan() && want.is_nan()),
                        "{metric:?} {kind:?} ({x}, {y}): {got} vs {want}"
                    );
                }
            }
        }
    }
}

/// Independent check of the fixed-sample metrics: a dense least-squares solve of the
/// sampled SVME shape and the inverse normal matrix for the noise.
#[test]
fn fixed_sample_metric_matches_a_direct_solve() {
    let base = Scenario { sigma_n: 0.5, sigma_am: 2.0, svme: SvmeModel::Linear, ..Scenario::default() };
    let sp = spec(
        base.clone(),
        axis(SweepParam::Tn, 5.0, 50.0, AxisScale::Linear, 3),
        axis(SweepParam::Noise, 0.1, 1.0, AxisScale::Log, 3),
        Metric::TotalRmsVel,
        EstimatorKind::FixedSample,
    );
    let r = sweep(sp).expect("valid");
    for (iy, &sigma_n) in r.ys.iter().enumerate() {
        for (ix, &tn) in r.xs.iter().enumerate() {
            let s = Scenario { tn_s: tn, t_max_s: tn, sigma_n, ..base.clone() };
            let t: Vec<f64> = (0..s.n_samples()).map(|i| s.t_s(i)).collect();
            let h = DMatrix::from_fn(t.len(), 2, |i, j| if j == 0 { 1.0 } else { t[i] });
            let shape = nalgebra::DVector::from_iterator(t.len(), t.iter().map(|&ti| s.svme.shape(ti, tn)));
            let theta = h.clone().svd(true, true).solve(&shape, 1e-14).expect("full rank");
            let inv = (h.transpose() * &h).try_inverse().expect("invertible");
            let want = (s.sigma_am.powi(2) * theta[1].powi(2) + sigma_n * sigma_n * inv[(1, 1)]).sqrt();
            assert!(close(r.get(ix, iy), want, 1e-9), "({tn}, {sigma_n}): {} vs {want}", r.get(ix, iy));
        }
    }
}

/// Known limits: a filter whose model is the truth reports an honest covariance (mean
/// NEES = 2 for two states); the plain filter ignores the SVME and is over-confident;
/// the optimal augmented filter is never worse than the plain one.
#[test]
fn nees_and_augmented_gain_known_limits() {
    let mut base = Scenario { sigma_n: 0.3, ..Scenario::default() };
    base.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.2 });
    let x = axis(SweepParam::Tn, 20.0, 300.0, AxisScale::Log, 4);
    let y = axis(SweepParam::SigmaAm, 0.1, 3.0, AxisScale::Log, 3);
    for kind in [EstimatorKind::Consider, EstimatorKind::Augmented] {
        let r = sweep(spec(base.clone(), x, y, Metric::MeanNees, kind)).expect("valid");
        assert!(r.values.iter().all(|&v| (v - 2.0).abs() < 1e-6), "{kind:?}: {:?}", r.values);
    }
    let plain = sweep(spec(base.clone(), x, y, Metric::MeanNees, EstimatorKind::Recursive)).expect("valid");
    assert!(plain.values.iter().all(|&v| v > 2.5), "{:?}", plain.values);
    for metric in [Metric::AugmentedGainVel, Metric::AugmentedGainPos] {
        let g = sweep(spec(base.clone(), x, y, metric, EstimatorKind::Recursive)).expect("valid");
        assert!(g.values.iter().all(|&v| v >= 1.0 - 1e-9), "{metric:?}: {:?}", g.values);
        // A larger SVME makes calibrating it worth more.
        for ix in 0..g.xs.len() {
            assert!(g.get(ix, 2) > g.get(ix, 0), "{metric:?} at Tn = {}", g.xs[ix]);
        }
    }
}

#[test]
fn serial_steps_and_parallel_runs_give_the_same_bits() {
    let sp = spec(
        Scenario { sigma_n: 0.2, ..Scenario::default() },
        axis(SweepParam::Tn, 10.0, 100.0, AxisScale::Log, 7),
        axis(SweepParam::Q, 1e-6, 1e-2, AxisScale::Log, 5),
        Metric::TotalRmsPos,
        EstimatorKind::Kalman,
    );
    let parallel = sweep(sp.clone()).expect("valid");
    let mut job = SweepJob::new(sp).expect("valid");
    let mut steps = 0;
    while !job.is_done() {
        job.step(8);
        steps += 1;
    }
    assert_eq!(steps, 5);
    assert_eq!(job.result().values, parallel.values);
}

#[test]
fn end_point_is_the_last_curve_point() {
    let mut s = Scenario { sigma_n: 0.4, svme: SvmeModel::GaussMarkov, ..Scenario::default() };
    s.estimators.calibration = Some(Calibration::default());
    for kind in EstimatorKind::ALL {
        let full = exact_curves(&s, kind);
        assert_eq!(exact_end_point(&s, kind).as_ref(), full.points.last(), "{kind:?}");
    }
    let two = Scenario { t_max_s: 0.1, ..Scenario::default() };
    for kind in EstimatorKind::ALL {
        assert_eq!(exact_end_point(&two, kind).as_ref(), exact_curves(&two, kind).points.last(), "{kind:?}");
    }
}

/// Contours of `x² + y²` are circles: every vertex lies on an edge of the grid, where
/// linear interpolation is off the true circle by at most h²/4 in value.
#[test]
fn contour_of_a_paraboloid_is_a_closed_circle() {
    let n = 41;
    let g: Vec<f64> = (0..n).map(|i| -2.0 + 4.0 * i as f64 / (n - 1) as f64).collect();
    let values: Vec<f64> = g.iter().flat_map(|&y| g.iter().map(move |&x| x * x + y * y)).collect();
    let h = g[1] - g[0];
    let lines = contour_lines(&g, &g, &values, 1.0);
    assert_eq!(lines.len(), 1, "one closed line");
    let line = &lines[0];
    assert_eq!(line.first(), line.last(), "closed");
    assert!(line.len() > 40);
    for p in line {
        assert!((p[0] * p[0] + p[1] * p[1] - 1.0).abs() <= h * h / 4.0 + 1e-12, "{p:?}");
    }
    // A level below the grid's range has no line; a level cut by the border gives open arcs.
    assert!(contour_lines(&g, &g, &values, -1.0).is_empty());
    let arcs = contour_lines(&g, &g, &values, 6.0);
    assert_eq!(arcs.len(), 4);
    assert!(arcs.iter().all(|a| a.first() != a.last()));
}

/// A contour of a sweep passes through points where the metric, computed for that single
/// scenario, equals the level (to the grid's interpolation error).
#[test]
fn sweep_contour_passes_through_level_points() {
    let base = Scenario { sigma_n: 0.3, ..Scenario::default() };
    let x = axis(SweepParam::Tn, 20.0, 400.0, AxisScale::Log, 30);
    let y = axis(SweepParam::Rate, 0.5, 20.0, AxisScale::Log, 30);
    let sp = spec(base.clone(), x, y, Metric::TotalRmsVel, EstimatorKind::Recursive);
    let r = sweep(sp.clone()).expect("valid");
    let (lo, hi) = r.finite_range().expect("values");
    let level = (lo * hi).sqrt();
    let cx: Vec<f64> = r.xs.iter().map(|&v| x.coord(v)).collect();
    let cy: Vec<f64> = r.ys.iter().map(|&v| y.coord(v)).collect();
    let lines = contour_lines(&cx, &cy, &r.values, level);
    let vertices: Vec<[f64; 2]> = lines.iter().flatten().copied().collect();
    assert!(vertices.len() > 10, "{} vertices", vertices.len());
    for p in vertices.iter().step_by(3) {
        let (tn, rate) = (x.value_at(p[0]), y.value_at(p[1]));
        let s = Scenario { tn_s: tn, t_max_s: tn, rate_hz: rate, ..base.clone() };
        let v = Metric::TotalRmsVel.of_point(&exact_end_point(&s, EstimatorKind::Recursive).expect("point"));
        assert!(close(v, level, 0.03), "at Tn {tn}, rate {rate}: {v} vs level {level}");
    }
}

/// Sweeps along a `σ_n` or `σ_am` axis reuse one end point per value of the other axis
/// (scaled; see `SweepJob`). Every cell must still equal the single-scenario exact
/// curve's last point, within rounding, for every metric and estimator, on either axis,
/// with `σ_n = 0` and `σ_am = 0` on the axes, and stepped cell by cell as in the browser.
#[test]
fn scaled_axes_give_the_single_scenario_values() {
    let mut base = Scenario { sigma_n: 0.3, sigma_am: 1.5, svme: SvmeModel::Sine, ..Scenario::default() };
    base.estimators.n_max = 30;
    let mut base_q = base.clone();
    base_q.estimators.q = 1e-3;
    let mut base_gm = Scenario { svme: SvmeModel::GaussMarkov, rate_hz: 4.0, ..base.clone() };
    base_gm.estimators.calibration = Some(Calibration { rate_hz: 0.2, sigma: 0.1 });
    let noise = axis(SweepParam::Noise, 0.0, 2.0, AxisScale::Linear, 3);
    let amp = axis(SweepParam::SigmaAm, 0.0, 3.0, AxisScale::Linear, 3);
    let tn = axis(SweepParam::Tn, 10.0, 200.0, AxisScale::Log, 3);
    let rate = axis(SweepParam::Rate, 0.5, 8.0, AxisScale::Log, 2);
    let mut checked = 0;
    for b in [&base, &base_q, &base_gm] {
        for (x, y) in [(tn, noise), (noise, tn), (amp, rate), (rate, amp), (amp, noise), (noise, amp)] {
            for kind in EstimatorKind::ALL {
                for metric in Metric::ALL {
                    let sp = spec(b.clone(), x, y, metric, kind);
                    let r = sweep(sp.clone()).expect("valid");
                    let mut stepped = SweepJob::new(sp.clone()).expect("valid");
                    while !stepped.is_done() {
                        stepped.step(2);
                    }
                    assert_eq!(stepped.result().values.len(), r.values.len());
                    for (iy, &yv) in r.ys.iter().enumerate() {
                        for (ix, &xv) in r.xs.iter().enumerate() {
                            let s = sp.scenario_at(xv, yv);
                            let want = if s.validate().is_err() {
                                f64::NAN
                            } else if metric.is_comparison() {
                                let end = |k| *exact_curves(&s, k).points.last().expect("points");
                                let (p, a) = (
                                    end(EstimatorKind::Kalman).total_psin(),
                                    end(EstimatorKind::Augmented).total_psin(),
                                );
                                let (num, den) =
                                    if metric == Metric::AugmentedGainPos { (p.p11, a.p11) } else { (p.p22, a.p22) };
                                if den > 0.0 { (num / den).sqrt() } else { f64::NAN }
                            } else {
                                metric.of_point(exact_curves(&s, kind).points.last().expect("points"))
                            };
                            // The augmented filter's cells along σ_n or σ_am come from its
                            // information form (checked against a direct solve in
                            // `analysis::information`): within rounding of its recursion.
                            let by_form = kind == EstimatorKind::Augmented || metric.is_comparison();
                            let tol = if by_form && applies(&s) { 1e-10 } else { 1e-12 };
                            for got in [r.get(ix, iy), stepped.result().get(ix, iy)] {
                                assert!(
                                    (got.is_nan() && want.is_nan())
                                        || close(got, want, tol)
                                        || (got - want).abs() < 1e-300,
                                    "{metric:?} {kind:?} {:?}×{:?} ({xv}, {yv}): {got} vs {want}",
                                    x.param,
                                    y.param
                                );
                            }
                            checked += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(checked > 3000, "{checked}");
}

/// The augmented filter's cells along a σ_n or σ_am axis are its information form at each
/// cell's own scenario, bit for bit (the line's shared geometry does not depend on
/// either); where the form does not apply (q > 0 on the other axis) a cell is the
/// recursion's end point, as before.
#[test]
fn augmented_cells_along_the_variances_are_each_cells_information_form() {
    let base = Scenario { sigma_n: 0.3, sigma_am: 1.5, svme: SvmeModel::Sine, ..Scenario::default() };
    let noise = axis(SweepParam::Noise, 0.0, 2.0, AxisScale::Linear, 4);
    let amp = axis(SweepParam::SigmaAm, 0.0, 3.0, AxisScale::Linear, 3);
    let tn = axis(SweepParam::Tn, 10.0, 200.0, AxisScale::Log, 3);
    let q = axis(SweepParam::Q, 0.0, 1e-3, AxisScale::Linear, 2);
    // σ_n so small that the line's reference σ_am = 1 is out of range (σ_am/σ_n ≤ 1e12),
    // while the cells' σ_am are not: the geometry comes from a valid cell.
    let quiet = Scenario { sigma_n: 1e-13, ..base.clone() };
    let small_amp = axis(SweepParam::SigmaAm, 1e-3, 1e-2, AxisScale::Log, 3);
    let mut via_form = 0;
    let mut via_recursion = 0;
    let cases = [(tn, noise), (noise, tn), (amp, tn), (noise, amp), (q, noise), (amp, q)].map(|c| (&base, c));
    for (b, (x, y)) in cases.into_iter().chain([(&quiet, (small_amp, tn)), (&quiet, (tn, small_amp))]) {
        let metrics = [Metric::TotalRmsVel, Metric::SvmeRmsPos, Metric::NoiseRmsVel, Metric::MeanNees];
        for metric in metrics.into_iter().chain([Metric::AugmentedGainVel, Metric::AugmentedGainPos]) {
            let sp = spec(b.clone(), x, y, metric, EstimatorKind::Augmented);
            let r = sweep(sp.clone()).expect("valid");
            for (iy, &yv) in r.ys.iter().enumerate() {
                for (ix, &xv) in r.xs.iter().enumerate() {
                    let s = sp.scenario_at(xv, yv);
                    let end = |k| exact_end_point(&s, k).expect("a point");
                    let aug = match AugmentedGeometry::of(&s) {
                        Some(g) => {
                            via_form += 1;
                            g.end_point(&s)
                        }
                        None => {
                            via_recursion += 1;
                            end(EstimatorKind::Augmented)
                        }
                    };
                    // A comparison's plain Kalman filter is scaled from its line's
                    // reference (within rounding of computing it), not recomputed.
                    let (want, tol) = if metric.is_comparison() {
                        (metric.of_comparison(&end(EstimatorKind::Kalman), &aug), 1e-12)
                    } else {
                        (metric.of_point(&aug), 0.0)
                    };
                    let got = r.get(ix, iy);
                    assert!(
                        got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()) || close(got, want, tol),
                        "{metric:?} {:?}×{:?} ({xv}, {yv}): {got} vs {want}",
                        x.param,
                        y.param
                    );
                }
            }
        }
    }
    assert!(via_form > 100 && via_recursion > 10, "{via_form} {via_recursion}");
}

/// A sweep's cost counts what its job computes: a line reused across a σ axis (a scaled
/// end point, the bias-augmented filter's geometry) once, every other cell on its own.
#[test]
fn the_cost_counts_a_reused_line_once() {
    let tn = axis(SweepParam::Tn, 10.0, 600.0, AxisScale::Log, 7);
    let noise = axis(SweepParam::Noise, 0.01, 10.0, AxisScale::Log, 5);
    let base = Scenario { rate_hz: 10.0, ..Scenario::default() };
    let samples = |sp: &SweepSpec, x: f64, y: f64| {
        let s = sp.scenario_at(x, y);
        s.t_max_s * s.rate_hz
    };
    let (xs, ys) = (tn.values(), noise.values());
    let cells = (xs.len() * ys.len()) as f64;
    // Every cell on its own: the sum of the cells' samples (times the filters compared).
    let each = |sp: &SweepSpec, filters: f64| -> f64 {
        ys.iter().flat_map(|&y| xs.iter().map(move |&x| (x, y))).map(|(x, y)| filters * samples(sp, x, y)).sum::<f64>()
            + cells * CELL_COST
    };
    // One computation per line along σ_n (a line per Tn value).
    let lines = |sp: &SweepSpec, filters: f64| -> f64 {
        xs.iter().map(|&x| filters * samples(sp, x, ys[0])).sum::<f64>() + cells * CELL_COST
    };
    let of = |b: &Scenario, metric, kind| spec(b.clone(), tn, noise, metric, kind);
    for (kind, reused) in [
        (EstimatorKind::Recursive, true),
        (EstimatorKind::FixedSample, true),
        (EstimatorKind::Augmented, true),
        (EstimatorKind::Consider, false),
    ] {
        let sp = of(&base, Metric::TotalRmsVel, kind);
        let want = if reused { lines(&sp, 1.0) } else { each(&sp, 1.0) };
        assert!(close(sp.cost(), want, 1e-12), "{kind:?}: {} against {want}", sp.cost());
    }
    // The comparison takes both filters by line; with q > 0 neither form applies.
    let cmp = of(&base, Metric::AugmentedGainVel, EstimatorKind::Recursive);
    assert!(close(cmp.cost(), lines(&cmp, 2.0), 1e-12), "{}", cmp.cost());
    let mut noisy = base.clone();
    noisy.estimators.q = 0.01;
    let aug = of(&noisy, Metric::TotalRmsVel, EstimatorKind::Augmented);
    assert!(close(aug.cost(), each(&aug, 1.0), 1e-12), "{}", aug.cost());
    let cmp = of(&noisy, Metric::AugmentedGainVel, EstimatorKind::Recursive);
    assert!(close(cmp.cost(), each(&cmp, 2.0), 1e-12), "{}", cmp.cost());
    // The same axis twice is no σ line: every cell on its own.
    let same = SweepSpec {
        y: axis(SweepParam::Tn, 20.0, 40.0, AxisScale::Linear, 5),
        ..of(&base, Metric::TotalRmsVel, EstimatorKind::Recursive)
    };
    let direct: f64 =
        same.y.values().iter().flat_map(|&y| xs.iter().map(move |&x| (x, y))).map(|(x, y)| samples(&same, x, y)).sum();
    assert!(close(same.cost(), direct + cells * CELL_COST, 1e-12));
}

/// Cells computed by lines along a σ_n, σ_am or q axis, several end points at a time
/// (`exact_end_points`), are each cell's own end point, bit for bit: in either
/// orientation, with σ_n = 0 or σ_am = 0 in some cells, q > 0 in some lanes only,
/// whether run in parallel, serially or stepped.
#[test]
fn cells_computed_along_a_variance_axis_are_each_cells_own() {
    let mut base = Scenario { sigma_n: 0.3, sigma_am: 1.5, rate_hz: 4.0, ..Scenario::default() };
    base.estimators.q = 1e-3; // so that the bias-augmented filter has no information form
    let noise = axis(SweepParam::Noise, 0.0, 2.0, AxisScale::Linear, 7);
    let amp = axis(SweepParam::SigmaAm, 0.0, 30.0, AxisScale::Linear, 6);
    let q = axis(SweepParam::Q, 0.0, 1e-2, AxisScale::Linear, 5);
    let tn = axis(SweepParam::Tn, 10.0, 200.0, AxisScale::Log, 3);
    let rate = axis(SweepParam::Rate, 0.5, 8.0, AxisScale::Log, 2);
    let bases = [
        base.clone(),
        Scenario { svme: SvmeModel::Linear, ..base.clone() },
        Scenario { svme: SvmeModel::GaussMarkov, ..base.clone() },
    ];
    let mut checked = 0;
    for b in &bases {
        for (x, y) in [(tn, noise), (noise, rate), (amp, noise), (rate, amp), (tn, q), (q, amp)] {
            for kind in [EstimatorKind::Consider, EstimatorKind::Augmented, EstimatorKind::Kalman] {
                for metric in [Metric::TotalRmsVel, Metric::SvmeRmsPos, Metric::MeanNees] {
                    let sp = spec(b.clone(), x, y, metric, kind);
                    let mut serial = SweepJob::new(sp.clone()).expect("valid");
                    serial.run_all(false, |_| true);
                    // Steps of 1, 4 and 7 cells: a lane group spans steps, and lines.
                    let mut stepped = SweepJob::new(sp.clone()).expect("valid");
                    for k in 0.. {
                        if stepped.is_done() {
                            break;
                        }
                        let (before, m) = (stepped.cells_done(), 1 + (k % 3) * 3);
                        stepped.step(m);
                        let done = stepped.cells_done();
                        assert!(done > before && done <= (before + m).min(stepped.cells()), "{before} + {m} → {done}");
                        // Cells computed ahead of their turn are not shown before it.
                        assert!(stepped.result().values[stepped.cells_done()..].iter().all(|v| v.is_nan()));
                    }
                    let runs = [sweep(sp.clone()).expect("valid"), serial.result(), stepped.result()];
                    for (iy, &yv) in runs[0].ys.iter().enumerate() {
                        for (ix, &xv) in runs[0].xs.iter().enumerate() {
                            let s = sp.scenario_at(xv, yv);
                            let want = match s.validate() {
                                Ok(()) => exact_end_point(&s, kind).map_or(f64::NAN, |p| metric.of_point(&p)),
                                Err(_) => f64::NAN,
                            };
                            // Where the bias-augmented filter has its information form
                            // (q = 0), its cells come from there (checked against the
                            // recursion in `augmented_cells_along_the_variances_…`).
                            if kind == EstimatorKind::Augmented && applies(&s) {
                                continue;
                            }
                            for r in &runs {
                                let got = r.get(ix, iy);
                                assert!(
                                    got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                                    "{kind:?} {metric:?} at ({xv}, {yv}): {got} against {want}"
                                );
                            }
                            checked += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(checked > 1500, "{checked}");
}
