//! Study files: the format, the loading of plain scenario files, and the messages.

use svme_lab::EstimatorKind;
use svme_lab::analysis::sweep::{AxisScale, Metric, SweepAxis, SweepParam};
use svme_lab::model::{Calibration, Scenario, SvmeModel};
use svme_lab::study::flags::{PlanFlags, ScenarioFlags};
use svme_lab::study::{FileKind, PlanSettings, Study, SweepSettings};

/// Written by `Scenario::to_json()` of the app before study files (commit ae4b078): a
/// file saved by the app's "Save scenario" then.
const SAVED_BY_APP: &str = include_str!("data/scenario_saved_by_app.json");

#[test]
fn a_scenario_saved_by_the_app_loads_to_the_same_scenario() {
    let want = {
        let mut s = Scenario {
            tn_s: 45.0,
            sigma_am: 2.5,
            rate_hz: 4.0,
            sigma_n: 0.3,
            t_max_s: 90.0,
            u0: 0.0,
            u_dot: 0.2,
            svme: SvmeModel::Linear,
            seed: 7,
            ..Scenario::default()
        };
        s.estimators.q = 0.01;
        s.estimators.n_max = 50;
        s.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.1 });
        s
    };
    let (study, kind) = Study::from_json_kind(SAVED_BY_APP).expect("loads");
    assert_eq!(kind, FileKind::Scenario);
    assert_eq!(study.scenario, want);
    assert_eq!(study.radar, PlanSettings::default(), "the rest at the defaults");
    assert_eq!(study.sweep, SweepSettings::default());
    assert_eq!(Scenario::from_json(SAVED_BY_APP).expect("still a scenario"), want);
}

fn custom() -> Study {
    let mut st = Study::default();
    st.scenario.tn_s = 30.0;
    st.scenario.t_max_s = 30.0;
    st.scenario.seed = 99;
    st.estimators = vec![EstimatorKind::Kalman, EstimatorKind::MemoryLimited];
    st.mc.runs = 123;
    st.radar.scenario.speed_mps = 300.0;
    st.radar.cursor_s = Some(12.5);
    st.radar.runs = 40;
    st.radar.tracks = 2;
    st.radar.estimator = EstimatorKind::Consider;
    st.sweep = SweepSettings {
        x: SweepAxis { param: SweepParam::Noise, lo: 0.0, hi: 2.0, scale: AxisScale::Linear, n: 5 },
        y: SweepAxis { param: SweepParam::Q, lo: 1e-4, hi: 1.0, scale: AxisScale::Log, n: 7 },
        metric: Metric::MeanNees,
        estimator: EstimatorKind::Augmented,
        levels: vec![1.5, 2.0, 0.1],
    };
    st
}

#[test]
fn a_study_round_trips_and_uses_the_command_line_names() {
    let st = custom();
    let text = st.to_json();
    assert_eq!(Study::from_json_kind(&text).expect("loads"), (st, FileKind::Study));
    let v: serde_json::Value = serde_json::from_str(&text).expect("json");
    assert_eq!(v["estimators"], serde_json::json!(["kalman", "memory"]));
    assert_eq!(v["sweep"]["x"], "noise:0..2:lin:5");
    assert_eq!(v["sweep"]["metric"], "mean_nees");
    assert_eq!(v["radar"]["estimator"], "consider");
}

#[test]
fn a_hand_written_study_takes_defaults_for_what_it_omits() {
    let st = Study::from_json(r#"{"scenario": {"tn_s": 20, "t_max_s": 20}, "sweep": {"x": "noise:1..5:lin:3"}}"#)
        .expect("loads");
    assert_eq!(st.scenario.tn_s, 20.0);
    assert_eq!(st.scenario.rate_hz, 10.0);
    assert_eq!(st.sweep.x, SweepAxis { param: SweepParam::Noise, lo: 1.0, hi: 5.0, scale: AxisScale::Linear, n: 3 });
    assert_eq!(st.sweep.y.param, SweepParam::Rate, "the default y");
    // x and y both sweep the rate: that is named.
    let err = Study::from_json(r#"{"sweep": {"x": "rate:1..5:lin:3", "y": "rate:1..9:lin:3"}}"#).expect_err("same");
    assert_eq!(err.field, "sweep.y");
    assert!(err.to_string().contains("choose two different parameters"), "{err}");
}

fn error_of(text: &str) -> String {
    Study::from_json(text).expect_err(text).to_string()
}

#[test]
fn bad_files_name_the_field_and_its_range() {
    let cases = [
        (r#"{"scenario": {"tn_z": 1}}"#, "scenario"),
        (r#"{"tn_z": 1}"#, "unknown field `tn_z`"),
        (r#"{"radar": {"scenario": {"speed_mps": "fast"}}}"#, "radar.scenario.speed_mps: invalid type"),
        (
            r#"{"radar": {"scenario": {"speed_mps": -1}}}"#,
            "radar.scenario.speed_mps = -1: must be between 0 and 1e4 m/s",
        ),
        (r#"{"scenario": {"rate_hz": 0}}"#, "scenario.rate_hz = 0: must be between 0.001 Hz and 1e5 Hz"),
        (r#"{"rate_hz": 0}"#, "rate_hz = 0: must be between 0.001 Hz and 1e5 Hz"),
        (r#"{"scenario": {"estimators": {"q": -1}}}"#, "scenario.estimators.q = -1: must be between 0 and 1e12"),
        (r#"{"estimators": {"n_max": 1}}"#, "estimators.n_max = 1: must be a whole number between 2 and 1e9"),
        (
            r#"{"estimators": {"calibration": {"rate_hz": 0.1, "sigma": 0}}}"#,
            "estimators.calibration.sigma = 0: must be between 1e-100 and 1e9 u",
        ),
        (r#"{"radar": {"cursor_s": 61}}"#, "radar.cursor_s = 61: must be > 0 s and ≤ radar.scenario.t_max_s (60 s)"),
        (r#"{"radar": {"runs": 100001}}"#, "radar.runs = 100001: must be between 0 and 100,000"),
        (r#"{"radar": {"tracks": 101}}"#, "radar.tracks = 101: must be between 0 and 100"),
        (r#"{"radar": {"estimator": "best"}}"#, "radar.estimator: unknown estimator 'best'"),
        (r#"{"mc": {"runs": 1000001}}"#, "mc.runs = 1000001: must be between 0 and 1,000,000"),
        (r#"{"mc": {"runs": -1}}"#, "mc.runs: invalid value"),
        (r#"{"estimators": ["ls", "ls"]}"#, "estimators[1] = ls: each estimator may appear once"),
        (r#"{"estimators": ["ls", "magic"]}"#, "estimators: unknown estimator 'magic'"),
        (r#"{"sweep": {"x": "tn:10..1:log:5"}}"#, "sweep.x: 'tn:10..1:log:5': range 10..1: lo must be below hi"),
        (r#"{"sweep": {"metric": "speed"}}"#, "sweep.metric: unknown metric 'speed'"),
        (r#"{"sweep": {"levels": [1,2,3,4,5,6,7,8,9]}}"#, "sweep.levels = 9 levels: at most 8 levels"),
        (r#"{"sweep": {"x": "tn:1..10:log:600", "y": "rate:1..10:log:600"}}"#, "at most 250000 grid points"),
        ("[1, 2]", "(file): must be a JSON object"),
        ("{\"tn_s\": ", "(file): not JSON"),
        ("", "(file): not JSON"),
    ];
    for (text, want) in cases {
        let got = error_of(text);
        assert!(got.contains(want), "{text}: got '{got}', want '{want}'");
        assert!(!got.contains('\n'), "one line: {got}");
    }
}

#[test]
fn flags_override_the_file_and_t_max_follows_tn_only_where_the_file_does() {
    let st = Study::from_json(r#"{"scenario": {"tn_s": 30, "t_max_s": 30, "rate_hz": 2}}"#).expect("loads");
    let flags = ScenarioFlags { tn: Some(50.0), ..ScenarioFlags::default() };
    let r = flags.resolve(Some(&st)).expect("valid");
    assert_eq!((r.scenario.tn_s, r.scenario.t_max_s, r.scenario.rate_hz), (50.0, 50.0, 2.0));
    assert!(r.t_max_follows_tn);
    let st = Study::from_json(r#"{"scenario": {"tn_s": 30, "t_max_s": 90}}"#).expect("loads");
    let r = flags.resolve(Some(&st)).expect("valid");
    assert_eq!((r.scenario.tn_s, r.scenario.t_max_s), (50.0, 90.0), "the file's own tracking time");
    assert!(!r.t_max_follows_tn);
    // Without a file: today's CLI rules.
    let r = ScenarioFlags::default().resolve(None).expect("valid");
    assert_eq!(r.scenario, Scenario::default());
    // Calibration: --cal-noise alone changes the file's calibration, --cal-rate turns it on.
    let st = Study::from_json(SAVED_BY_APP).expect("loads");
    let r = ScenarioFlags { cal_noise: Some(0.05), ..ScenarioFlags::default() }.resolve(Some(&st)).expect("valid");
    assert_eq!(r.scenario.estimators.calibration, Some(Calibration { rate_hz: 0.5, sigma: 0.05 }));
    let r = ScenarioFlags { cal_rate: Some(2.0), ..ScenarioFlags::default() }.resolve(None).expect("valid");
    assert_eq!(r.scenario.estimators.calibration, Some(Calibration { rate_hz: 2.0, sigma: 0.2 }));
}

#[test]
fn messages_name_where_a_value_came_from() {
    let e = ScenarioFlags { tn: Some(0.001), ..ScenarioFlags::default() }.resolve(None).expect_err("too short");
    assert!(e.starts_with("--t-max (default: --tn) = 0.001:"), "{e}");
    let e = ScenarioFlags { tn: Some(0.001), t_max: Some(0.001), ..ScenarioFlags::default() }
        .resolve(None)
        .expect_err("too short");
    assert!(e.starts_with("--t-max = 0.001:"), "{e}");
    let st = Study::from_json(r#"{"scenario": {"tn_s": 30, "t_max_s": 90}}"#).expect("loads");
    let e = ScenarioFlags { rate: Some(1e5), ..ScenarioFlags::default() }.resolve(Some(&st)).expect_err("too many");
    assert!(e.starts_with("--t-max (from the scenario file) = 90:"), "{e}");
    let st = Study::from_json(r#"{"radar": {"cursor_s": 50}}"#).expect("loads");
    let e = PlanFlags { t_max: Some(30.0), ..PlanFlags::default() }.resolve(Some(&st)).expect_err("cursor");
    assert_eq!(e, "--cursor (from the scenario file) = 50: must be > 0 s and ≤ --t-max (30 s)");
}

#[test]
fn rows_of_a_sweep_are_the_whole_sweeps_rows() {
    use svme_lab::analysis::sweep::sweep;
    use svme_lab::study::run::{SweepFlags, sweep_rows, sweep_spec};
    let base = ScenarioFlags { noise: Some(0.2), ..ScenarioFlags::default() }.resolve(None).expect("valid");
    let flags = SweepFlags {
        x: Some("tn:10..60:log:5".to_owned()),
        y: Some("rate:1..8:log:4".to_owned()),
        metric: Some("mean_nees".to_owned()),
        estimator: Some("kalman".to_owned()),
    };
    let spec = sweep_spec(&base, &flags, None).expect("valid");
    let whole = sweep(spec.clone()).expect("runs").values;
    let mut parts = sweep_rows(&spec, 0..1);
    parts.extend(sweep_rows(&spec, 1..4));
    assert_eq!(parts.len(), whole.len());
    assert!(parts.iter().zip(&whole).all(|(a, b)| a.to_bits() == b.to_bits()));
    assert!(sweep_rows(&spec, 3..9).len() == 5, "rows past the end are left out");
}
