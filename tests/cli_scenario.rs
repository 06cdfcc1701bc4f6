//! `--scenario FILE.json` on the command line, and numbers of any form in the numeric
//! flags; run as a process.

use std::path::PathBuf;
use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_svme-lab")).args(args).output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// Writes `text` to a file of its own in the test's temporary folder.
fn file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("svme-cli-scenario-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write");
    path
}

fn ok(args: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    out
}

/// The file the app saved before study files (see tests/study.rs).
const SAVED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/scenario_saved_by_app.json");

/// The flags that say what the saved file says.
const SAVED_AS_FLAGS: [&str; 22] = [
    "--tn",
    "45",
    "--sigma-am",
    "2.5",
    "--rate",
    "4",
    "--noise",
    "0.3",
    "--t-max",
    "90",
    "--u0",
    "0",
    "--u-dot",
    "0.2",
    "--shape",
    "linear",
    "--q",
    "0.01",
    "--n-max",
    "50",
    "--seed",
    "7",
];

fn with(base: &[&str], more: &[&str]) -> Vec<String> {
    base.iter().chain(more).map(|s| (*s).to_owned()).collect()
}

fn ok_owned(args: &[String]) -> String {
    ok(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

#[test]
fn a_saved_scenario_gives_the_same_csv_as_its_flags() {
    let cal = ["--cal-rate", "0.5", "--cal-noise", "0.1"];
    for cmd in [&["curves", "--method", "augmented", "--every", "9"][..], &["mc", "--runs", "40", "--every", "30"][..]]
    {
        let from_file = ok(&with(cmd, &["--scenario", SAVED]).iter().map(String::as_str).collect::<Vec<_>>());
        let mut flags = with(cmd, &SAVED_AS_FLAGS);
        flags.extend(cal.iter().map(|s| (*s).to_owned()));
        assert_eq!(from_file, ok_owned(&flags), "{cmd:?}");
    }
    // Flags beside the file override it.
    let over = ok(&["curves", "--method", "ls", "--scenario", SAVED, "--tn", "20", "--rate", "2"]);
    let mut flags = with(&["curves", "--method", "ls"], &SAVED_AS_FLAGS);
    flags.extend(cal.iter().map(|s| (*s).to_owned()));
    flags[4] = "20".to_owned();
    flags[8] = "2".to_owned();
    assert_eq!(&flags[3..5], ["--tn", "20"]);
    assert_eq!(&flags[11..13], ["--t-max", "90"], "the file's own tracking time stays (its t_max_s ≠ tn_s)");
    assert_eq!(over, ok_owned(&flags));
}

#[test]
fn a_study_file_carries_the_sweep_the_runs_and_the_plan() {
    let study = r#"{
        "scenario": {"tn_s": 20, "t_max_s": 20, "rate_hz": 2, "sigma_n": 0.5},
        "mc": {"runs": 30},
        "sweep": {"x": "tn:5..50:log:4", "y": "noise:0..1:lin:3", "metric": "svme_rms_pos", "estimator": "ls"},
        "radar": {"scenario": {"speed_mps": 200, "t_max_s": 30, "seed": 4}, "cursor_s": 10, "runs": 20, "tracks": 2,
                  "estimator": "kalman"}
    }"#;
    let path = file("study.json", study);
    let p = path.to_str().expect("utf-8");
    let base = ["--tn", "20", "--rate", "2", "--noise", "0.5"];
    assert_eq!(
        ok(&["sweep", "--scenario", p]),
        ok_owned(&with(
            &[
                "sweep",
                "--x",
                "tn:5..50:log:4",
                "--y",
                "noise:0..1:lin:3",
                "--metric",
                "svme_rms_pos",
                "--estimator",
                "ls"
            ],
            &base
        ))
    );
    // --y overrides the file's axis; the sweep's Tn axis still sets the tracking time (the file has t_max_s = tn_s).
    assert_eq!(
        ok(&["sweep", "--scenario", p, "--y", "rate:1..4:lin:2"]),
        ok_owned(&with(
            &[
                "sweep",
                "--x",
                "tn:5..50:log:4",
                "--y",
                "rate:1..4:lin:2",
                "--metric",
                "svme_rms_pos",
                "--estimator",
                "ls"
            ],
            &base
        ))
    );
    assert_eq!(
        ok(&["mc", "--scenario", p, "--every", "10"]),
        ok_owned(&with(&["mc", "--runs", "30", "--every", "10"], &base))
    );
    let plan_flags =
        ["plan", "--speed", "200", "--t-max", "30", "--seed", "4", "--cursor", "10", "--runs", "20", "--tracks", "2"];
    assert_eq!(ok(&["plan", "--scenario", p]), ok_owned(&with(&plan_flags, &["--estimator", "kalman"])));
    let mut five = with(&plan_flags, &["--estimator", "kalman"]);
    five[10] = "5".to_owned();
    assert_eq!(five[9], "--runs");
    assert_eq!(ok(&["plan", "--scenario", p, "--runs", "5"]), ok_owned(&five));
}

#[test]
fn a_bad_file_gives_one_line_naming_the_field_exit_2_and_no_stdout() {
    let cases = [
        ("unknown.json", r#"{"tn_s": 60, "colour": "red"}"#, "unknown field `colour`"),
        ("type.json", r#"{"scenario": {"rate_hz": "fast"}}"#, "scenario.rate_hz: invalid type"),
        (
            "range.json",
            r#"{"radar": {"scenario": {"speed_mps": 2e4}}}"#,
            "radar.scenario.speed_mps = 20000: must be between 0 and 1e4 m/s",
        ),
        ("plain.json", r#"{"tn_s": -3}"#, "tn_s = -3: must be between 0.001 s and 1e7 s"),
        ("text.json", "tn = 60", "(file): not JSON"),
    ];
    for (name, text, want) in cases {
        let path = file(name, text);
        for cmd in ["curves", "mc", "sweep", "plan"] {
            let (code, out, err) = run(&[cmd, "--scenario", path.to_str().expect("utf-8")]);
            assert_eq!(code, 2, "{cmd} {name}");
            assert!(out.is_empty(), "{cmd} {name}: no stdout");
            assert_eq!(err.lines().count(), 1, "{cmd} {name}: {err}");
            assert!(err.contains(want) && err.contains(name), "{cmd} {name}: {err}");
        }
    }
    let (code, out, err) = run(&["curves", "--scenario", "/nonexistent/study.json"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(err.starts_with("error: --scenario '/nonexistent/study.json': cannot read the file"), "{err}");
    // A flag out of range beside a good file is named as the flag.
    let (code, _, err) = run(&["curves", "--scenario", SAVED, "--rate", "-2"]);
    assert_eq!(code, 2);
    assert_eq!(err.trim(), "error: --rate = -2: must be between 0.001 Hz and 1e5 Hz");
}

#[test]
fn numeric_flags_take_any_number_a_user_types() {
    // Accepted and used: a small negative rate of the coordinate, an exponent with a sign.
    let a = ok(&["plan", "--x0", "-1.5e+4", "--runs", "0", "--tracks", "0"]);
    let truth0 = a.lines().nth(1).expect("first row");
    assert_eq!(truth0, "truth,0,-15000,40000");
    // A heading of −0.5°: the target moves north and slightly west; at t = 1 s, 250 m along the course.
    let b = ok(&["plan", "--heading", "-.5", "--runs", "0", "--tracks", "0"]);
    let t1: Vec<f64> =
        b.lines().nth(2).expect("second row").split(',').skip(1).map(|x| x.parse().expect("number")).collect();
    let h = (-0.5f64).to_radians();
    assert!((t1[1] - (30_000.0 + 250.0 * h.sin())).abs() < 1e-9 && (t1[2] - (40_000.0 + 250.0 * h.cos())).abs() < 1e-9);
    assert_eq!(ok(&["curves", "--u-dot", "-1e-3"]), ok(&["curves", "--u-dot=-0.001"]));
    // Accepted by the parser, then range-checked by name.
    for (args, want) in [
        (&["curves", "--tn", "-inf"][..], "error: --tn = -inf: must be between 0.001 s and 1e7 s"),
        (
            &["curves", "--noise", "-1e-3"][..],
            "error: --noise = -0.001: must be 0 or between 1e-100 and 1e9 u (smaller σ² underflow double precision)",
        ),
        (&["plan", "--heading", "-400.5"][..], "error: --heading = -400.5: must be between −360° and 360°"),
        (&["mc", "--q", "NaN"][..], "error: --q = NaN: must be between 0 and 1e12 u²/s³ and ≤ 1e100 × sigma_n²"),
    ] {
        let (code, out, err) = run(args);
        assert_eq!((code, out.as_str()), (2, ""), "{args:?}");
        assert_eq!(err.trim(), want, "{args:?}");
    }
}

#[test]
fn a_too_short_tracking_time_names_the_flag_the_user_gave() {
    // (The closed forms need no sample rate, so an estimator's exact curves.)
    let (code, _, err) = run(&["curves", "--method", "recursive", "--tn", "0.001"]);
    assert_eq!(code, 2);
    assert!(err.starts_with("error: --t-max (default: --tn) = 0.001: must span at least two samples"), "{err}");
    let (_, _, err) = run(&["curves", "--method", "recursive", "--tn", "60", "--t-max", "0.01"]);
    assert!(err.starts_with("error: --t-max = 0.01: must span at least two samples"), "{err}");
}
