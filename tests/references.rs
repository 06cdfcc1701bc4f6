//! The exact curves against high-precision references: `tests/reference/curves.csv`, written
//! by `tests/reference/make_references.py` (an independent mpmath implementation, 90 digits:
//! explicit estimator weights, a diffuse prior instead of the two-point start, checked there
//! against batch least squares).

use svme_lab::analysis::exact::{CurvePoint, exact_curves, exact_curves_with};
use svme_lab::estimate::filter::{CovarianceForm, FilterDesign, Sym2};
use svme_lab::{EstimatorKind, Scenario, SvmeModel};

struct Ref {
    case: String,
    kind: EstimatorKind,
    s: Scenario,
    k: usize,
    t: f64,
    en: f64,
    v: f64,
    noise: Sym2,
    reported: Sym2,
}

fn references() -> Vec<Ref> {
    let text = include_str!("reference/curves.csv");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let mut out = Vec::new();
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        let num = |name: &str| f[col(name)].parse::<f64>().expect(name);
        let mut s = Scenario {
            svme: SvmeModel::from_name(f[col("model")]).expect("model"),
            tn_s: num("tn_s"),
            rate_hz: num("rate_hz"),
            sigma_am: num("sigma_am"),
            sigma_n: num("sigma_n"),
            t_max_s: num("t_max_s"),
            ..Scenario::default()
        };
        s.estimators.q = num("q");
        s.estimators.n_max = num("n_max") as usize;
        out.push(Ref {
            case: f[col("case")].to_owned(),
            kind: EstimatorKind::from_name(f[col("estimator")]).expect("estimator"),
            s,
            k: num("k") as usize,
            t: num("t"),
            en: num("en"),
            v: num("v"),
            noise: Sym2 { p11: num("noise_11"), p12: num("noise_12"), p22: num("noise_22") },
            reported: Sym2 { p11: num("reported_11"), p12: num("reported_12"), p22: num("reported_22") },
        });
    }
    out
}

fn cov_err(got: &Sym2, want: &Sym2) -> f64 {
    let scale = (want.p11 * want.p22).sqrt();
    ((got.p11 - want.p11).abs() / want.p11)
        .max((got.p22 - want.p22).abs() / want.p22)
        .max((got.p12 - want.p12).abs() / scale)
}

/// The largest relative error of a point: the SVME response against the total RMS, the
/// covariances entry by entry against their diagonal.
fn point_err(r: &Ref, p: &CurvePoint) -> f64 {
    assert!((p.t_s - r.t).abs() <= 1e-12 * r.t, "{} {:?} k={}: t {} vs {}", r.case, r.kind, r.k, p.t_s, r.t);
    let var = r.s.sigma_am * r.s.sigma_am;
    let t11 = var * r.en * r.en + r.noise.p11;
    let t22 = var * r.v * r.v + r.noise.p22;
    let e = ((p.en - r.en) * r.s.sigma_am).abs() / t11.sqrt();
    let v = ((p.v - r.v) * r.s.sigma_am).abs() / t22.sqrt();
    e.max(v).max(cov_err(&p.noise_psin, &r.noise)).max(cov_err(&p.reported_psin, &r.reported))
}

/// Worst error per (case, estimator) of the curves computed by `curves`.
fn worst(curves: impl Fn(&Scenario, EstimatorKind) -> Vec<CurvePoint>) -> Vec<(String, EstimatorKind, f64)> {
    let refs = references();
    let mut out: Vec<(String, EstimatorKind, f64)> = Vec::new();
    let mut cache: Option<(String, EstimatorKind, Vec<CurvePoint>)> = None;
    for r in &refs {
        if cache.as_ref().is_none_or(|(c, k, _)| *c != r.case || *k != r.kind) {
            cache = Some((r.case.clone(), r.kind, curves(&r.s, r.kind)));
            out.push((r.case.clone(), r.kind, 0.0));
        }
        let (_, _, pts) = cache.as_ref().expect("cached");
        let err = point_err(r, &pts[r.k - 1]);
        let last = out.last_mut().expect("row");
        last.2 = last.2.max(err);
    }
    out
}

/// Accuracy of the square-root forms at large σ_am/σ_n. Regression bounds: the measured
/// errors (5.5e-10, 5.5e-8, 6.6e-6, 2.9e-8; the linear SVME, which the augmented filter
/// cannot tell from the line, 2.9e-3 in its noise part) times about 10. The plain form
/// loses these settings entirely (errors 1e-4 at 1e6, 6e2 at 1e9, 2e8 at 1e12).
fn square_root_bound(case: &str) -> f64 {
    match case {
        "ratio1e3" => 1e-8,
        "ratio1e6" => 1e-6,
        "ratio1e9" => 1e-4,
        "ratio1e12" => 1e-6,
        "ratio1e6_linear" => 3e-2,
        _ => 1e-9,
    }
}

#[test]
fn square_root_curves_match_the_references() {
    for (case, kind, err) in worst(|s, k| exact_curves(s, k).points) {
        println!("square root  {case:16} {kind:?}: {err:.2e}");
        assert!(err <= square_root_bound(&case), "{case} {kind:?}: relative error {err:e}");
    }
}

#[test]
fn plain_form_matches_the_references_where_well_conditioned() {
    let plain = |s: &Scenario, k: EstimatorKind| {
        let d = FilterDesign::with_form(s, k, CovarianceForm::Plain);
        exact_curves_with(s, k, d.as_ref()).points
    };
    for (case, kind, err) in worst(plain) {
        println!("plain        {case:16} {kind:?}: {err:.2e}");
        if matches!(case.as_str(), "app" | "linear_q") {
            assert!(err <= 1e-9, "{case} {kind:?}: relative error {err:e}");
        }
    }
}

#[test]
fn the_monitor_flags_the_reference_case_that_rounding_decides() {
    // The linear SVME at σ_am/σ_n = 2e6: the square-root curves' noise part is off by 2.9e-3.
    let r = references().into_iter().find(|r| r.case == "ratio1e6_linear").expect("case");
    let c = svme_lab::analysis::conditioning::conditioning(&r.s, EstimatorKind::Augmented);
    assert!(!c.summary.is_reliable(), "{:?}", c.summary);
}
