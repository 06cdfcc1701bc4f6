//! The error budget: several error sources at once (issue 16). Every expected value is
//! computed here independently (the single-source filters, a direct sum, quadrature over
//! the phase, a Monte Carlo), never read back from the code under test's own output.

use svme_lab::analysis::exact::{CurveStream, exact_curves};
use svme_lab::analysis::sources::SourcesStream;
use svme_lab::estimate::EstimatorKind;
use svme_lab::estimate::filter::Sym2;
use svme_lab::model::{Calibration, Scenario, SourceModel, SvmeModel};

fn close(a: f64, b: f64, rel: f64, scale: f64) -> bool {
    (a - b).abs() <= rel * scale.abs().max(a.abs()).max(b.abs()) + 1e-300
}

/// Entry by entry within `rel` of a scale `[s11, s22]` (an envelope of the curve: entries
/// cross zero, where a change relative to the entry itself means nothing).
fn sym_close_to(a: &Sym2, b: &Sym2, rel: f64, scale: [f64; 2]) -> bool {
    let s12 = (scale[0] * scale[1]).sqrt();
    close(a.p11, b.p11, rel, scale[0]) && close(a.p22, b.p22, rel, scale[1]) && close(a.p12, b.p12, rel, s12)
}

fn envelope<'a>(points: impl IntoIterator<Item = &'a Sym2>) -> [f64; 2] {
    points.into_iter().fold([0.0, 0.0], |e, p| [e[0].max(p.p11.abs()), e[1].max(p.p22.abs())])
}

fn base(svme: SvmeModel) -> Scenario {
    Scenario { svme, sigma_n: 0.4, tn_s: 30.0, t_max_s: 30.0, rate_hz: 4.0, ..Scenario::default() }
}

/// The multi-source filters and propagation, given one classic source, agree with the
/// single-source code (an independent implementation: 3-state UD filter, its own propagation).
#[test]
fn general_path_with_one_source_matches_the_single_source_code() {
    for svme in SvmeModel::ALL {
        for (q, cal) in [(0.0, None), (1e-3, Some(Calibration { rate_hz: 0.5, sigma: 0.1 }))] {
            let mut s = base(svme);
            s.estimators.q = q;
            s.estimators.calibration = cal;
            for kind in EstimatorKind::ALL {
                let old: Vec<_> = CurveStream::new(&s, kind).map(|p| p.point).collect();
                let new: Vec<_> = SourcesStream::general(&s, kind).collect();
                assert_eq!(old.len(), new.len());
                // Against the total's envelope: an unobservable direction (a constant SVME in
                // the augmented filter) leaves an SVME part of rounding size.
                let totals: Vec<Sym2> = old.iter().map(|p| p.total_psin()).collect();
                let (es, en, er) =
                    (envelope(&totals), envelope(&totals), envelope(old.iter().map(|p| &p.reported_psin)));
                for (o, n) in old.iter().zip(&new) {
                    assert_eq!(o.t_s, n.t_s);
                    let svme_part = n.sources[0];
                    let what = format!("{svme:?} {kind:?} q={q} t={}", o.t_s);
                    assert!(
                        sym_close_to(&o.svme_psin, &svme_part, 1e-9, es),
                        "{what}: {:?} vs {svme_part:?}",
                        o.svme_psin
                    );
                    assert!(sym_close_to(&o.noise_psin, &n.noise, 1e-9, en), "{what}: noise");
                    assert!(sym_close_to(&o.reported_psin, &n.reported, 1e-9, er), "{what}: reported");
                }
            }
        }
    }
}

use svme_lab::analysis::budget::{RowKind, budget};
use svme_lab::analysis::exact::exact_end_point;
use svme_lab::analysis::monte_carlo::{McJob, monte_carlo};
use svme_lab::estimate::filter::FilterDesign;
use svme_lab::estimate::fixed_sample;
use svme_lab::model::Source as Src;
use svme_lab::study::Study;

/// Four sources of the four classic models, with noise.
fn four(sigma_n: f64) -> Scenario {
    let mut s = Scenario { sigma_n, rate_hz: 2.0, tn_s: 60.0, t_max_s: 60.0, ..Scenario::default() };
    s.set_sources(vec![
        Src::new("align", SourceModel::Constant, 60.0, 2.0),
        Src::new("drift", SourceModel::Linear, 60.0, 1.0),
        Src::new("scan", SourceModel::Sine, 20.0, 0.5),
        Src::new("tropo", SourceModel::GaussMarkov, 30.0, 0.7),
    ]);
    s
}

/// The scenario of one source alone, in the single-source fields (the code path of before lists).
fn alone(s: &Scenario, src: &Src) -> Scenario {
    let (svme, _) = src.model.to_svme();
    Scenario {
        svme,
        tn_s: src.tn_s,
        sigma_am: src.sigma_am,
        extra_sources: Vec::new(),
        source_name: "svme".into(),
        random_phase: false,
        modelled: true,
        ..s.clone()
    }
}

/// For the filters whose gains do not depend on the sources, each source's covariance is that
/// of the single-source scenario of that source alone (computed by the single-source code),
/// and the total is their sum plus the noise, entry by entry.
#[test]
fn total_is_the_sum_of_the_sources_and_the_noise() {
    let s = four(0.3);
    let list = s.sources();
    for kind in
        [EstimatorKind::FixedSample, EstimatorKind::Recursive, EstimatorKind::MemoryLimited, EstimatorKind::Kalman]
    {
        let multi = exact_curves(&s, kind).points;
        let singles: Vec<Vec<_>> = list.iter().map(|src| exact_curves(&alone(&s, src), kind).points).collect();
        let per_source: Vec<_> = SourcesStream::new(&s, kind).collect();
        let env = envelope(multi.iter().map(|p| p.total_psin()).collect::<Vec<_>>().iter());
        for (j, p) in multi.iter().enumerate() {
            let mut sum = singles[0][j].noise_psin;
            for (i, single) in singles.iter().enumerate() {
                sum = sum.plus(&single[j].svme_psin);
                assert!(
                    sym_close_to(&per_source[j].sources[i], &single[j].svme_psin, 1e-9, env),
                    "{kind:?} source {i} t={}",
                    p.t_s
                );
            }
            assert!(
                sym_close_to(&p.total_psin(), &sum, 1e-9, env),
                "{kind:?} t={}: {:?} vs {sum:?}",
                p.t_s,
                p.total_psin()
            );
        }
    }
}

#[test]
fn shares_add_up_to_one_for_every_estimator() {
    let s = four(0.3);
    let b = budget(&s, &EstimatorKind::ALL, None).expect("valid");
    for kind in EstimatorKind::ALL {
        let rows: Vec<_> = b.rows.iter().filter(|r| r.estimator == kind).collect();
        assert_eq!(rows.len(), 6);
        let parts = rows.iter().filter(|r| r.kind != RowKind::Total);
        let (sp, sv) = parts.fold((0.0, 0.0), |(a, b), r| (a + r.pos_share, b + r.vel_share));
        assert!((sp - 1.0).abs() < 1e-12 && (sv - 1.0).abs() < 1e-12, "{kind:?}: {sp} {sv}");
        let total = rows.iter().find(|r| r.kind == RowKind::Total).expect("total");
        let sum_var: f64 = rows.iter().filter(|r| r.kind != RowKind::Total).map(|r| r.pos_rms * r.pos_rms).sum();
        assert!(close(sum_var, total.pos_rms * total.pos_rms, 1e-12, sum_var), "{kind:?}");
    }
}

/// "Without" is the scenario built without the source, computed on its own.
#[test]
fn removing_a_source_equals_the_scenario_without_it() {
    let s = four(0.3);
    let list = s.sources();
    let b = budget(&s, &EstimatorKind::ALL, None).expect("valid");
    for kind in EstimatorKind::ALL {
        for (j, _) in list.iter().enumerate() {
            let mut rest = list.clone();
            rest.remove(j);
            let mut s2 = Scenario { extra_sources: Vec::new(), ..s.clone() };
            s2.set_sources(rest);
            let want = exact_end_point(&s2, kind).expect("point").total_psin();
            let row = b.rows.iter().find(|r| r.estimator == kind && r.kind == RowKind::Source(j)).expect("row");
            assert!(close(row.pos_rms_without, want.p11.sqrt(), 1e-12, want.p11.sqrt()), "{kind:?} {j}");
            assert!(close(row.vel_rms_without, want.p22.sqrt(), 1e-12, want.p22.sqrt()), "{kind:?} {j}");
        }
    }
}

/// A one-source list is today's scenario: the same struct, the same curves, the same Monte
/// Carlo streams and statistics, bit for bit.
#[test]
fn a_one_source_list_is_todays_scenario_bit_for_bit() {
    for svme in SvmeModel::ALL {
        let old = Scenario { svme, sigma_n: 0.3, tn_s: 40.0, sigma_am: 1.5, ..Scenario::default() };
        let mut new = Scenario { sigma_n: 0.3, ..Scenario::default() };
        new.set_sources(vec![Src::new("svme", SourceModel::from_svme(svme), 40.0, 1.5)]);
        assert_eq!(old, new);
        // A name of its own changes no number.
        let mut named = new.clone();
        named.source_name = "thermal drift".into();
        for kind in EstimatorKind::ALL {
            let (a, b) = (exact_curves(&old, kind).points, exact_curves(&named, kind).points);
            assert!(a.iter().zip(&b).all(|(x, y)| x == y) && a.len() == b.len(), "{svme:?} {kind:?}");
            let ma = McJob::new(&old, kind, 70, 25).map(|mut j| {
                j.step(usize::MAX);
                j.result().points
            });
            let mb = McJob::new(&named, kind, 70, 25).map(|mut j| {
                j.step(usize::MAX);
                j.result().points
            });
            assert_eq!(ma.expect("mc"), mb.expect("mc"), "{svme:?} {kind:?}");
            // The budget of one source: its covariance is the curves' SVME part, bit for bit.
            let bud = budget(&named, &[kind], None).expect("valid");
            let last = a.last().expect("point");
            assert_eq!(bud.rows[0].cov, last.svme_psin);
            assert_eq!(bud.rows[0].name, "thermal drift");
        }
    }
}

/// The response of an estimator to a known error stream, by running it on the data
/// (not by the error propagation under test): estimate − truth at every sample.
fn response(s: &Scenario, kind: EstimatorKind, err: impl Fn(f64) -> f64) -> Vec<[f64; 2]> {
    let n = s.n_samples();
    let t: Vec<f64> = (0..n).map(|i| s.t_s(i)).collect();
    let z: Vec<f64> = t.iter().map(|&t| s.u0 + s.u_dot * t + err(t)).collect();
    let est = match FilterDesign::new(s, kind) {
        Some(d) => d.run(&z, &[]),
        None => fixed_sample::run(&t, &z),
    };
    est.iter().enumerate().map(|(j, e)| [e[0] - (s.u0 + s.u_dot * t[j + 1]), e[1] - s.u_dot]).collect()
}

/// The random-phase sine's covariance is the average over the phase of the covariance
/// of a sine of that phase: quadrature over φ (the trapezoid rule on a period, exact for
/// the trigonometric polynomial of degree 2 that `e(φ)·e(φ)ᵀ` is), each response computed by
/// running the filter on the data.
#[test]
fn random_phase_sine_is_the_average_over_phases() {
    let (tn, sigma) = (25.0, 1.3);
    let mut s = Scenario { sigma_n: 0.0, rate_hz: 2.0, t_max_s: 40.0, u0: 100.0, u_dot: 3.0, ..Scenario::default() };
    s.set_sources(vec![Src::new("multipath", SourceModel::SinePhase, tn, sigma)]);
    assert!(!s.is_single_source());
    const K: usize = 16;
    for kind in EstimatorKind::ALL {
        let got: Vec<_> = SourcesStream::new(&s, kind).collect();
        let mut avg = vec![Sym2::default(); got.len()];
        for k in 0..K {
            let phi = std::f64::consts::TAU * k as f64 / K as f64;
            let e = response(&s, kind, |t| libm::sin(std::f64::consts::TAU * t / tn + phi));
            for (a, r) in avg.iter_mut().zip(&e) {
                *a = a.plus(&Sym2::outer(r[0], r[1]).scaled(sigma * sigma / K as f64));
            }
        }
        let env = envelope(&avg);
        for (g, a) in got.iter().zip(&avg) {
            assert!(sym_close_to(&g.sources[0], a, 1e-8, env), "{kind:?} t={}: {:?} vs {a:?}", g.t_s, g.sources[0]);
        }
    }
}

/// The Monte Carlo of a random-phase sine among other sources agrees with the exact curves.
#[test]
fn monte_carlo_of_several_sources_falls_inside_its_confidence_limits() {
    let mut s = four(0.3);
    let mut list = s.sources();
    list.push(Src::new("multipath", SourceModel::SinePhase, 15.0, 0.8));
    s.set_sources(list);
    for kind in [EstimatorKind::FixedSample, EstimatorKind::Kalman, EstimatorKind::Augmented, EstimatorKind::Consider] {
        let r = monte_carlo(&s, kind, 4000, 30).expect("valid");
        let mut outside = 0;
        for p in &r.points {
            outside += usize::from(!(p.rms_pos_lo <= p.exact_rms_pos && p.exact_rms_pos <= p.rms_pos_hi));
            outside += usize::from(!(p.rms_vel_lo <= p.exact_rms_vel && p.exact_rms_vel <= p.rms_vel_hi));
        }
        // 95 % limits at 2 × 5 points: a few may fall outside by chance, not most.
        assert!(outside <= 2, "{kind:?}: {outside} of {} outside", 2 * r.points.len());
        let last = r.points.last().expect("point");
        let exact = exact_end_point(&s, kind).expect("point").total_psin();
        assert!((last.exact_rms_pos - exact.p11.sqrt()).abs() <= 1e-12 * exact.p11.sqrt());
    }
    // Serial and parallel runs give the same bits with several sources too.
    let mut a = McJob::new(&s, EstimatorKind::Augmented, 300, 40).expect("valid");
    a.step(usize::MAX);
    let mut b = McJob::new(&s, EstimatorKind::Augmented, 300, 40).expect("valid");
    b.run_all(true, |_| true);
    assert_eq!(a.result().points, b.result().points);
}

/// Where its model is right (no process noise, the sources as modelled), the augmented filter
/// that models one more source has no more error than the one that leaves it out.
#[test]
fn modelling_a_source_never_costs_where_the_model_is_right() {
    let mut s = Scenario { sigma_n: 0.5, rate_hz: 2.0, t_max_s: 90.0, ..Scenario::default() };
    let base = vec![
        Src::new("scan", SourceModel::Sine, 45.0, 2.0),
        Src::new("tropo", SourceModel::GaussMarkov, 30.0, 1.0),
        Src::new("multipath", SourceModel::SinePhase, 20.0, 1.0),
    ];
    for j in 0..base.len() {
        let mut off = base.clone();
        off[j].modelled = false;
        s.set_sources(base.clone());
        let with: Vec<_> = SourcesStream::new(&s, EstimatorKind::Augmented).collect();
        s.set_sources(off);
        let without: Vec<_> = SourcesStream::new(&s, EstimatorKind::Augmented).collect();
        for (a, b) in with.iter().zip(&without) {
            let (ta, tb) = (a.total(), b.total());
            assert!(ta.p11 <= tb.p11 * (1.0 + 1e-9) && ta.p22 <= tb.p22 * (1.0 + 1e-9), "source {j} t={}", a.t_s);
            // The optimal filter's own covariance is its true error covariance.
            assert!(sym_close_to(&ta, &a.reported, 1e-7, [ta.p11, ta.p22]), "source {j} t={}", a.t_s);
        }
    }
}

#[test]
fn old_scenario_and_study_files_load_unchanged() {
    let old = r#"{"tn_s": 50.0, "sigma_am": 2.0, "rate_hz": 5.0, "sigma_n": 0.1, "t_max_s": 50.0,
        "u0": 1000.0, "u_dot": -10.0, "svme": "linear", "estimators": {"n_max": 50, "q": 0.0, "calibration": null},
        "seed": 3}"#;
    let s = Scenario::from_json(old).expect("old file");
    assert!(s.is_plain_single() && s.extra_sources.is_empty());
    assert_eq!((s.svme, s.tn_s, s.sigma_am), (SvmeModel::Linear, 50.0, 2.0));
    // Written back in the old form: no `sources` key, every old key.
    let v: serde_json::Value = serde_json::from_str(&s.to_json()).expect("json");
    let keys: Vec<&str> = v.as_object().expect("object").keys().map(String::as_str).collect();
    let mut want =
        vec!["tn_s", "sigma_am", "rate_hz", "sigma_n", "t_max_s", "u0", "u_dot", "svme", "estimators", "seed"];
    let mut got = keys.clone();
    want.sort_unstable();
    got.sort_unstable();
    assert_eq!(got, want);
    let study =
        Study::from_json(&format!(r#"{{"scenario": {old}, "estimators": ["ls", "augmented"]}}"#)).expect("study");
    assert_eq!(study.scenario, s);
}

#[test]
fn sources_in_json_round_trip_and_errors_name_the_source() {
    let s = four(0.2);
    let text = s.to_json();
    assert!(text.contains("\"sources\""));
    assert_eq!(Scenario::from_json(&text).expect("round trip"), s);
    let st = Study { scenario: s.clone(), ..Study::default() };
    assert_eq!(Study::from_json(&st.to_json()).expect("study").scenario, s);
    // The list defines every source; the first maps onto the flat fields.
    let j = r#"{"sources": [{"name": "a", "model": "sine-phase", "tn_s": 30, "sigma_am": 2},
        {"name": "thermal drift", "model": "linear", "tn_s": 0, "sigma_am": 1, "modelled": false}]}"#;
    let e = Scenario::from_json(j).expect_err("bad tn_s");
    let msg = e.to_string();
    assert!(msg.contains("sources[1] \"thermal drift\".tn_s") && msg.contains("0.001"), "{msg}");
    let e = Study::from_json(j).expect_err("bad tn_s").to_string();
    assert!(e.contains("sources[1] \"thermal drift\".tn_s"), "{e}");
    let ok = j.replace("\"tn_s\": 0", "\"tn_s\": 100");
    let s = Scenario::from_json(&ok).expect("valid");
    assert_eq!((s.svme, s.random_phase, s.tn_s, s.sigma_am), (SvmeModel::Sine, true, 30.0, 2.0));
    assert!(!s.extra_sources[0].modelled);
    for (bad, field) in [
        (r#"{"sources": []}"#, "sources"),
        (r#"{"sources": [{"name": "a", "model": "wobble"}]}"#, "sources[0].model"),
        (r#"{"sources": [{"name": "a", "model": "sine", "color": 1}]}"#, "sources[0]"),
        (r#"{"sources": [{"name": "a", "model": "sine"}, {"name": "a", "model": "linear"}]}"#, "sources[1] \"a\".name"),
        (r#"{"sources": [{"name": "noise", "model": "sine"}]}"#, "sources[0] \"noise\".name"),
    ] {
        let msg = Scenario::from_json(bad).expect_err(bad).to_string();
        assert!(msg.contains(field), "{bad}: {msg}");
    }
}

/// The conditioning monitor works with several sources: a well-conditioned case is reliable.
#[test]
fn the_monitor_follows_several_sources() {
    let s = four(0.3);
    for kind in EstimatorKind::ALL {
        let worst = CurveStream::monitored(&s, kind).map(|p| p.sensitivity).fold(0.0, f64::max);
        eprintln!("{kind:?}: worst sensitivity {worst}");
        assert!(svme_lab::analysis::conditioning::is_reliable(worst), "{kind:?}: {worst}");
    }
}

/// `docs/presets/*.json` are the presets of `model::presets` (so `--scenario` can load them).
#[test]
fn preset_files_are_the_presets() {
    use svme_lab::model::presets;
    for (file, want) in [
        ("docs/presets/range_channel.json", presets::range_channel()),
        ("docs/presets/azimuth_channel.json", presets::azimuth_channel()),
    ] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        let text = std::fs::read_to_string(&path).expect("preset file");
        assert_eq!(Scenario::from_json(&text).expect("valid"), want, "{file}");
    }
}

/// The square-root (U·D·Uᵀ) form of the multi-source filters keeps the small entries when
/// the SVME dwarfs the noise, as the 3-state one does: the two agree wherever the
/// conditioning monitor calls the single-source curve reliable (where it does not, rounding
/// decides both, and neither is a reference).
#[test]
fn multi_source_square_root_form_keeps_large_ratios() {
    use svme_lab::analysis::conditioning::is_reliable;
    for svme in [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::GaussMarkov] {
        for (sigma_am, kind) in
            [(1e6, EstimatorKind::Kalman), (1e6, EstimatorKind::Recursive), (30.0, EstimatorKind::Augmented)]
        {
            let s = Scenario { svme, sigma_am, sigma_n: 1.0, rate_hz: 10.0, ..Scenario::default() };
            let old: Vec<_> = CurveStream::monitored(&s, kind).collect();
            let new: Vec<_> = SourcesStream::general(&s, kind).collect();
            let mut compared = 0;
            for (o, n) in old.iter().zip(&new) {
                if !is_reliable(o.sensitivity) {
                    continue;
                }
                compared += 1;
                let tot = o.point.total_psin();
                assert!(
                    sym_close_to(&tot, &n.total(), 1e-7, [tot.p11, tot.p22]),
                    "{svme:?} {kind:?} t={}: {tot:?} vs {:?}",
                    o.point.t_s,
                    n.total()
                );
            }
            assert!(compared > old.len() / 2, "{svme:?} {kind:?}: {compared} of {} reliable", old.len());
        }
    }
}

/// The budget stepped a few points at a time (as the app spreads it over frames) is the
/// budget computed directly from each estimator's point at the time and the totals of the
/// scenario without each source (`budget_point`, `rows_of`), at the end, at a time
/// between samples and at the second sample, for slices of any size; a time outside the track is refused by name.
#[test]
fn a_stepped_budget_is_the_direct_one() {
    use svme_lab::analysis::budget::{BudgetSteps, budget_point, rows_of};
    let s = four(0.3);
    for t_s in [None, Some(11.3), Some(0.5)] {
        let mut rows = Vec::new();
        let mut t_at = s.t_s(s.n_samples() - 1);
        for kind in EstimatorKind::ALL {
            if let Some((p, without)) = budget_point(&s, kind, t_s) {
                t_at = p.t_s;
                rows.extend(rows_of(&s, kind, &p, &without));
            }
        }
        for slice in [1, 7, 100, usize::MAX] {
            let mut steps = BudgetSteps::new(&s, &EstimatorKind::ALL, t_s).expect("valid");
            let mut calls = 0;
            while !steps.step(slice) {
                calls += 1;
                assert!(calls < 1_000_000, "the steps end");
            }
            let (done, all) = steps.progress();
            assert!(done <= all && steps.is_done());
            let got = steps.finish();
            // By their exact text: the total row's "without" is NaN, which no `==` equals.
            assert_eq!(
                format!("{:?}", (got.t_s, &got.rows)),
                format!("{:?}", (t_at, &rows)),
                "t = {t_s:?}, slices of {slice}"
            );
        }
    }
    let e = BudgetSteps::new(&s, &EstimatorKind::ALL, Some(-1.0)).expect_err("outside the track");
    assert_eq!(e.field, "t");
}
