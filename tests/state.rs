//! How state moves through the app, tried as a user would: plots follow their data,
//! nothing goes blank or stale unmarked, nothing is clamped silently, messages age.
#![cfg(feature = "gui")]

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use proptest::prelude::*;
use svme_lab::app::link;
use svme_lab::app::results::McStatus;
use svme_lab::app::settings::{Settings, View};
use svme_lab::app::{SvmeApp, style};
use svme_lab::model::ranges;

fn harness(settings: Settings) -> Harness<'static, SvmeApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(settings));
    h.run_steps(3);
    h
}

/// Types `text` into the field labelled `label` and presses Enter.
fn type_into(h: &mut Harness<'static, SvmeApp>, label: &str, text: &str) {
    h.get_by_role_and_label(Role::TextInput, label).focus();
    h.run_steps(1);
    h.get_by_role_and_label(Role::TextInput, label).set_text_value_accesskit(text);
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
}

/// The y bounds of a plot drawn through `style::Fit`.
fn y_bounds(h: &Harness<'static, SvmeApp>, plot: &str) -> [f64; 2] {
    let mem = egui_plot::PlotMemory::load(&h.ctx, style::plot_id_of(plot)).expect("the plot was drawn");
    let b = mem.bounds();
    [b.min()[1], b.max()[1]]
}

/// Largest total RMS velocity error of the first estimator over the later 96 % of the time
/// axis, from the exact curves (the plot's autoscale leaves out the noise spike at t → 0).
fn max_total_velocity(app: &SvmeApp) -> f64 {
    let c = &app.results.curves[0];
    let t_end = c.points.last().expect("points").t_s;
    c.points.iter().filter(|p| p.t_s >= 0.04 * t_end).map(|p| p.total_psin().p22.sqrt()).fold(0.0, f64::max)
}

#[test]
fn a_typed_value_outside_its_range_is_refused_by_name_and_changes_nothing() {
    let mut h = harness(Settings::default());
    type_into(&mut h, "Tn (s)", "0.0001");
    assert_eq!(h.state().settings.scenario.tn_s, 60.0, "the scenario keeps its last valid value");
    assert!(h.query_by_label_contains("must be between 0.001 s and 1e7 s").is_some(), "the range is named");
    assert!(h.query_by_label_contains("Tn (s) = '0.0001'").is_some(), "the field and the text are named");
    // A value valid everywhere but beyond the slider's span is taken as it is.
    type_into(&mut h, "Tn (s)", "100000");
    assert_eq!(h.state().settings.scenario.tn_s, 1e5);
    assert!(h.query_by_label_contains("must be between 0.001 s and 1e7 s").is_none(), "the refusal went");
    type_into(&mut h, "Memory n_max (samples)", "2.5");
    assert_eq!(h.state().settings.scenario.estimators.n_max, 100);
    assert!(h.query_by_label_contains("whole number between 2 and 1e9").is_some());
}

#[test]
fn the_velocity_plot_follows_sigma_am_unless_the_user_zoomed() {
    let mut h = harness(Settings { mc_runs: 0, ..Settings::default() });
    let before = y_bounds(&h, "errors-vel");
    assert!(before[1] >= max_total_velocity(h.state()));
    type_into(&mut h, "σ_am (u)", "50");
    h.run_steps(3);
    let want = max_total_velocity(h.state());
    let after = y_bounds(&h, "errors-vel");
    assert!(want > 10.0 * before[1], "σ_am × 50 moves the curves: {want} vs {before:?}");
    assert!(after[1] >= want && after[0] <= 0.0, "the plot refits to its new data: {after:?}, max {want}");
    // Normalised: per unit of σ_am/Tn, signed: the plot refits to that too.
    h.get_by_label("Normalised (Fig. 3)").click();
    h.run_steps(4);
    let norm = y_bounds(&h, "errors-vel");
    let s = &h.state().results.scenario;
    let want_norm = max_total_velocity(h.state()) * s.tn_s / s.sigma_am;
    assert!(
        norm != after && norm[1] >= want_norm && norm[1] < 3.0 * want_norm,
        "normalised refit: {norm:?}, max {want_norm}"
    );
}

#[test]
fn a_monte_carlo_in_flight_keeps_the_last_result_and_cancel_keeps_it() {
    // 2000 runs × 601 samples × 5 estimators goes to the background.
    let mut h = harness(Settings { mc_runs: 2000, ..Settings::default() });
    for _ in 0..3000 {
        if h.state().mc.status == McStatus::Current && h.state().mc.result.is_some() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
        h.step();
    }
    assert!(h.state().mc.result.is_some(), "the first run finished");
    type_into(&mut h, "σ_am (u)", "2");
    let app = h.state();
    assert_eq!(app.mc.status, McStatus::Updating, "a new run is under way");
    assert!(app.mc.result.is_some() && app.mc.is_stale(), "the last result stays, marked stale");
    assert!(h.query_by_label_contains("Monte Carlo updating").is_some(), "the status bar says so");
    assert!(h.query_all_by_label_contains("before the change of σ_am").next().is_some());
    h.get_by_label("Cancel").click();
    h.run_steps(3);
    let app = h.state();
    assert_eq!(app.mc.status, McStatus::Cancelled);
    assert!(app.mc.result.is_some(), "cancel keeps the last complete result");
    assert!(h.query_all_by_label_contains("Monte Carlo cancelled").next().is_some());
}

#[test]
fn messages_translate_and_expire() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .with_step_dt(0.5)
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(Settings::default()));
    h.run_steps(2);
    h.get_by_label("Linear drift: the filter cannot see it").click();
    h.run_steps(2);
    assert!(h.query_by_label_contains("The preset switched to the Tracks view").is_some());
    h.state_mut().settings.lang = svme_lab::app::i18n::Lang::Uk;
    h.run_steps(2);
    assert!(h.query_by_label_contains("Набір перемкнув вигляд").is_some(), "worded in the current language");
    h.run_steps(20);
    assert!(h.query_by_label_contains("Набір перемкнув вигляд").is_none(), "gone after a few seconds");
    assert!(h.state().messages.last().is_none());
}

#[test]
fn saved_settings_outside_their_ranges_are_refused_by_name_not_clamped() {
    let cases = [
        (r#"{"mc_runs": 1000000000000}"#, "mc_runs"),
        (r#"{"radar": {"scenario": {"rate_hz": -1}}}"#, "rate_hz"),
        (r#"{"radar": {"scenario": {"heading_deg": 1e9}}}"#, "heading_deg"),
        (r#"{"sweep": {"x": {"param": "Tn", "lo": 10, "hi": 600, "scale": "Log", "n": 1000000}}}"#, "sweep"),
        (r#"{"scenario": {"tn_s": 0.0001}}"#, "tn_s"),
        (r#"{"highlighted_run": 1e300}"#, "highlighted_run"),
        ("{\"scenario\": {\"tn_s\": 6", "EOF"),
        ("garbage", ""),
        ("", ""),
    ];
    for (store, field) in cases {
        let app = SvmeApp::from_saved(Some(store.to_owned()));
        assert_eq!(app.settings, Settings::default(), "{store}: defaults");
        let texts = app.messages.texts();
        assert!(texts.iter().any(|m| m.contains("defaults restored") && m.contains(field)), "{store}: {texts:?}");
    }
    // Valid anywhere: kept exactly.
    let app = SvmeApp::from_saved(Some(r#"{"scenario": {"tn_s": 0.01, "t_max_s": 0.5}}"#.to_owned()));
    assert_eq!((app.settings.scenario.tn_s, app.settings.scenario.t_max_s), (0.01, 0.5));
}

#[test]
fn a_scenario_file_is_taken_as_it_is_or_refused_by_name() {
    let dir = std::env::temp_dir().join(format!("svme-state-open-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let good = dir.join("tn-0.01.json");
    std::fs::write(&good, r#"{"tn_s": 0.01, "t_max_s": 0.01, "rate_hz": 1000}"#).expect("write");
    let mut app = SvmeApp::new(Settings::default());
    app.open_scenario(&good);
    assert_eq!(app.settings.scenario.tn_s, 0.01, "not clamped to the slider's 1 s");
    let bad = dir.join("tn-0.0001.json");
    std::fs::write(&bad, r#"{"tn_s": 0.0001}"#).expect("write");
    app.open_scenario(&bad);
    assert_eq!(app.settings.scenario.tn_s, 0.01, "a refused file changes nothing");
    let m = app.messages.last().expect("message").text();
    assert!(m.contains("tn_s") && m.contains("must be between 0.001 s and 1e7 s"), "{m}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_plan_keeps_the_truth_inside_its_zoom() {
    let mut h = harness(Settings { view: View::Plan, ..Settings::default() });
    h.run_steps(3);
    let mem = egui_plot::PlotMemory::load(&h.ctx, style::plot_id_of("plan-zoom")).expect("drawn");
    let b = mem.bounds();
    let plan = svme_lab::radar::plan::plan(
        &h.state().settings.radar.scenario,
        &[svme_lab::estimate::EstimatorKind::FixedSample, svme_lab::estimate::EstimatorKind::Recursive],
        h.state().settings.radar.estimator,
        h.state().settings.radar.cursor_s.expect("the app sets the cursor"),
        0,
        0,
    );
    let e = &plan.ellipse;
    let (dx, dy) = (e.truth[0] - e.centre[0], e.truth[1] - e.centre[1]);
    assert!(dx.hypot(dy) > 50.0, "the default has a large dynamic error: ({dx}, {dy})");
    assert!(b.min()[0] < dx && dx < b.max()[0] && b.min()[1] < dy && dy < b.max()[1], "truth ({dx}, {dy}) in {b:?}");
    // The settings the plan does not use are greyed out.
    assert!(h.query_by_label_contains("uses its own settings").is_some());
}

/// The field name and range text a refusal of `value` for `range` must carry.
fn named(message: &str, range: &ranges::ParamRange) -> bool {
    message.contains(range.field) && message.contains(range.text)
}

#[test]
fn one_range_table_answers_for_the_cli_the_link_the_file_and_the_store() {
    // (range, link key, CLI flag, a value just outside)
    let cases = [
        (&ranges::TN_S, "tn", "--tn", "0.0009"),
        (&ranges::SIGMA_AM, "sam", "--sigma-am", "2e9"),
        (&ranges::RATE_HZ, "rate", "--rate", "2e5"),
        (&ranges::SIGMA_N, "noise", "--noise", "2e9"),
        (&ranges::T_MAX_S, "tmax", "--t-max", "2e8"),
        (&ranges::U0, "u0", "--u0", "2e12"),
        (&ranges::U_DOT, "udot", "--u-dot", "2e9"),
        (&ranges::Q, "q", "--q", "2e12"),
    ];
    for (range, key, flag, value) in cases {
        let v: f64 = value.parse().expect("number");
        let from_link = link::from_fragment(&format!("#v1&{key}={value}")).expect_err(key);
        assert!(named(&from_link, range), "link {key}: {from_link}");
        let json = if range.field == "q" {
            format!("{{\"estimators\": {{\"q\": {value}}}}}")
        } else {
            format!("{{\"{}\": {value}}}", range.field)
        };
        let from_file = svme_lab::model::Scenario::from_json(&json).expect_err(&json).to_string();
        assert!(named(&from_file, range), "file: {from_file}");
        let store = format!("{{\"scenario\": {json}}}");
        let from_store = Settings::from_json(&store).expect_err(&store);
        assert!(named(&from_store, range), "store: {from_store}");
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_svme-lab"))
            .args(["curves", "--method", "ls", &format!("{flag}={value}")])
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flag}: {err}");
        assert!(err.contains(range.text), "CLI {flag}: {err}");
        assert!(!range.contains(v));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn random_fragments_never_panic_and_are_valid_or_named(
        pairs in prop::collection::vec(
            (
                prop::sample::select(vec!["tn", "sam", "rate", "noise", "tmax", "u0", "udot", "q", "nmax", "seed",
                    "runs", "run", "cal", "est", "view", "norm", "lang", "shape", "zz"]),
                prop_oneof![
                    any::<f64>().prop_map(|v| format!("{v}")),
                    any::<u64>().prop_map(|v| v.to_string()),
                    (-12i32..12, 1u32..10).prop_map(|(e, m)| format!("{m}e{e}")),
                    "[a-z0-9.,-]{0,12}",
                ],
            ),
            0..6,
        )
    ) {
        let frag = pairs.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join("&");
        match link::from_fragment(&format!("#v1&{frag}")) {
            Ok(st) => prop_assert!(st.validate().is_ok(), "{frag}: accepted but out of range"),
            Err(e) => {
                let keys: Vec<&str> = pairs.iter().map(|(k, _)| *k).collect();
                let named = ranges::ALL.iter().any(|r| e.contains(r.field))
                    || keys.iter().any(|k| e.contains(k))
                    || e.contains("calibration") || e.contains("sigma_am");
                prop_assert!(named && e.chars().count() < 400, "{frag}: '{e}'");
            }
        }
    }

    #[test]
    fn random_stores_never_panic_and_are_valid_or_named(
        tn in any::<f64>(), runs in any::<u64>(), heading in any::<f64>(), n in 0usize..2_000_000
    ) {
        let store = format!(
            r#"{{"scenario": {{"tn_s": {tn:e}, "t_max_s": 60}}, "mc_runs": {runs}, "radar": {{"scenario": {{"heading_deg": {heading:e}}}}}, "sweep": {{"x": {{"param": "Tn", "lo": 10, "hi": 600, "scale": "Log", "n": {n}}}}}}}"#
        );
        match Settings::from_json(&store) {
            Ok(st) => prop_assert!(st.validate().is_ok()),
            Err(e) => prop_assert!(
                ["tn_s", "mc_runs", "heading_deg", "sweep", "t_max_s", "(file)", "scenario", "radar", "expected"]
                    .iter()
                    .any(|f| e.contains(f)),
                "{store}: '{e}'"
            ),
        }
    }
}

#[test]
fn every_linear_axis_gets_at_least_three_labelled_ticks() {
    // (range, axis length in px, egui_plot's label spacing minimum for that axis)
    let cases = [
        ((0.0, 1.0), 300.0, 60.0, 62.0),
        ((0.0, 0.012), 180.0, 20.0, 22.0),
        ((-385.0, 385.0), 260.0, 60.0, 62.0),
        ((1e-9, 3.2e-9), 400.0, 60.0, 62.0),
        ((0.0, 36_000.0), 500.0, 60.0, 62.0),
        ((-0.5, 0.5), 150.0, 20.0, 22.0),
        ((0.07, 0.93), 300.0, 60.0, 62.0),
    ];
    for ((a, b), px, min_px, label_px) in cases {
        let per_px = (b - a) / px;
        let input = egui_plot::GridInput { bounds: (a, b), base_step_size: per_px * 8.0 };
        let marks = style::nice_grid(label_px)(input);
        let labelled: Vec<f64> = marks.iter().filter(|m| m.step_size / per_px > min_px).map(|m| m.value).collect();
        assert!(labelled.len() >= 3, "[{a}, {b}] at {px} px: labelled {labelled:?}");
        assert!(labelled.iter().all(|v| (a..=b).contains(v)));
    }
}

#[test]
fn tick_labels_carry_the_decimals_their_step_needs() {
    let label = |value: f64, step_size: f64| style::tick_label(egui_plot::GridMark { value, step_size });
    assert_eq!(label(0.5, 0.5), "0.5");
    assert_eq!(label(1.0, 0.5), "1.0");
    assert_eq!(label(0.30000000000000004, 0.1), "0.3");
    assert_eq!(label(40.0, 20.0), "40");
    assert_eq!(label(-0.15, 0.05), "-0.15");
    assert_eq!(label(0.0, 0.2), "0");
}

/// Steps until the sweep has a result (the sweep runs on background threads).
fn wait_for_sweep(h: &mut Harness<'static, SvmeApp>) {
    for _ in 0..3000 {
        if h.state().sweep.result().is_some() && !h.state().sweep.is_running() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
        h.step();
    }
}

#[test]
fn a_cancelled_sweep_keeps_the_last_map_and_says_so() {
    // No Monte Carlo: a background one has its own "Cancel" in the status bar.
    let mut st = Settings { view: View::Sweep, mc_runs: 0, ..Settings::default() };
    st.sweep.study.x.n = 8;
    st.sweep.study.y.n = 6;
    let mut h = harness(st);
    wait_for_sweep(&mut h);
    let values = h.state().sweep.result().expect("the first sweep finished").values.clone();
    // A grid that takes seconds: cancelled at once.
    h.state_mut().settings.sweep.study.x.n = 400;
    h.state_mut().settings.sweep.study.y.n = 400;
    h.run_steps(1);
    assert!(h.state().sweep.is_running(), "the new sweep started");
    assert!(h.query_by_label_contains("updating…: the map shown is of the previous sweep").is_some());
    h.get_by_label("Cancel").click();
    h.run_steps(3);
    assert!(!h.state().sweep.is_running());
    assert_eq!(h.state().sweep.result().map(|r| &r.values), Some(&values), "the last complete map stays");
    assert!(h.query_by_label_contains("Sweep cancelled").is_some(), "and the view says so");
}

#[test]
fn pause_stops_the_cursor_at_once() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .with_step_dt(0.05)
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(
            |ui, app: &mut SvmeApp| app.ui_root(ui),
            SvmeApp::new(Settings { view: View::Tracks, cursor_s: 0.0, ..Settings::default() }),
        );
    h.run_steps(2);
    h.get_by_label("▶ Play").click();
    h.run_steps(6);
    let playing_at = h.state().settings.cursor_s;
    assert!(playing_at > 0.0, "the cursor moves while playing");
    h.get_by_label("■ Pause").click();
    h.run_steps(1);
    let paused_at = h.state().settings.cursor_s;
    h.run_steps(10);
    assert_eq!(h.state().settings.cursor_s, paused_at, "one click pauses: the cursor stays");
    assert!(h.query_by_label("▶ Play").is_some());
    // The readout is of the cursor's own sample (no frame ahead of the field).
    let k = (paused_at * h.state().results.scenario.rate_hz + 1e-9).floor() as usize;
    let t_k = h.state().results.scenario.t_s(k.max(1));
    assert!(h.query_by_label_contains(&format!("at t = {t_k:.3} s")).is_some(), "readout at {t_k:.3} s");
}

#[test]
fn coinciding_estimators_are_named_together() {
    // Tour step 2: the recursive filter is the fixed sample computed sample by sample.
    let mut app = SvmeApp::new(Settings::default());
    app.tour.go(1, &mut app.settings);
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), app);
    h.run_steps(3);
    assert!(
        h.query_by_label_contains("recursive = fixed sample (rings)").is_some(),
        "the legend names the coinciding pair"
    );
    assert!(h.query_by_label_contains("memory-limited = ").is_none(), "the memory-limited filter departs");
}

#[test]
fn calibration_switched_off_and_on_comes_back_as_it_was() {
    let mut st = Settings::default();
    st.scenario.estimators.calibration = Some(svme_lab::model::Calibration { rate_hz: 0.5, sigma: 0.07 });
    let mut h = harness(st);
    h.get_by_label("Calibration measurements").click();
    h.run_steps(2);
    assert_eq!(h.state().settings.scenario.estimators.calibration, None, "off: the scenario has none");
    h.get_by_label("Calibration measurements").click();
    h.run_steps(2);
    let cal = h.state().settings.scenario.estimators.calibration.expect("on again");
    assert_eq!((cal.rate_hz, cal.sigma), (0.5, 0.07), "the values it had");
}

#[test]
fn a_language_switch_refits_and_keeps_the_data() {
    let mut h = harness(Settings { mc_runs: 0, ..Settings::default() });
    let want = max_total_velocity(h.state());
    h.state_mut().settings.lang = svme_lab::app::i18n::Lang::Uk;
    h.run_steps(3);
    let b = y_bounds(&h, "errors-vel");
    assert!(b[1] >= want && b[0] <= 0.0, "the velocity plot holds its data after the switch: {b:?}");
}

#[test]
fn a_store_of_before_the_typed_sweep_and_radar_settings_loads_unchanged() {
    // The store's form of the last release: the sweep's axes beside its levels as typed,
    // the radar's estimator as `ellipse_kind` and its cursor always set.
    let old = r#"{"sweep": {"x": {"param": "Noise", "lo": 1.0, "hi": 5.0, "scale": "Linear", "n": 7},
        "y": {"param": "Rate", "lo": 0.5, "hi": 50.0, "scale": "Log", "n": 9},
        "metric": "TotalRmsVel", "estimator": "kalman", "levels": "0.01, 0.05", "log_colour": false},
        "radar": {"scenario": {}, "ellipse_kind": "consider", "cursor_s": 42.0, "runs": 120}}"#;
    let s = Settings::from_json(old).expect("loads");
    let sw = &s.sweep.study;
    assert_eq!((sw.x.param, sw.x.lo, sw.x.hi, sw.x.n), (svme_lab::analysis::sweep::SweepParam::Noise, 1.0, 5.0, 7));
    assert_eq!((sw.y.n, sw.estimator), (9, svme_lab::estimate::EstimatorKind::Kalman));
    assert_eq!(sw.levels, [0.01, 0.05]);
    assert!(!s.sweep.log_colour);
    assert_eq!(s.radar.estimator, svme_lab::estimate::EstimatorKind::Consider);
    assert_eq!((s.radar.cursor_s, s.radar.runs), (Some(42.0), 120));
    // And today's form round-trips.
    assert_eq!(Settings::from_json(&s.to_json()).expect("loads"), s);
    // The study file the app saves holds the same sweep and radar, by value.
    let study = s.to_study();
    assert_eq!((&study.sweep, &study.radar), (&s.sweep.study, &s.radar));
}
