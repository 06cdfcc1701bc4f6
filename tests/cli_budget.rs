//! `svme-lab budget` and `--source`, run as a process: the CSV's form, its numbers against
//! the library (computed on their own), and the messages that name the flag.

use std::process::Command;

use svme_lab::analysis::exact::exact_end_point;
use svme_lab::estimate::EstimatorKind;
use svme_lab::model::{Scenario, Source, SourceModel};

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_svme-lab")).args(args).output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

const SOURCES: [&str; 8] = [
    "--source",
    "align:constant:60:2",
    "--source",
    "drift:linear:60:1",
    "--source",
    "multipath:sine-phase:20:0.5",
    "--source",
    "tropo:gauss-markov:30:0.7:unmodelled",
];

#[test]
fn budget_rows_shares_and_totals() {
    let mut args = vec!["budget"];
    args.extend(SOURCES);
    args.extend(["--noise", "0.3", "--rate", "2", "--estimator", "kalman", "--estimator", "augmented"]);
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("source,estimator,pos_rms,vel_rms,pos_share,vel_share,pos_rms_without,vel_rms_without")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 12);
    let names: Vec<&str> = rows.iter().take(6).map(|r| r[0]).collect();
    assert_eq!(names, ["align", "drift", "multipath", "tropo", "noise", "total"]);
    // The same scenario built in the library; its total from the exact end point.
    let mut s = Scenario { sigma_n: 0.3, rate_hz: 2.0, t_max_s: 60.0, ..Scenario::default() };
    s.set_sources(vec![
        Source::new("align", SourceModel::Constant, 60.0, 2.0),
        Source::new("drift", SourceModel::Linear, 60.0, 1.0),
        Source::new("multipath", SourceModel::SinePhase, 20.0, 0.5),
        Source::new("tropo", SourceModel::GaussMarkov, 30.0, 0.7).unmodelled(),
    ]);
    for (block, kind) in rows.chunks(6).zip([EstimatorKind::Kalman, EstimatorKind::Augmented]) {
        assert!(block.iter().all(|r| r[1] == kind.name()));
        let num = |r: &[&str], i: usize| r[i].parse::<f64>().expect("number");
        let (sp, sv) = block[..5].iter().fold((0.0, 0.0), |(a, b), r| (a + num(r, 4), b + num(r, 5)));
        assert!((sp - 1.0).abs() < 1e-12 && (sv - 1.0).abs() < 1e-12);
        let total = exact_end_point(&s, kind).expect("point").total_psin();
        assert!((num(&block[5], 2) - total.p11.sqrt()).abs() <= 1e-12 * total.p11.sqrt(), "{kind:?}");
        assert!((num(&block[5], 3) - total.p22.sqrt()).abs() <= 1e-12 * total.p22.sqrt(), "{kind:?}");
        assert_eq!(block[5][6], "NaN");
    }
}

#[test]
fn budget_at_a_time_and_without_sources_is_todays_default() {
    // No --source: the single source of --shape/--tn/--sigma-am, named `svme`.
    let (code, out, err) = run(&["budget", "--noise", "0.2", "--t", "30", "--estimator", "ls"]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<&str> = out.lines().skip(1).collect();
    assert_eq!(rows.len(), 3);
    assert!(rows[0].starts_with("svme,ls,") && rows[1].starts_with("noise,ls,") && rows[2].starts_with("total,ls,"));
    let s = Scenario { sigma_n: 0.2, t_max_s: 30.0, ..Scenario::default() };
    let p = exact_end_point(&s, EstimatorKind::FixedSample).expect("point");
    let pos: f64 = rows[0].split(',').nth(2).expect("pos").parse().expect("number");
    assert_eq!(pos, p.svme_psin.p11.sqrt());
}

#[test]
fn source_errors_name_the_flag_and_the_range() {
    for (args, want) in [
        (vec!["budget", "--source", "a:wobble:60:1"], "MODEL 'wobble' is unknown: one of linear, sine, sine-phase"),
        (vec!["budget", "--source", "a:sine:60"], "NAME:MODEL:TN:SIGMA_AM[:unmodelled]"),
        (vec!["budget", "--source", "a:sine:x:1"], "TN 'x' is not a number"),
        (vec!["budget", "--source", "a:sine:60:1:maybe"], "'maybe' must be 'unmodelled'"),
        (
            vec!["budget", "--source", "a:sine:60:1", "--source", "thermal drift:linear:0:1"],
            "--source sources[1] \"thermal drift\".tn_s = 0: must be between 0.001 s and 1e7 s",
        ),
        (vec!["curves", "--method", "kalman", "--source", "a:sine:60:-1"], "--source sources[0] \"a\".sigma_am = -1"),
        (vec!["mc", "--source", "a:sine:60:1", "--source", "a:linear:60:1"], "each source needs its own name"),
        (
            vec!["sweep", "--x", "tn:10..60:log:3", "--y", "rate:1..10:log:3", "--source", "a:sine:60:1", "--tn", "5"],
            "--tn cannot be combined with --source",
        ),
        (vec!["budget", "--t", "1e9"], "--t = 1000000000"),
        (vec!["budget", "--estimator", "magic"], "--estimator 'magic' is unknown"),
        (vec!["curves", "--source", "a:sine:60:1", "--source", "b:constant:60:1"], "closed forms are of one source"),
        (
            vec!["sweep", "--x", "tn:10..60:log:3", "--y", "rate:1..10:log:3", "--metric", "share_pos:7"],
            "source 7 does not exist",
        ),
        (
            vec!["sweep", "--x", "tn:10..60:log:3", "--y", "rate:1..10:log:3", "--metric", "share_pos:nope"],
            "no source 'nope'",
        ),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert!(err.contains(want) && err.contains("--"), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: one line: {err}");
    }
}

#[test]
fn every_scenario_subcommand_takes_sources() {
    let (code, out, err) = run(&["curves", "--method", "augmented", "--every", "100"]
        .into_iter()
        .chain(SOURCES)
        .chain(["--noise", "0.3"])
        .collect::<Vec<_>>());
    assert_eq!(code, 0, "{err}");
    assert!(out.lines().count() > 2);
    let (code, _, err) = run(&["mc", "--runs", "64", "--every", "300", "--estimator", "augmented"]
        .into_iter()
        .chain(SOURCES)
        .chain(["--noise", "0.3"])
        .collect::<Vec<_>>());
    assert_eq!(code, 0, "{err}");
    // The sweep of a source's share: between 0 and 1, and the first source's and the
    // others' (1 − the rest) agree with the budget.
    let args: Vec<&str> =
        ["sweep", "--x", "noise:0.1..1:log:3", "--y", "rate:1..4:log:2", "--metric", "share_vel:drift"]
            .into_iter()
            .chain(SOURCES)
            .collect();
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let values: Vec<f64> =
        out.lines().skip(1).map(|l| l.split(',').nth(2).expect("value").parse().expect("number")).collect();
    assert_eq!(values.len(), 6);
    assert!(values.iter().all(|v| (0.0..=1.0).contains(v)), "{values:?}");
    let (code, out, err) = run(&["budget", "--estimator", "recursive", "--noise", "0.1", "--rate", "1"]
        .into_iter()
        .chain(SOURCES)
        .collect::<Vec<_>>());
    assert_eq!(code, 0, "{err}");
    let drift: f64 =
        out.lines().nth(2).expect("drift row").split(',').nth(5).expect("vel_share").parse().expect("number");
    assert!((drift - values[0]).abs() <= 1e-12, "{drift} vs {}", values[0]);
}
