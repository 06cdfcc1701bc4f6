//! The command line, run as a process.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_svme-lab")).args(args).output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn parse(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines.next().expect("header").split(',').map(str::to_owned).collect();
    let rows = lines.map(|l| l.split(',').map(|x| x.parse::<f64>().expect("number")).collect()).collect();
    (header, rows)
}

#[test]
fn curves_header_and_rows() {
    let (code, out, err) = run(&["curves", "--points", "50"]);
    assert_eq!(code, 0, "{err}");
    let (header, rows) = parse(&out);
    let want = "t,e0,v,en,psi0_11,psi0_12,psi0_22,psin_11,psin_12,psin_22,noise_psin_11,noise_psin_12,noise_psin_22,total_psin_11,total_psin_12,total_psin_22";
    assert_eq!(header.join(","), want);
    assert_eq!(rows.len(), 50);
    // Evenly spaced over (0, t_max], t_max = Tn = 60 s.
    assert!((rows[0][0] - 1.2).abs() < 1e-12 && (rows[49][0] - 60.0).abs() < 1e-12);
    // At t = Tn: e0 = 3/π, v = −6/(π·Tn), en = −3/π (per unit ΔUmax), σ_am = 1.
    let last = &rows[49];
    let pi = std::f64::consts::PI;
    assert!(
        (last[1] - 3.0 / pi).abs() < 1e-12
            && (last[2] + 6.0 / (pi * 60.0)).abs() < 1e-12
            && (last[3] + 3.0 / pi).abs() < 1e-12
    );
    assert!((last[5] - (3.0 / pi) * (-6.0 / (pi * 60.0))).abs() < 1e-12);
}

#[test]
fn discrete_curves_one_row_per_sample_from_the_second() {
    let (code, out, _) = run(&["curves", "--method", "ls", "--rate", "2", "--tn", "10"]);
    assert_eq!(code, 0);
    let (_, rows) = parse(&out);
    assert_eq!(rows.len(), 20, "samples at 0, 0.5, … 10 s: rows from 0.5 s");
    assert!((rows[0][0] - 0.5).abs() < 1e-12 && (rows[19][0] - 10.0).abs() < 1e-12);
    let (_, out, _) = run(&["curves", "--method", "kalman", "--rate", "2", "--tn", "10", "--every", "5"]);
    assert_eq!(parse(&out).1.len(), 5, "rows 0, 5, 10, 15 and the last");
}

#[test]
fn noise_scales_the_noise_columns_and_sigma_am_the_svme_ones() {
    let (_, a, _) = run(&["curves", "--method", "ls", "--noise", "1", "--sigma-am", "1"]);
    let (_, b, _) = run(&["curves", "--method", "ls", "--noise", "2", "--sigma-am", "3"]);
    let (ra, rb) = (parse(&a).1, parse(&b).1);
    let (x, y) = (ra.last().expect("row"), rb.last().expect("row"));
    assert!((y[10] / x[10] - 4.0).abs() < 1e-12, "noise_psin_11 ∝ σ_n²");
    assert!((y[7] / x[7] - 9.0).abs() < 1e-12, "psin_11 ∝ σ_am²");
    assert!((y[1] - x[1]).abs() < 1e-15, "e0 is per unit amplitude");
    assert!((x[13] - (x[7] + x[10])).abs() < 1e-12, "total = SVME + noise");
}

#[test]
fn mc_header_and_values() {
    let (code, out, err) = run(&["mc", "--runs", "300", "--seed", "5", "--noise", "0.5", "--every", "100"]);
    assert_eq!(code, 0, "{err}");
    let (header, rows) = parse(&out);
    assert_eq!(
        header.join(","),
        "t,mean_pos,rms_pos,rms_pos_lo,rms_pos_hi,mean_vel,rms_vel,rms_vel_lo,rms_vel_hi,exact_rms_pos,exact_rms_vel,nees,nees_lo,nees_hi,reliable"
    );
    for r in &rows {
        assert!(r[3] <= r[2] && r[2] <= r[4], "RMS inside its limits");
        assert!(r[12] < 2.0 && 2.0 < r[13], "χ² bounds around the mean NEES of 2");
    }
    let (_, again, _) = run(&["mc", "--runs", "300", "--seed", "5", "--noise", "0.5", "--every", "100", "--serial"]);
    assert_eq!(out, again, "the same seed gives the same numbers, serial or parallel");
}

#[test]
fn bad_arguments_give_one_line_exit_2_and_no_stdout() {
    let cases: &[(&[&str], &str)] = &[
        (&["curves", "--tn", "0"], "--tn"),
        (&["curves", "--tn", "-5"], "--tn"),
        (&["curves", "--rate", "0"], "--rate"),
        (&["curves", "--noise", "-1"], "--noise"),
        (&["curves", "--sigma-am", "nan"], "--sigma-am"),
        (&["curves", "--t-max", "inf"], "--t-max"),
        (&["curves", "--shape", "square"], "--shape"),
        (&["curves", "--method", "magic"], "--method"),
        (&["curves", "--points", "0"], "--points"),
        (&["curves", "--shape", "gauss-markov"], "--method"),
        (&["mc", "--rate", "1000", "--tn", "36000"], "--every"),
        (
            &["sweep", "--x", "noise:0.1..1:lin:2", "--y", "sigma-am:0.5..1:lin:2", "--rate", "1000", "--tn", "36000"],
            "--t-max",
        ),
        (&["mc", "--estimator", "oracle"], "--estimator"),
        (&["mc", "--runs", "0"], "--runs"),
        (&["mc", "--runs", "1000000", "--rate", "1000", "--tn", "600"], "--runs"),
        (&["mc", "--cal-rate", "1", "--cal-noise", "0"], "--cal-noise"),
        (&["mc", "--every", "0"], "--every"),
        (&["curves", "--tn", "abc"], "--tn"),
        (&["curves", "--frobnicate"], "--frobnicate"),
        (&["mc", "--seed", "-3"], "--seed"),
        (&["sweep", "--x", "tn:600..10:log:4", "--y", "rate:1..2:lin:3"], "--x"),
        (&["sweep", "--x", "tn:10..600:log:4", "--y", "speed:1..2:lin:3"], "--y"),
        (&["sweep", "--x", "tn:10..600:log:4", "--y", "rate:1..2:lin:3", "--metric", "foo"], "--metric"),
        (&["sweep", "--x", "tn:10..600:log:4", "--y", "rate:1..2:lin:3", "--estimator", "oracle"], "--estimator"),
        (&["sweep", "--x", "tn:0.00001..1:log:3", "--y", "rate:1..2:lin:3"], "--tn"),
        (&["sweep", "--x", "rate:1..2:lin:3", "--y", "rate:3..4:lin:3"], "--y"),
        (&["sweep", "--x", "tn:10..600:log:1000", "--y", "rate:1..2:lin:1000"], "--x × --y"),
        (&["sweep", "--y", "rate:1..2:lin:3"], "--x"),
        (&["sweep", "--x", "noise:-1..1:lin:3", "--y", "rate:1..2:lin:3"], "--noise"),
        (&["plan", "--x0", "0", "--y0", "5000", "--heading", "180", "--speed", "200"], "--heading"),
        (&["plan", "--cursor", "100"], "--cursor"),
        (&["plan", "--az-noise", "-1"], "--az-noise"),
        (&["plan", "--range-tn", "0"], "--range-tn"),
        (&["plan", "--rate", "0"], "--rate"),
        (&["plan", "--estimator", "oracle"], "--estimator"),
        (&["plan", "--runs", "200000"], "--runs"),
    ];
    for (args, name) in cases {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?} wrote to stdout");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(name), "{args:?}: '{err}' should name {name}");
    }
}

#[test]
fn help_without_arguments_or_with_help() {
    let (code, out, _) = run(&["--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("curves") && out.contains("mc"));
}

#[test]
fn sweep_long_format_rows_match_single_curves() {
    let (code, out, err) = run(&["sweep", "--x", "tn:10..600:log:4", "--y", "rate:1..10:lin:3", "--noise", "0.3"]);
    assert_eq!(code, 0, "{err}");
    let (header, rows) = parse(&out);
    assert_eq!(header, ["x", "y", "value", "reliable"]);
    assert_eq!(rows.len(), 12);
    // x varies fastest; the log axis hits both ends.
    assert_eq!((rows[0][0], rows[0][1]), (10.0, 1.0));
    assert_eq!((rows[3][0], rows[3][1]), (600.0, 1.0));
    assert_eq!(rows[4][1], 5.5);
    // Each value is the recursive filter's total RMS velocity error at the end of its own
    // scenario (tracking time = Tn), as `curves` writes it.
    for row in [&rows[1], &rows[6], &rows[11]] {
        let (tn, rate) = (format!("{}", row[0]), format!("{}", row[1]));
        let (c, text, e) = run(&[
            "curves",
            "--method",
            "recursive",
            "--tn",
            &tn,
            "--rate",
            &rate,
            "--noise",
            "0.3",
            "--every",
            "1000000",
        ]);
        assert_eq!(c, 0, "{e}");
        let (h, r) = parse(&text);
        let col = h.iter().position(|x| x == "total_psin_22").expect("column");
        let want = r.last().expect("rows")[col].sqrt();
        assert!((row[2] - want).abs() <= 1e-12 * want, "({tn}, {rate}): {} vs {want}", row[2]);
    }
}

#[test]
fn plan_writes_every_series_and_ellipses_around_the_centre() {
    let (code, out, err) = run(&[
        "plan",
        "--x0",
        "12000",
        "--y0",
        "16000",
        "--heading",
        "270",
        "--runs",
        "50",
        "--tracks",
        "2",
        "--cursor",
        "30",
        "--estimator",
        "consider",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("series,t,x_m,y_m"));
    let rows: Vec<(String, [f64; 3])> = lines
        .map(|l| {
            let mut it = l.split(',');
            let name = it.next().expect("series").to_owned();
            let v: Vec<f64> = it.map(|x| x.parse().expect("number")).collect();
            (name, [v[0], v[1], v[2]])
        })
        .collect();
    let count = |name: &str| rows.iter().filter(|(n, _)| n == name).count();
    assert_eq!(count("truth"), 61);
    assert_eq!(count("plots"), 61);
    for name in ["estimate_ls", "estimate_recursive", "estimate_consider", "mc_track_1", "mc_track_2"] {
        assert_eq!(count(name), 60, "{name}");
    }
    assert_eq!(count("mc_scatter"), 50);
    assert_eq!(count("centre"), 1);
    // The truth starts where asked and moves west at 250 m/s.
    let truth: Vec<[f64; 3]> = rows.iter().filter(|(n, _)| n == "truth").map(|r| r.1).collect();
    assert_eq!(truth[0], [0.0, 12_000.0, 16_000.0]);
    assert!((truth[60][1] - (12_000.0 - 250.0 * 60.0)).abs() < 1e-6 && (truth[60][2] - 16_000.0).abs() < 1e-6);
    // The 2-sigma ellipse is the 1-sigma one scaled by 2 about the centre, at the cursor time.
    let c = rows.iter().find(|(n, _)| n == "centre").expect("centre").1;
    assert_eq!(c[0], 30.0);
    let e1: Vec<[f64; 3]> = rows.iter().filter(|(n, _)| n == "ellipse_total_1sigma").map(|r| r.1).collect();
    let e2: Vec<[f64; 3]> = rows.iter().filter(|(n, _)| n == "ellipse_total_2sigma").map(|r| r.1).collect();
    assert_eq!(e1.len(), e2.len());
    for (a, b) in e1.iter().zip(&e2) {
        for j in [1, 2] {
            assert!(((b[j] - c[j]) - 2.0 * (a[j] - c[j])).abs() < 1e-6 * (1.0 + (b[j] - c[j]).abs()));
        }
    }
}
