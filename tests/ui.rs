//! The app driven through AccessKit, as a user would: find controls by label, change them, look at the results.
#![cfg(feature = "gui")]

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use svme_lab::app::settings::{Settings, View};
use svme_lab::app::{PRESETS, SvmeApp};
use svme_lab::estimate::EstimatorKind;

fn harness(settings: Settings) -> Harness<'static, SvmeApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(settings));
    h.run_steps(3);
    h
}

#[test]
fn starts_with_every_control_labelled() {
    let h = harness(Settings::default());
    for label in [
        "Tn (s)",
        "σ_am (u)",
        "Sample rate (Hz)",
        "White noise σ_n (u)",
        "Tracking time (s)",
        "Memory n_max (samples)",
        "Process noise q (u²/s³)",
        "Runs",
        "Calibration measurements",
        "Reset to defaults",
        "Tracks",
        "Error components",
    ] {
        assert!(h.query_all_by_label(label).next().is_some(), "no control labelled {label}");
    }
    for kind in EstimatorKind::ALL {
        let _ = h.get_by_label(kind.label());
    }
    assert!(!h.state().results.curves.is_empty());
}

#[test]
fn changing_tn_changes_the_plotted_data() {
    let mut h = harness(Settings::default());
    let before: Vec<f64> = h.state().results.curves[0].points.iter().map(|p| p.en).collect();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "Tn (s)").set_value_accesskit(120.0);
    h.run_steps(3);
    assert_eq!(h.state().settings.scenario.tn_s, 120.0);
    let after: Vec<f64> = h.state().results.curves[0].points.iter().map(|p| p.en).collect();
    assert_ne!(before, after, "the curves must follow Tn");
    // The paper's curve moved too: at t = 60 s it is now sin-based at t/Tn = 0.5.
    let closed = &h.state().results.closed;
    let last = closed.last().expect("closed form");
    assert!((last.1.e0 - svme_lab::analysis::closed_form::sine_corrected(60.0, 120.0).e0).abs() < 1e-12);
}

#[test]
fn each_preset_applies() {
    for p in &PRESETS {
        let mut h = harness(Settings::default());
        h.get_by_label(p.name).click();
        h.run_steps(3);
        let mut want = Settings::default();
        (p.apply)(&mut want);
        assert_eq!(h.state().settings.scenario, want.scenario, "{}", p.name);
        assert_eq!(h.state().settings.enabled, want.enabled, "{}", p.name);
        // A large preset (1 kHz) is computed in the background: its results come soon after.
        wait_for_results(&mut h, &svme_lab::app::results::live_scenario(&want).0);
    }
}

#[test]
fn switching_views_and_normalised_mode_does_not_panic() {
    let mut h = harness(Settings::default());
    h.get_by_label("Tracks").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.view, View::Tracks);
    h.get_by_label("▶ Play").click();
    h.run_steps(5);
    h.get_by_label("Error components").click();
    h.run_steps(2);
    h.get_by_label("Normalised (Fig. 3)").click();
    h.run_steps(3);
    assert!(h.state().settings.normalised);
}

#[test]
fn export_writes_csv_that_parses_back_to_the_same_numbers() {
    let dir = std::env::temp_dir().join(format!("svme-ui-export-{}", std::process::id()));
    let s = Settings { export_dir: dir.display().to_string(), ..Settings::default() };
    let mut h = harness(s);
    h.get_by_label("Export curves CSV").click();
    h.run_steps(2);
    let app = h.state();
    for c in &app.results.curves {
        let path = dir.join(format!("svme-curves-{}.csv", c.kind.name()));
        let text = std::fs::read_to_string(&path).expect("written");
        let mut lines = text.lines();
        assert!(lines.next().expect("header").starts_with("t,e0,v,en,psi0_11"));
        let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().expect("number")).collect()).collect();
        assert_eq!(rows.len(), c.points.len());
        for (r, p) in rows.iter().zip(&c.points) {
            assert_eq!(r[0], p.t_s);
            assert_eq!(r[3], p.en);
            assert_eq!(r[9], p.svme_psin.p22);
            assert_eq!(r[13], p.total_psin().p11);
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn extreme_settings_are_capped_with_a_notice() {
    let mut s = Settings::default();
    s.scenario.rate_hz = 1000.0;
    s.scenario.t_max_s = 3600.0;
    s.scenario.tn_s = 3600.0;
    s.mc_runs = 10_000;
    let mut h = harness(s);
    h.run_steps(3);
    let app = h.state();
    assert!(app.results.scenario.n_samples() <= svme_lab::app::results::LIVE_MAX_SAMPLES);
    assert!(app.results.notices.iter().any(|n| n.contains("live views")), "{:?}", app.results.notices);
    assert!(app.results.notices.iter().any(|n| n.contains("Monte Carlo capped")), "{:?}", app.results.notices);
    // The UI keeps drawing while the Monte Carlo runs in the background, and cancels cleanly.
    let _ = h.get_by_label("Cancel");
    h.get_by_label("Cancel").click();
    h.run_steps(2);
}

#[test]
fn a_bad_scenario_file_names_the_field_and_changes_nothing() {
    let dir = std::env::temp_dir().join(format!("svme-ui-open-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let path = dir.join("bad.json");
    std::fs::write(&path, r#"{"tn_s": 60, "rate_hz": -4}"#).expect("write");
    let mut app = SvmeApp::new(Settings::default());
    let before = app.settings.scenario.clone();
    app.open_scenario(&path);
    assert_eq!(app.settings.scenario, before);
    assert!(app.messages.last().expect("message").text().contains("rate_hz"));
    let good = dir.join("good.json");
    let mut s = before.clone();
    s.tn_s = 90.0;
    std::fs::write(&good, s.to_json()).expect("write");
    app.open_scenario(&good);
    assert_eq!(app.settings.scenario.tn_s, 90.0);
    let _ = std::fs::remove_dir_all(dir);
}

struct BadStore;
impl eframe::Storage for BadStore {
    fn get_string(&self, _key: &str) -> Option<String> {
        Some("{\"scenario\": {\"tn_s\": -1}}".into())
    }
    fn set_string(&mut self, _key: &str, _value: String) {}
    fn remove_string(&mut self, _key: &str) {}
    fn flush(&mut self) {}
}

#[test]
fn a_store_that_fails_to_load_gives_defaults_and_a_notice() {
    let app = SvmeApp::from_storage(Some(&BadStore));
    assert_eq!(app.settings, Settings::default());
    let texts = app.messages.texts();
    assert!(texts.iter().any(|m| m.contains("defaults restored") && m.contains("tn_s")), "{texts:?}");
}

/// The sweep runs on a worker thread: step the app until it delivers (a bound on the wait,
/// not a timing check).
fn wait_for_sweep(h: &mut Harness<'static, SvmeApp>) {
    for _ in 0..3000 {
        if h.state().sweep.result().is_some() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
        h.step();
    }
}

#[test]
fn sweep_view_computes_and_a_click_loads_the_grid_point() {
    use svme_lab::analysis::sweep::SweepParam;
    let mut st = Settings { view: View::Sweep, ..Settings::default() };
    st.sweep.study.x.n = 12;
    st.sweep.study.y.n = 10;
    let mut h = harness(st);
    for label in ["x:", "y:", "Metric", "Contour levels (u/s)", "Log colour scale", "Sweep"] {
        assert!(h.query_all_by_label(label).next().is_some(), "no control labelled {label}");
    }
    wait_for_sweep(&mut h);
    let r = h.state().sweep.result().expect("the sweep finished").clone();
    assert_eq!((r.xs.len(), r.ys.len()), (12, 10));
    assert_eq!((r.spec.x.param, r.spec.y.param), (SweepParam::Tn, SweepParam::Rate));
    // A cell equals the metric of its own scenario.
    let s = r.spec.scenario_at(r.xs[3], r.ys[7]);
    assert_eq!(r.get(3, 7), r.spec.metric.evaluate(&s, r.spec.estimator));
    h.run_steps(2);

    // Click in the middle of the map.
    let before = h.state().settings.scenario.clone();
    let pos = egui::pos2(900.0, 620.0);
    h.hover_at(pos);
    h.run_steps(1);
    h.drag_at(pos);
    h.run_steps(1);
    h.drop_at(pos);
    h.run_steps(3);
    let after = h.state().settings.scenario.clone();
    assert_ne!(before, after, "the click loaded a scenario");
    assert!(r.xs.contains(&after.tn_s) && r.ys.contains(&after.rate_hz), "a grid point: {after:?}");
    assert_eq!(after.t_max_s, after.tn_s, "tracking time follows Tn as in the base scenario");
    assert!(h.state().messages.last().is_some_and(|m| m.text().starts_with("Loaded from the sweep")));
    // Loading a grid point does not recompute the sweep.
    h.run_steps(2);
    assert!(!h.state().sweep.is_running());
    assert_eq!(h.state().sweep.result().map(|x| &x.values), Some(&r.values));
}

#[test]
fn sweep_view_bad_input_is_named_and_keeps_the_map() {
    let mut st = Settings { view: View::Sweep, ..Settings::default() };
    st.sweep.study.x.n = 6;
    st.sweep.study.y.n = 5;
    let mut h = harness(st);
    wait_for_sweep(&mut h);
    let values = h.state().sweep.result().expect("the sweep finished").values.clone();
    h.state_mut().settings.sweep.study.x.lo = 700.0; // above hi
    let levels = h.state().settings.sweep.study.levels.clone();
    let field = "Contour levels (u/s)";
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, field).focus();
    h.run_steps(1);
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, field).set_text_value_accesskit("0.02, abc");
    h.run_steps(3);
    assert!(h.query_by_label_contains("lo must be below hi").is_some());
    assert!(h.query_by_label_contains("'abc' is not a number").is_some());
    assert_eq!(h.state().settings.sweep.study.levels, levels, "a bad entry leaves the levels as they were");
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, field).set_text_value_accesskit("0.02; 0.05");
    h.run_steps(3);
    assert_eq!(h.state().settings.sweep.study.levels, [0.02, 0.05], "good levels are taken as typed");
    assert!(h.query_by_label_contains("'abc' is not a number").is_none());
    assert_eq!(h.state().sweep.result().map(|x| &x.values), Some(&values), "the last map stays");
}

#[test]
fn plan_view_draws_ellipses_that_match_its_monte_carlo_and_opens_a_channel() {
    let mut st = Settings { view: View::Plan, ..Settings::default() };
    st.radar.runs = 400;
    st.radar.cursor_s = Some(40.0);
    let mut h = harness(st);
    for label in [
        "start east (km)",
        "heading (° from north)",
        "revisit rate (Hz)",
        "σ_am (mrad)",
        "σ_n (m)",
        "Ellipses of",
        "cursor (s)",
        "Monte Carlo runs",
        "Radar plan",
    ] {
        assert!(h.query_all_by_label(label).next().is_some(), "no control labelled {label}");
    }
    let plan = h.state().plan.plan().expect("computed").clone();
    assert_eq!(plan.scatter.len(), 400);
    assert_eq!(plan.ellipse.t_s, 40.0);
    // The exact ellipse describes the scatter: sample variances within 20 % (400 runs).
    let n = plan.scatter.len() as f64;
    let (mx, my) =
        (plan.scatter.iter().map(|p| p[0]).sum::<f64>() / n, plan.scatter.iter().map(|p| p[1]).sum::<f64>() / n);
    let vx = plan.scatter.iter().map(|p| (p[0] - mx).powi(2)).sum::<f64>() / (n - 1.0);
    let vy = plan.scatter.iter().map(|p| (p[1] - my).powi(2)).sum::<f64>() / (n - 1.0);
    assert!((vx / plan.ellipse.total.p11 - 1.0).abs() < 0.2, "{vx} vs {}", plan.ellipse.total.p11);
    assert!((vy / plan.ellipse.total.p22 - 1.0).abs() < 0.2, "{vy} vs {}", plan.ellipse.total.p22);

    // A course through the radar is refused with the field named; the last plan stays.
    let good = h.state().settings.radar.scenario.clone();
    {
        let rs = &mut h.state_mut().settings.radar.scenario;
        (rs.x0_m, rs.y0_m, rs.heading_deg) = (3000.0, 4000.0, 216.87); // straight at the radar from 5 km
    }
    h.run_steps(2);
    assert!(h.query_by_label_contains("heading_deg").is_some());
    assert_eq!(h.state().plan.plan().map(|p| p.scatter.len()), Some(400));
    h.state_mut().settings.radar.scenario = good;
    h.run_steps(2);

    h.get_by_label("Azimuth channel in Error components").click();
    h.run_steps(3);
    let s = &h.state().settings;
    assert_eq!(s.view, View::Errors);
    assert_eq!(s.scenario.sigma_am, s.radar.scenario.azimuth.sigma_am);
    assert_eq!(s.scenario.svme, s.radar.scenario.azimuth.svme);
}

#[test]
fn plan_view_refuses_too_many_revisits_and_keeps_the_last_plan() {
    let mut h = harness(Settings { view: View::Plan, ..Settings::default() });
    let before = h.state().plan.plan().expect("computed").t_s.len();
    h.state_mut().settings.radar.scenario.rate_hz = 100.0;
    h.state_mut().settings.radar.scenario.t_max_s = 3600.0;
    h.run_steps(2);
    assert!(h.query_by_label_contains("at most 20000").is_some());
    assert_eq!(h.state().plan.plan().map(|p| p.t_s.len()), Some(before));
}

#[test]
fn the_guided_tour_sets_up_each_step_and_closes() {
    use svme_lab::app::tour::STEPS;
    use svme_lab::model::SvmeModel;
    let mut h = harness(Settings::default());
    h.get_by_label("Guided tour").click();
    h.run_steps(3);
    assert_eq!(h.state().tour.step, Some(0));
    assert_eq!(h.state().settings.scenario.svme, SvmeModel::Linear);
    assert_eq!(h.state().settings.view, View::Tracks);
    let _ = h.get_by_label(STEPS[0].title);
    for (i, step) in STEPS.iter().enumerate().skip(1) {
        h.get_by_label("Next ▶").click();
        h.run_steps(3);
        assert_eq!(h.state().tour.step, Some(i));
        let _ = h.get_by_label(step.title);
    }
    // The last step: the consider filter's shaded stretch in the error view.
    assert_eq!(h.state().settings.view, View::Errors);
    h.get_by_label("◀ Back").click();
    h.run_steps(3);
    assert_eq!(h.state().tour.step, Some(STEPS.len() - 2));
    assert_eq!(h.state().settings.view, View::Paper);
    // Changing the scenario by hand, then "Set up again", restores the step's.
    h.state_mut().settings.scenario.rate_hz = 3.0;
    h.get_by_label("Set up again").click();
    h.run_steps(3);
    assert_ne!(h.state().settings.scenario.rate_hz, 3.0);
    h.get_by_label("Close window").click();
    h.run_steps(3);
    assert_eq!(h.state().tour.step, None);
    assert!(h.query_by_label("Next ▶").is_none());
}

#[test]
fn the_paper_view_follows_tn_and_its_verdicts_change_at_48_s() {
    use svme_lab::app::settings::PaperPage;
    let mut h = harness(Settings::default());
    h.get_by_label("Paper").click();
    h.run_steps(2);
    h.get_by_label("Fig. 3 and the conclusion").click();
    h.run_steps(2);
    assert_eq!(h.state().settings.paper_page, PaperPage::Figure);
    for (tn, holds) in [(40.0, false), (60.0, true)] {
        h.get_by_role_and_label(egui::accesskit::Role::Slider, "Tn (s)").set_value_accesskit(tn);
        h.run_steps(3);
        let fig = h.state().paper.fig3();
        assert_eq!(fig.scenario.as_ref().map(|s| s.tn_s), Some(tn));
        let c = fig.continuous_conclusions.expect("conclusions");
        // sup |v| = 2π/Tn ≤ 0.13 exactly when Tn ≥ 48.33 s.
        assert_eq!(c.rate_claim_holds_per_second(), holds, "Tn = {tn}");
        assert!((c.max_abs_v.0 - std::f64::consts::TAU / tn).abs() < 1e-3 / tn);
    }
    // At Tn = 60 s: 1.2 holds, 0.13/Tn does not, 0.13/s and 0.06 after 40 s hold.
    assert_eq!(h.query_all_by_label("✘ does not hold").count(), 1);
    assert_eq!(h.query_all_by_label("✔ holds").count(), 3);
}

/// A preview's estimate follows the work its job does: a sweep whose lines are reused
/// (the growing-memory filter along σ_n) costs about one line per column, one computed cell
/// by cell (the consider filter) a line per cell, and both previews stay within the budget
/// at the same measured speed.
#[test]
fn a_preview_is_sized_by_the_work_its_sweep_does() {
    use svme_lab::analysis::sweep::{AxisScale, SweepAxis, SweepParam};
    use svme_lab::app::views::sweep::{PREVIEW_BUDGET_MS, preview_spec, spec_of};
    let mut settings = Settings::default();
    settings.scenario.rate_hz = 10.0;
    settings.sweep.study.x = SweepAxis { param: SweepParam::Tn, lo: 10.0, hi: 600.0, scale: AxisScale::Log, n: 100 };
    settings.sweep.study.y = SweepAxis { param: SweepParam::Noise, lo: 0.01, hi: 10.0, scale: AxisScale::Log, n: 100 };
    settings.sweep.study.estimator = EstimatorKind::Recursive;
    let by_lines = spec_of(&settings);
    settings.sweep.study.estimator = EstimatorKind::Consider;
    let by_cells = spec_of(&settings);
    let ratio = by_cells.cost() / by_lines.cost();
    assert!(ratio > 50.0, "a cell-by-cell sweep costs {ratio} × one by lines");
    // A speed at which the by-lines sweep is 4 budgets: shrinking both axes by ½ would
    // only halve its cost, so the preview shrinks on until it fits.
    let ms_per_cost = 4.0 * PREVIEW_BUDGET_MS / by_lines.cost();
    for full in [&by_lines, &by_cells] {
        let coarse = preview_spec(full, ms_per_cost, PREVIEW_BUDGET_MS).expect("over the budget: a preview");
        let ms = coarse.cost() * ms_per_cost;
        let least = coarse.x.n == 4 && coarse.y.n == 4;
        assert!(ms <= PREVIEW_BUDGET_MS || least, "{} × {}: {ms} ms", coarse.x.n, coarse.y.n);
    }
    let coarse = preview_spec(&by_lines, ms_per_cost, PREVIEW_BUDGET_MS).expect("a preview");
    assert!(coarse.x.n < 50 && coarse.x.n > 8, "{} × {}", coarse.x.n, coarse.y.n);
}

#[test]
fn a_sweep_previews_coarsely_while_a_slider_is_dragged_and_refines_when_the_drag_stops() {
    use svme_lab::analysis::sweep::{AxisScale, SweepAxis, SweepParam};
    use svme_lab::app::views::sweep::{PREVIEW_BUDGET_MS, SweepState, preview_spec, spec_of};
    let ctx = egui::Context::default();
    let mut settings = Settings::default();
    let axis = |param, lo, hi| SweepAxis { param, lo, hi, scale: AxisScale::Linear, n: 12 };
    settings.sweep.study.x = axis(SweepParam::Tn, 10.0, 60.0);
    settings.sweep.study.y = axis(SweepParam::Rate, 1.0, 10.0);
    let finish = |state: &mut SweepState, settings: &Settings, dragging: bool| {
        for _ in 0..12_000 {
            state.update_with(settings, &ctx, dragging);
            if !state.is_running() {
                return;
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        panic!("the sweep did not finish in a minute");
    };
    let mut state = SweepState::default();
    finish(&mut state, &settings, false);
    assert_eq!(state.result().map(|r| (r.xs.len(), r.ys.len())), Some((12, 12)));
    assert_eq!(state.preview_of(), None);

    // A slow machine (every grid point over the budget): dragging σ_n gives the coarsest preview.
    state.set_ms_per_cost(1.0);
    settings.scenario.sigma_n = 0.7;
    state.update_with(&settings, &ctx, true);
    assert!(state.is_preview_running());
    finish(&mut state, &settings, true);
    assert_eq!(state.preview_of(), Some((12, 12)));
    let r = state.result().expect("a preview");
    assert_eq!((r.xs.len(), r.ys.len()), (4, 4));
    // The preview's cells are the sweep's values at its own points (computed directly).
    let spec = spec_of(&settings);
    for (iy, &y) in r.ys.iter().enumerate() {
        for (ix, &x) in r.xs.iter().enumerate() {
            let direct = spec.value_at(x, y);
            assert!(
                (r.get(ix, iy) - direct).abs() <= 1e-12 * direct.abs(),
                "({x}, {y}): {} vs {direct}",
                r.get(ix, iy)
            );
        }
    }
    // The drag stops: the full grid follows, for the settings the drag ended at.
    finish(&mut state, &settings, false);
    assert_eq!(state.preview_of(), None);
    let r = state.result().expect("the full sweep");
    assert_eq!((r.xs.len(), r.ys.len()), (12, 12));
    let (x, y) = (r.xs[5], r.ys[7]);
    assert!((r.get(5, 7) - spec.value_at(x, y)).abs() <= 1e-12 * r.get(5, 7).abs());

    // The preview's size follows the measured speed: its estimate stays within the budget.
    let full = spec_of(&settings);
    let ms_per_cost = 2.0 * PREVIEW_BUDGET_MS / full.cost();
    let coarse = preview_spec(&full, ms_per_cost, PREVIEW_BUDGET_MS).expect("over the budget: a preview");
    assert!(coarse.cost() * ms_per_cost <= PREVIEW_BUDGET_MS, "{} ms", coarse.cost() * ms_per_cost);
    assert!(coarse.x.n >= 8 && coarse.y.n >= 8, "{} × {}", coarse.x.n, coarse.y.n);
    assert_eq!(preview_spec(&full, 0.5 * PREVIEW_BUDGET_MS / full.cost(), PREVIEW_BUDGET_MS), None);
}

/// The bits of two results' curves, monitor and track estimates.
fn same_results(a: &svme_lab::app::results::Results, b: &svme_lab::app::results::Results) -> bool {
    let values = |r: &svme_lab::app::results::Results| -> Vec<Vec<[f64; 2]>> {
        r.estimates.iter().chain(r.faded.iter().flatten()).map(|e| e.values.clone()).collect()
    };
    a.scenario == b.scenario
        && a.curves.iter().map(|c| (c.kind, &c.points)).eq(b.curves.iter().map(|c| (c.kind, &c.points)))
        && a.conditioning.iter().map(|c| &c.sensitivity).eq(b.conditioning.iter().map(|c| &c.sensitivity))
        && values(a) == values(b)
}

/// Steps the app until its results are of `scenario` (a recompute in the background).
fn wait_for_results(h: &mut Harness<'static, SvmeApp>, scenario: &svme_lab::model::Scenario) {
    for _ in 0..3000 {
        if &h.state().results.scenario == scenario && h.query_by_label_contains("Updating…").is_none() {
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
        h.step();
    }
    panic!("the recompute did not finish");
}

/// A recompute too large for a frame goes to the background: the frames meanwhile keep
/// the earlier results on screen and say so, naming what changed; what comes is the
/// results of the settings, bit for bit. A small one is still done within the frame.
#[test]
fn a_large_recompute_runs_beside_the_frames() {
    use svme_lab::app::recompute::fits_frame;
    use svme_lab::app::results::{Cores, compute_on};
    let mut h = harness(Settings::default());
    let before = h.state().results.scenario.clone();
    let mut big = h.state().settings.clone();
    big.scenario.rate_hz = 200.0;
    big.scenario.tn_s = 50.0;
    assert!(!fits_frame(&big));
    h.state_mut().settings = big.clone();
    // The frame that starts the recompute shows the earlier results, and says so.
    h.step();
    assert_eq!(h.state().results.scenario, before);
    let node = h.get_by_label_contains("Updating…");
    let label = node.accesskit_node().label().or(node.accesskit_node().value()).unwrap_or_default();
    assert!(label.contains("rate") && label.contains("Tn"), "{label}");
    wait_for_results(&mut h, &big.scenario);
    assert!(same_results(&h.state().results, &compute_on(&big, Cores::One)));
    // Small again: done in the frame that sees the change.
    let mut small = big.clone();
    small.scenario.rate_hz = 2.0;
    assert!(fits_frame(&small));
    h.state_mut().settings = small.clone();
    h.step();
    assert!(same_results(&h.state().results, &compute_on(&small, Cores::One)));
    assert!(h.query_by_label_contains("Updating…").is_none());
}

/// While a slider is dragged over large settings, the curves keep following it: a change
/// during a recompute does not cancel it, and the last settings are computed after it.
#[test]
fn a_drag_over_large_settings_keeps_showing_new_results() {
    let mut h = harness(Settings::default());
    let start = h.state().results.scenario.rate_hz;
    let mut settings = h.state().settings.clone();
    let mut shown_during = None;
    for i in 0..1000 {
        // A new rate every frame, as a drag gives.
        settings.scenario.rate_hz = 250.0 + 0.25 * i as f64;
        assert!(!svme_lab::app::recompute::fits_frame(&settings));
        h.state_mut().settings = settings.clone();
        h.step();
        let rate = h.state().results.scenario.rate_hz;
        if rate != start && i >= 20 {
            shown_during = Some(rate);
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let rate = shown_during.expect("no result came while the settings kept changing");
    assert!(rate >= 250.0 && rate < settings.scenario.rate_hz, "{rate}");
    wait_for_results(&mut h, &settings.scenario);
    let want = svme_lab::app::results::compute_on(&settings, svme_lab::app::results::Cores::One);
    assert!(same_results(&h.state().results, &want));
}
