//! The command line's limits and the conditioning monitor's output (issue 14), run as a process.

use std::io::{BufRead as _, BufReader};
use std::process::{Command, Stdio};

use svme_lab::analysis::csv::curves_csv;
use svme_lab::analysis::exact::exact_curves;
use svme_lab::{EstimatorKind, Scenario};

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_svme-lab")).args(args).output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn column(out: &str, name: &str) -> Vec<String> {
    let mut lines = out.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let i = header.iter().position(|h| *h == name).expect(name);
    lines.map(|l| l.split(',').nth(i).expect("cell").to_owned()).collect()
}

#[test]
fn curves_add_a_reliable_column_after_the_unchanged_columns() {
    let (code, out, err) =
        run(&["curves", "--method", "consider", "--sigma-am", "70", "--noise", "0.3", "--u0", "0", "--u-dot", "0.2"]);
    assert_eq!(code, 0, "{err}");
    // One warning line naming the estimator, the stretch of time and σ_am/σ_n.
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("unstable")
            && err.contains("Consider")
            && err.contains("σ_am/σ_n = 233.3")
            && err.contains("from t = "),
        "{err}"
    );
    let flags = column(&out, "reliable");
    assert!(flags.iter().any(|f| f == "0") && flags.iter().any(|f| f == "1"));
    // The existing columns are byte-identical to the library's curves file.
    let s = Scenario { sigma_am: 70.0, sigma_n: 0.3, u0: 0.0, u_dot: 0.2, ..Scenario::default() };
    let library = curves_csv(&exact_curves(&s, EstimatorKind::Consider), 1);
    let stripped: String = out.lines().map(|l| format!("{}\n", l.rsplit_once(',').expect("flag").0)).collect();
    assert_eq!(stripped, library);
}

#[test]
fn no_warning_at_the_defaults() {
    for method in ["ls", "recursive", "memory", "kalman", "augmented", "consider"] {
        for extra in [&[][..], &["--noise", "0.3", "--u0", "0", "--u-dot", "0.2"][..]] {
            let mut args = vec!["curves", "--method", method];
            args.extend_from_slice(extra);
            let (code, out, err) = run(&args);
            assert_eq!(code, 0, "{err}");
            assert!(err.is_empty(), "{method}: {err}");
            assert!(column(&out, "reliable").iter().all(|f| f == "1"), "{method}");
        }
    }
}

#[test]
fn mc_and_sweep_flag_what_rounding_decides() {
    let (code, out, err) =
        run(&["mc", "--estimator", "consider", "--sigma-am", "70", "--noise", "0.3", "--runs", "20", "--every", "10"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("unstable"), "{err}");
    assert!(column(&out, "reliable").iter().any(|f| f == "0"));
    let (code, out, err) = run(&[
        "sweep",
        "--x",
        "sigma-am:1..300:log:4",
        "--y",
        "rate:5..10:lin:2",
        "--noise",
        "1",
        "--estimator",
        "consider",
        "--metric",
        "total_rms_pos",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("unstable") && err.contains("grid points"), "{err}");
    let flags = column(&out, "reliable");
    let xs = column(&out, "x");
    // σ_am = 1 is fine, σ_am = 300 (σ_am/σ_n = 300) is not.
    for (x, f) in xs.iter().zip(&flags) {
        let x: f64 = x.parse().expect("x");
        if x <= 1.0 + 1e-9 {
            assert_eq!(f, "1", "σ_am = {x}");
        }
        if x >= 299.0 {
            assert_eq!(f, "0", "σ_am = {x}");
        }
    }
}

#[test]
fn closed_forms_need_no_sample_rate() {
    for method in ["continuous", "printed"] {
        let (code, out, err) = run(&["curves", "--method", method, "--t-max", "0.000006", "--points", "3"]);
        assert_eq!(code, 0, "{method}: {err}");
        assert_eq!(out.lines().count(), 4, "{out}");
        assert!(!out.contains("NaN"));
    }
    // The discrete methods still need two samples, and say so.
    let (code, _, err) = run(&["curves", "--method", "recursive", "--t-max", "0.000006"]);
    assert_eq!(code, 2);
    assert!(err.contains("--t-max") && err.contains("two samples"), "{err}");
}

#[test]
fn curves_stream_past_the_old_two_million_sample_cap() {
    // 2.1 million samples (the old cap was 2 million), written every 500,000th.
    let (code, out, err) =
        run(&["curves", "--method", "recursive", "--rate", "1000", "--tn", "2100", "--every", "500000"]);
    assert_eq!(code, 0, "{err}");
    let t = column(&out, "t");
    assert_eq!(t.len(), 6, "{out}");
    assert_eq!(t.last().map(String::as_str), Some("2100"));
    // The Monte Carlo streams its tracks too: only its output rows are capped.
    let (code, out, err) =
        run(&["mc", "--rate", "1000", "--tn", "2100", "--every", "500000", "--runs", "3", "--noise", "1"]);
    assert_eq!(code, 0, "{err}");
    let t = column(&out, "t");
    assert_eq!(t.len(), 6, "{out}");
    assert_eq!(t.last().map(String::as_str), Some("2100"));
    let (code, _, err) = run(&["mc", "--rate", "1000", "--tn", "3600", "--runs", "2"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--every = 1") && err.contains("2,000,000") && err.contains("--every 2 or more fits"),
        "{err}"
    );
    // A command that holds the track in memory says what would fit.
    let (code, _, err) =
        run(&["sweep", "--x", "noise:0.1..1:lin:2", "--y", "sigma-am:0.5..1:lin:2", "--rate", "1000", "--tn", "3600"]);
    assert_eq!(code, 2);
    assert!(err.contains("--t-max") && err.contains("≤ 2000 s") && err.contains("curves"), "{err}");
    let (code, _, err) = run(&["mc", "--runs", "1000000", "--rate", "1000", "--tn", "600"]);
    assert_eq!(code, 2);
    assert!(err.contains("--runs"), "{err}");
}

#[test]
fn tiny_sigma_is_refused_by_name_or_computed_without_nan() {
    let refused: &[(&[&str], &str)] = &[
        (&["curves", "--noise", "1e-162", "--sigma-am", "0", "--method", "kalman"], "--noise"),
        (&["curves", "--sigma-am", "5e-324", "--noise", "5e-324", "--method", "augmented"], "--sigma-am"),
        (&["mc", "--noise", "1e-200", "--sigma-am", "0", "--runs", "10"], "--noise"),
        (&["plan", "--range-noise", "1e-200", "--range-sigma-am", "0"], "--range-noise"),
        (
            &["sweep", "--noise", "1e-200", "--sigma-am", "0", "--x", "tn:10..600:log:4", "--y", "rate:1..10:lin:3"],
            "--noise",
        ),
    ];
    for (args, flag) in refused {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty());
        assert!(err.contains(flag) && err.contains("1e-100"), "{args:?}: {err}");
    }
    // At the bound every command computes, and no NaN is printed.
    let mut accepted: Vec<Vec<&str>> = Vec::new();
    for m in ["ls", "recursive", "memory", "kalman", "augmented", "consider"] {
        accepted.push(vec!["curves", "--noise", "1e-100", "--sigma-am", "0", "--method", m]);
        accepted.push(vec!["curves", "--noise", "1e-100", "--sigma-am", "1e-100", "--method", m, "--q", "1e-250"]);
    }
    accepted.push(vec!["mc", "--noise", "1e-100", "--sigma-am", "0", "--runs", "10"]);
    accepted.push(vec!["mc", "--noise", "1e-100", "--sigma-am", "1e-100", "--runs", "10", "--estimator", "augmented"]);
    accepted.push(vec!["plan", "--range-noise", "1e-100", "--range-sigma-am", "0", "--runs", "20"]);
    for metric in ["total_rms_vel", "mean_nees", "augmented_gain_pos"] {
        accepted.push(vec![
            "sweep",
            "--noise",
            "1e-100",
            "--sigma-am",
            "0",
            "--x",
            "tn:10..600:log:3",
            "--y",
            "rate:1..10:lin:2",
            "--metric",
            metric,
            "--estimator",
            "augmented",
        ]);
    }
    for args in &accepted {
        let (code, out, err) = run(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        assert!(!out.contains("NaN") && !out.contains("inf"), "{args:?}");
    }
}

#[test]
fn a_closed_pipe_ends_quietly() {
    for args in [
        &["curves", "--method", "recursive", "--rate", "1000", "--tn", "600"][..],
        &["curves", "--points", "1000000"][..],
        &["mc", "--runs", "10", "--rate", "100"][..],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_svme-lab"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawns");
        let mut first = String::new();
        BufReader::new(child.stdout.take().expect("stdout")).read_line(&mut first).expect("a line");
        // The reader is dropped here: the pipe is closed, as `| head -1` does.
        let out = child.wait_with_output().expect("waits");
        assert!(first.starts_with("t,"), "{first}");
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        assert!(out.stderr.is_empty(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    }
}

#[test]
fn numbers_in_errors_are_short() {
    let (code, _, err) = run(&["sweep", "--x", "noise:1e-300..1:log:3", "--y", "rate:1..2:lin:3"]);
    assert_eq!(code, 2);
    assert!(err.contains("1e-300") && err.len() < 300, "{err}");
    let (code, _, err) = run(&["curves", "--noise", "1e-300"]);
    assert_eq!(code, 2);
    assert!(err.contains("--noise = 1e-300"), "{err}");
}

/// A comparison metric's value comes from the plain Kalman and the bias-augmented filter,
/// whatever `--estimator` says: its `reliable` flag and warning are theirs (the
/// augmented recursion is decided by rounding from σ_am/σ_n ~ 1e3, the growing-memory
/// filter of the default `--estimator` never is).
#[test]
fn a_comparison_sweep_flags_the_filters_it_compares() {
    let (code, out, err) = run(&[
        "sweep",
        "--x",
        "sigma-am:1..3000:log:3",
        "--y",
        "rate:5..10:lin:2",
        "--noise",
        "1",
        "--metric",
        "augmented_gain_vel",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("Bias-augmented") && err.contains("grid points"), "{err}");
    let flags = column(&out, "reliable");
    let xs = column(&out, "x");
    assert_eq!(flags.len(), 6);
    // σ_am = 1 is fine for both filters; σ_am = 3000 is not for the augmented one.
    for (x, f) in xs.iter().zip(&flags) {
        let x: f64 = x.parse().expect("x");
        if x < 2.0 {
            assert_eq!(f, "1", "σ_am = {x}");
        }
        if x > 2999.0 {
            assert_eq!(f, "0", "σ_am = {x}");
        }
    }
    assert!(flags.iter().any(|f| f == "0"));
}
