//! The headless command line: `svme-lab curves`, `svme-lab mc` and `svme-lab sweep` write CSV to stdout.
//!
//! Bad arguments give one line on stderr naming the argument and its valid range,
//! exit code 2, and nothing on stdout.

use std::io::{IsTerminal as _, Write};

use clap::{Args, Parser, Subcommand};

use crate::analysis::closed_form::{self, ClosedForm};
use crate::analysis::conditioning::{self, CurvesMonitor};
use crate::analysis::csv;
use crate::analysis::exact::CurveStream;
use crate::analysis::monte_carlo::McJob;
use crate::analysis::sweep::{Metric, SweepAxis, SweepError, SweepJob, SweepSpec};
use crate::estimate::EstimatorKind;
use crate::model::scenario::{MAX_SAMPLES, SizeCheck, number_text};
use crate::model::{Calibration, Scenario, ScenarioError, SvmeModel};

/// Exit code for bad arguments.
pub const EXIT_USAGE: i32 = 2;

/// SVME Lab: slowly varying measurement errors and radar trajectory estimates.
///
/// With no subcommand, opens the interactive app (when built with it).
#[derive(Parser, Debug)]
#[command(name = "svme-lab", version, about, long_about = None)]
pub struct Cli {
    /// Headless subcommand.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// Headless subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Error curves as CSV: closed forms (`continuous`, `printed`) or exact discrete curves of an estimator.
    Curves(CurvesArgs),
    /// Monte Carlo statistics as CSV, with the exact curves beside them.
    Mc(McArgs),
    /// A metric at the end of tracking over a grid of two parameters, as long-format CSV `x,y,value`.
    Sweep(SweepArgs),
    /// Radar plan view as CSV: true track, plots, estimated tracks, Monte Carlo tracks and
    /// scatter, and the error ellipses at a time cursor (`series,t,x_m,y_m`).
    Plan(PlanArgs),
    /// Prints a hash of a fixed set of computations, to check that another build (the
    /// browser's `#selftest`) computes the same bits.
    Digest,
    /// Prints the equation section of `docs/errata.md` (Markdown), generated from the
    /// paper's equations as printed and as corrected (`src/paper/errata.rs`).
    Errata,
}

/// Scenario options shared by the subcommands.
#[derive(Args, Debug, Clone)]
pub struct ScenarioArgs {
    /// SVME model: sine, linear, constant, gauss-markov.
    #[arg(long, default_value = "sine", value_parser = parse_shape)]
    pub shape: SvmeModel,
    /// SVME correlation interval Tn, s (0.001 … 1e7).
    #[arg(long, default_value_t = 60.0, value_parser = parse_f64, allow_negative_numbers = true)]
    pub tn: f64,
    /// RMS of the SVME amplitude σ_am, u (0 … 1e9).
    #[arg(long = "sigma-am", default_value_t = 1.0, value_parser = parse_f64, allow_negative_numbers = true)]
    pub sigma_am: f64,
    /// Sample rate, Hz (0.001 … 1e5).
    #[arg(long, default_value_t = 10.0, value_parser = parse_f64, allow_negative_numbers = true)]
    pub rate: f64,
    /// RMS of the white measurement noise σ_n, u (0 … 1e9).
    #[arg(long, default_value_t = 0.0, value_parser = parse_f64, allow_negative_numbers = true)]
    pub noise: f64,
    /// Tracking time, s (default: Tn).
    #[arg(long = "t-max", value_parser = parse_f64, allow_negative_numbers = true)]
    pub t_max: Option<f64>,
    /// True coordinate at t = 0, u.
    #[arg(long, default_value_t = 10_000.0, value_parser = parse_f64, allow_negative_numbers = true)]
    pub u0: f64,
    /// True coordinate rate, u/s.
    #[arg(long = "u-dot", default_value_t = -150.0, value_parser = parse_f64, allow_negative_numbers = true)]
    pub u_dot: f64,
    /// Process noise density of the Kalman, augmented and consider filters, u²/s³ (0 … 1e12).
    #[arg(long, default_value_t = 0.0, value_parser = parse_f64, allow_negative_numbers = true)]
    pub q: f64,
    /// Memory limit of the memory-limited filter, samples (2 … 1e9).
    #[arg(long = "n-max", default_value_t = 100, value_parser = parse_count, allow_negative_numbers = true)]
    pub n_max: usize,
    /// Calibration measurement rate for the augmented filter, Hz (off when absent).
    #[arg(long = "cal-rate", value_parser = parse_f64, allow_negative_numbers = true)]
    pub cal_rate: Option<f64>,
    /// RMS noise of a calibration measurement, u (> 0).
    #[arg(long = "cal-noise", default_value_t = 0.2, value_parser = parse_f64, allow_negative_numbers = true)]
    pub cal_noise: f64,
    /// Random seed.
    #[arg(long, default_value_t = 1, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
}

/// Options of `curves`.
#[derive(Args, Debug)]
pub struct CurvesArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// continuous | printed (closed forms) or ls | recursive | memory | kalman | augmented | consider (exact discrete).
    #[arg(long, default_value = "continuous")]
    method: String,
    /// Rows of a closed-form curve, evenly spaced over (0, t_max] (1 … 1e6).
    #[arg(long, default_value_t = 200, value_parser = parse_count, allow_negative_numbers = true)]
    points: usize,
    /// Discrete methods: write every K-th sample (and the last) (≥ 1).
    #[arg(long, default_value_t = 1, value_parser = parse_count, allow_negative_numbers = true)]
    every: usize,
}

/// Options of `mc`.
#[derive(Args, Debug)]
pub struct McArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Number of runs (1 … 1,000,000).
    #[arg(long, default_value_t = 1000, value_parser = parse_count, allow_negative_numbers = true)]
    runs: usize,
    /// ls | recursive | memory | kalman | augmented | consider.
    #[arg(long, default_value = "kalman")]
    estimator: String,
    /// Write every K-th sample (and the last) (≥ 1).
    #[arg(long, default_value_t = 1, value_parser = parse_count, allow_negative_numbers = true)]
    every: usize,
    /// Run on one thread (the numbers are the same either way).
    #[arg(long)]
    serial: bool,
}

/// Options of `sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Horizontal axis, name:lo..hi:lin|log:n (name: tn, sigma-am, rate, noise, t-max, q, n-max, cal-rate, cal-noise).
    #[arg(long = "x", allow_hyphen_values = true)]
    x: String,
    /// Vertical axis, same form as --x.
    #[arg(long = "y", allow_hyphen_values = true)]
    y: String,
    /// total_rms_vel | svme_rms_vel | noise_rms_vel | total_rms_pos | svme_rms_pos | noise_rms_pos |
    /// augmented_gain_vel | augmented_gain_pos | mean_nees (at the last sample).
    #[arg(long, default_value = "total_rms_vel")]
    metric: String,
    /// The estimator the metric is of: ls | recursive | memory | kalman | augmented | consider.
    #[arg(long, default_value = "recursive")]
    estimator: String,
    /// Run on one thread (the numbers are the same either way).
    #[arg(long)]
    serial: bool,
}

/// Options of `plan`. Range in m, azimuth in mrad; x east, y north; headings clockwise from north.
#[derive(Args, Debug)]
pub struct PlanArgs {
    /// Target east coordinate at t = 0, m.
    #[arg(long, default_value_t = 30_000.0, value_parser = parse_f64, allow_negative_numbers = true)]
    x0: f64,
    /// Target north coordinate at t = 0, m.
    #[arg(long, default_value_t = 40_000.0, value_parser = parse_f64, allow_negative_numbers = true)]
    y0: f64,
    /// Course, degrees clockwise from north (−360 … 360).
    #[arg(long, default_value_t = 225.0, value_parser = parse_f64, allow_negative_numbers = true)]
    heading: f64,
    /// Speed, m/s (0 … 1e4).
    #[arg(long, default_value_t = 250.0, value_parser = parse_f64, allow_negative_numbers = true)]
    speed: f64,
    /// Revisit rate, Hz.
    #[arg(long, default_value_t = 1.0, value_parser = parse_f64, allow_negative_numbers = true)]
    rate: f64,
    /// Tracking time, s.
    #[arg(long = "t-max", default_value_t = 60.0, value_parser = parse_f64, allow_negative_numbers = true)]
    t_max: f64,
    /// Range SVME model: sine, linear, constant, gauss-markov.
    #[arg(long = "range-shape", default_value = "sine", value_parser = parse_shape)]
    range_shape: SvmeModel,
    /// Range SVME correlation interval, s.
    #[arg(long = "range-tn", default_value_t = 60.0, value_parser = parse_f64, allow_negative_numbers = true)]
    range_tn: f64,
    /// Range SVME RMS amplitude, m.
    #[arg(long = "range-sigma-am", default_value_t = 20.0, value_parser = parse_f64, allow_negative_numbers = true)]
    range_sigma_am: f64,
    /// Range white noise RMS, m.
    #[arg(long = "range-noise", default_value_t = 10.0, value_parser = parse_f64, allow_negative_numbers = true)]
    range_noise: f64,
    /// Azimuth SVME model: sine, linear, constant, gauss-markov.
    #[arg(long = "az-shape", default_value = "linear", value_parser = parse_shape)]
    az_shape: SvmeModel,
    /// Azimuth SVME correlation interval, s.
    #[arg(long = "az-tn", default_value_t = 60.0, value_parser = parse_f64, allow_negative_numbers = true)]
    az_tn: f64,
    /// Azimuth SVME RMS amplitude, mrad.
    #[arg(long = "az-sigma-am", default_value_t = 1.0, value_parser = parse_f64, allow_negative_numbers = true)]
    az_sigma_am: f64,
    /// Azimuth white noise RMS, mrad.
    #[arg(long = "az-noise", default_value_t = 0.5, value_parser = parse_f64, allow_negative_numbers = true)]
    az_noise: f64,
    /// Estimator of both channels for the ellipses, Monte Carlo tracks and scatter.
    #[arg(long, default_value = "recursive")]
    estimator: String,
    /// Time of the ellipses, s (default: the end of tracking).
    #[arg(long, value_parser = parse_f64, allow_negative_numbers = true)]
    cursor: Option<f64>,
    /// Monte Carlo runs for the scatter at the cursor (0 … 100,000).
    #[arg(long, default_value_t = 500, value_parser = parse_count, allow_negative_numbers = true)]
    runs: usize,
    /// Faded Monte Carlo tracks (0 … 100).
    #[arg(long, default_value_t = 8, value_parser = parse_count, allow_negative_numbers = true)]
    tracks: usize,
    /// Random seed.
    #[arg(long, default_value_t = 1, value_parser = parse_seed, allow_negative_numbers = true)]
    seed: u64,
}

fn parse_f64(s: &str) -> Result<f64, String> {
    s.trim().parse::<f64>().map_err(|_| format!("'{s}' is not a number"))
}

fn parse_count(s: &str) -> Result<usize, String> {
    s.trim().parse::<usize>().map_err(|_| format!("'{s}' is not a whole number ≥ 0"))
}

fn parse_seed(s: &str) -> Result<u64, String> {
    s.trim().parse::<u64>().map_err(|_| format!("'{s}' is not a whole number between 0 and 2^64 − 1"))
}

fn parse_shape(s: &str) -> Result<SvmeModel, String> {
    SvmeModel::from_name(s).ok_or_else(|| format!("unknown model '{s}': one of sine, linear, constant, gauss-markov"))
}

/// A usage error: one line for stderr.
#[derive(Debug)]
pub struct UsageError(pub String);

fn usage(msg: impl Into<String>) -> UsageError {
    UsageError(msg.into())
}

/// The command-line flag of a scenario field.
fn flag_of(field: &str) -> &'static str {
    match field {
        "tn_s" => "--tn",
        "sigma_am" => "--sigma-am",
        "rate_hz" => "--rate",
        "sigma_n" => "--noise",
        "t_max_s" => "--t-max",
        "u0" => "--u0",
        "u_dot" => "--u-dot",
        "n_max" => "--n-max",
        "q" => "--q",
        "calibration.rate_hz" => "--cal-rate",
        "calibration.sigma" => "--cal-noise",
        "runs" => "--runs",
        "every" => "--every",
        _ => "argument",
    }
}

impl ScenarioArgs {
    /// The scenario these options describe, validated.
    pub fn scenario(&self) -> Result<Scenario, UsageError> {
        self.scenario_with(SizeCheck::Stored)
    }

    /// The scenario these options describe, validated with the size limits of one use.
    pub fn scenario_with(&self, size: SizeCheck) -> Result<Scenario, UsageError> {
        let mut s = Scenario {
            tn_s: self.tn,
            sigma_am: self.sigma_am,
            rate_hz: self.rate,
            sigma_n: self.noise,
            t_max_s: self.t_max.unwrap_or(self.tn),
            u0: self.u0,
            u_dot: self.u_dot,
            svme: self.shape,
            seed: self.seed,
            ..Scenario::default()
        };
        s.estimators.q = self.q;
        s.estimators.n_max = self.n_max;
        s.estimators.calibration = self.cal_rate.map(|rate_hz| Calibration { rate_hz, sigma: self.cal_noise });
        s.validate_with(size).map_err(|e| usage(size_message(&s, &e)))?;
        Ok(s)
    }
}

fn estimator_of(name: &str, flag: &str) -> Result<EstimatorKind, UsageError> {
    EstimatorKind::from_name(name).ok_or_else(|| {
        usage(format!("{flag} '{name}' is unknown: one of ls, recursive, memory, kalman, augmented, consider"))
    })
}

/// A scenario error as one line naming the flag; a track too long to hold in memory says
/// what would fit and that `curves` streams any length.
fn size_message(s: &Scenario, e: &ScenarioError) -> String {
    let base = format!("{} = {}: {}", flag_of(e.field), e.value, e.range);
    if e.field == "t_max_s" && s.t_max_s * s.rate_hz + 1.0 > MAX_SAMPLES as f64 {
        let fits = (MAX_SAMPLES as f64 - 1.0) / s.rate_hz;
        return format!(
            "{base} (this command holds the track in memory: at --rate {} that is --t-max ≤ {} s; `curves` streams any length)",
            number_text(s.rate_hz),
            conditioning::short_number(fits)
        );
    }
    base
}

/// Output that ends quietly when its reader has gone (a closed pipe, as `head` leaves it):
/// the command then stops computing and exits 0, as Unix tools do.
struct Sink<'a> {
    out: std::io::BufWriter<&'a mut dyn Write>,
    closed: bool,
}

impl<'a> Sink<'a> {
    fn new(out: &'a mut dyn Write) -> Self {
        Self { out: std::io::BufWriter::with_capacity(1 << 16, out), closed: false }
    }

    fn check(&mut self, r: std::io::Result<()>) -> Result<(), UsageError> {
        match r {
            Ok(()) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
                self.closed = true;
                Ok(())
            }
            Err(e) => Err(usage(format!("cannot write output: {e}"))),
        }
    }

    /// Writes `text` (and clears it); nothing once the reader has gone.
    fn write(&mut self, text: &mut String) -> Result<(), UsageError> {
        if !self.closed {
            let r = self.out.write_all(text.as_bytes());
            self.check(r)?;
        }
        text.clear();
        Ok(())
    }

    fn finish(mut self) -> Result<(), UsageError> {
        if self.closed {
            return Ok(());
        }
        let r = self.out.flush();
        self.check(r)
    }
}

/// Writes the whole of `text`, quietly stopping at a closed pipe.
fn write_all(out: &mut dyn Write, text: &str) -> Result<(), UsageError> {
    let mut sink = Sink::new(out);
    let mut owned = text.to_owned();
    sink.write(&mut owned)?;
    sink.finish()
}

/// Writes the `curves` CSV: the closed forms (any tracking time, the rate only sets their
/// noise), or an estimator's exact curves streamed row by row in constant memory, with
/// the conditioning monitor's `reliable` column and its warning on stderr.
pub fn curves(args: &CurvesArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    let method = args.method.as_str();
    let closed_method = matches!(method, "continuous" | "printed");
    let kind = if closed_method {
        None
    } else {
        Some(EstimatorKind::from_name(method).ok_or_else(|| {
            usage(format!(
                "--method '{method}' is unknown: one of continuous, printed, ls, recursive, memory, kalman, augmented, consider"
            ))
        })?)
    };
    let s = args.scenario.scenario_with(if closed_method { SizeCheck::ClosedForm } else { SizeCheck::Streamed })?;
    let mut sink = Sink::new(out);
    let mut text = String::with_capacity(1 << 12);
    let Some(kind) = kind else {
        let f: fn(f64, f64) -> ClosedForm = match (method, s.svme) {
            ("continuous", SvmeModel::Sine) => closed_form::sine_corrected,
            ("printed", SvmeModel::Sine) => closed_form::sine_printed,
            ("continuous", SvmeModel::Linear) => closed_form::linear_corrected,
            ("printed", SvmeModel::Linear) => closed_form::linear_printed,
            (_, SvmeModel::Constant) => closed_form::constant,
            _ => {
                return Err(usage(
                    "--method continuous|printed: closed forms exist for --shape sine, linear and constant only",
                ));
            }
        };
        if args.points == 0 || args.points > 1_000_000 {
            return Err(usage(format!("--points = {}: must be between 1 and 1,000,000", args.points)));
        }
        text.push_str(csv::CURVES_HEADER);
        text.push('\n');
        for k in 1..=args.points {
            csv::closed_form_row(&mut text, &s, f, k, args.points);
            if text.len() > 1 << 15 {
                sink.write(&mut text)?;
                if sink.closed {
                    return Ok(());
                }
            }
        }
        sink.write(&mut text)?;
        return sink.finish();
    };
    if args.every == 0 {
        return Err(usage("--every = 0: must be a whole number ≥ 1"));
    }
    let mut monitor = CurvesMonitor::new(&s, kind);
    text.push_str(csv::CURVES_RELIABLE_HEADER);
    text.push('\n');
    let stream = CurveStream::monitored(&s, kind);
    let last = stream.len_points().saturating_sub(1);
    for (j, p) in stream.enumerate() {
        monitor.add(p.point.t_s, p.sensitivity);
        if j % args.every == 0 || j == last {
            csv::curve_row(&mut text, &p.point);
            csv::push_flag(&mut text, conditioning::is_reliable(p.sensitivity));
            if text.len() > 1 << 15 {
                sink.write(&mut text)?;
                if sink.closed {
                    break;
                }
            }
        }
    }
    sink.write(&mut text)?;
    monitor.warn();
    sink.finish()
}

/// A progress bar on stderr, drawn only when stderr is a terminal.
struct Progress {
    total: usize,
    unit: &'static str,
    shown: bool,
}

impl Progress {
    fn new(total: usize, unit: &'static str) -> Self {
        Self { total, unit, shown: std::io::stderr().is_terminal() }
    }

    /// Draws `done` of the total; always asks the work to go on.
    fn show(&mut self, done: usize) -> bool {
        if self.shown {
            let width = 40;
            let filled = (done * width / self.total.max(1)).min(width);
            eprint!("\r[{}{}] {done}/{} {}", "#".repeat(filled), " ".repeat(width - filled), self.total, self.unit);
        }
        true
    }

    fn finish(&self) {
        if self.shown {
            eprintln!();
        }
    }
}

/// Runs the Monte Carlo and writes its CSV, with the monitor's `reliable` column (the
/// estimator's exact curve at that sample: the runs use the same rounded gains).
pub fn mc(args: &McArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    let s = args.scenario.scenario()?;
    let kind = estimator_of(&args.estimator, "--estimator")?;
    let mut job = McJob::new(&s, kind, args.runs, args.every).map_err(|e| usage(size_message(&s, &e)))?;
    let mut bar = Progress::new(job.runs(), "runs");
    job.run_all(!args.serial, |done| bar.show(done));
    bar.finish();
    let result = job.result();
    // The monitor streamed; kept only at the output times (the same arithmetic as the
    // Monte Carlo's times, so equal floats).
    let mut monitor = CurvesMonitor::new(&s, kind);
    let mut flags = Vec::with_capacity(result.points.len());
    let mut wanted = result.points.iter().map(|p| p.t_s).peekable();
    for p in CurveStream::monitored(&s, kind) {
        monitor.add(p.point.t_s, p.sensitivity);
        if wanted.next_if(|&t| t == p.point.t_s).is_some() {
            flags.push(conditioning::is_reliable(p.sensitivity));
        }
    }
    let mut sink = Sink::new(out);
    let mut text = String::with_capacity(1 << 12);
    text.push_str(csv::MC_RELIABLE_HEADER);
    text.push('\n');
    for (i, p) in result.points.iter().enumerate() {
        csv::mc_row(&mut text, p);
        csv::push_flag(&mut text, flags.get(i).copied().unwrap_or(true));
        if text.len() > 1 << 15 {
            sink.write(&mut text)?;
            if sink.closed {
                break;
            }
        }
    }
    sink.write(&mut text)?;
    monitor.warn();
    sink.finish()
}

/// The sweep these options describe, validated at every grid point.
pub fn sweep_spec(args: &SweepArgs) -> Result<SweepSpec, UsageError> {
    let base = args.scenario.scenario()?;
    let axis = |flag: &str, text: &str| {
        SweepAxis::parse(text).map_err(|e| match e {
            SweepError::Axis { problem, .. } => usage(format!("{flag} '{text}': {problem}")),
            other => usage(format!("{flag}: {other}")),
        })
    };
    let (x, y) = (axis("--x", &args.x)?, axis("--y", &args.y)?);
    let metric = Metric::from_name(&args.metric).ok_or_else(|| {
        let names = Metric::ALL.map(Metric::name).join(", ");
        usage(format!("--metric '{}' is unknown: one of {names}", args.metric))
    })?;
    let estimator = estimator_of(&args.estimator, "--estimator")?;
    let spec = SweepSpec { base, x, y, metric, estimator, t_max_follows_tn: args.scenario.t_max.is_none() };
    spec.validate().map_err(|e| match e {
        SweepError::Axis { axis, problem } => {
            let flag = match axis.as_str() {
                "x" => "--x",
                "y" => "--y",
                _ => "--x × --y",
            };
            usage(format!("{flag}: {problem}"))
        }
        SweepError::Cell { at, error } => {
            usage(format!("sweep point {at}: {} = {}: {}", flag_of(error.field), error.value, error.range))
        }
    })?;
    Ok(spec)
}

/// Runs a sweep and writes its CSV, with a `reliable` column: 0 where the monitor finds
/// the estimator's end point decided by rounding (the value is still written), 1
/// otherwise (also for `NaN` cells, whose scenario is invalid); the count goes to stderr.
pub fn sweep(args: &SweepArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    use rayon::prelude::*;
    let spec = sweep_spec(args)?;
    let mut job = SweepJob::new(spec.clone()).map_err(|e| usage(e.to_string()))?;
    let mut bar = Progress::new(job.cells(), "grid points");
    job.run_all(!args.serial, |done| bar.show(done));
    bar.finish();
    let r = job.result();
    let cells: Vec<(f64, f64)> = r.ys.iter().flat_map(|&y| r.xs.iter().map(move |&x| (x, y))).collect();
    let flag = |&(x, y): &(f64, f64)| {
        let sc = spec.scenario_at(x, y);
        sc.validate().is_err() || conditioning::is_reliable(conditioning::end_sensitivity(&sc, spec.estimator))
    };
    let flags: Vec<bool> =
        if args.serial { cells.iter().map(flag).collect() } else { cells.par_iter().map(flag).collect() };
    let mut sink = Sink::new(out);
    let mut text = String::with_capacity(1 << 12);
    text.push_str(csv::SWEEP_RELIABLE_HEADER);
    text.push('\n');
    let mut unreliable = 0;
    for (iy, &y) in r.ys.iter().enumerate() {
        for (ix, &x) in r.xs.iter().enumerate() {
            let ok = flags.get(iy * r.xs.len() + ix).copied().unwrap_or(true);
            unreliable += usize::from(!ok);
            text.push_str(&format!("{x},{y},{},{}\n", r.get(ix, iy), u8::from(ok)));
        }
        sink.write(&mut text)?;
        if sink.closed {
            return Ok(());
        }
    }
    if unreliable > 0 {
        eprintln!(
            "warning: {} is unstable at {unreliable} of {} grid points: rounding decides their value (reliable = 0)",
            spec.estimator.label(),
            cells.len()
        );
    }
    sink.finish()
}

/// The command-line flag of a radar scenario field.
fn plan_flag(field: &str) -> &'static str {
    match field {
        "x0_m" => "--x0",
        "y0_m" => "--y0",
        "heading_deg" => "--heading",
        "speed_mps" => "--speed",
        "rate_hz" => "--rate",
        "t_max_s" => "--t-max",
        "range.tn_s" => "--range-tn",
        "range.sigma_am" => "--range-sigma-am",
        "range.sigma_n" => "--range-noise",
        "azimuth.tn_s" => "--az-tn",
        "azimuth.sigma_am" => "--az-sigma-am",
        "azimuth.sigma_n" => "--az-noise",
        _ => "argument",
    }
}

/// Writes the `plan` CSV.
pub fn plan(args: &PlanArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    use crate::radar::plan::{ellipse, plan};
    use crate::radar::{Channel, RadarScenario};
    let rs = RadarScenario {
        x0_m: args.x0,
        y0_m: args.y0,
        heading_deg: args.heading,
        speed_mps: args.speed,
        rate_hz: args.rate,
        t_max_s: args.t_max,
        range: Channel {
            svme: args.range_shape,
            tn_s: args.range_tn,
            sigma_am: args.range_sigma_am,
            sigma_n: args.range_noise,
        },
        azimuth: Channel { svme: args.az_shape, tn_s: args.az_tn, sigma_am: args.az_sigma_am, sigma_n: args.az_noise },
        seed: args.seed,
    };
    rs.validate().map_err(|e| usage(format!("{} = {}: {}", plan_flag(e.field), e.value, e.range)))?;
    let kind = estimator_of(&args.estimator, "--estimator")?;
    let cursor = args.cursor.unwrap_or(rs.t_max_s);
    if !(cursor.is_finite() && cursor > 0.0 && cursor <= rs.t_max_s) {
        return Err(usage(format!("--cursor = {cursor}: must be > 0 s and ≤ --t-max ({} s)", rs.t_max_s)));
    }
    if args.runs > 100_000 {
        return Err(usage(format!("--runs = {}: must be between 0 and 100,000", args.runs)));
    }
    if args.tracks > 100 {
        return Err(usage(format!("--tracks = {}: must be between 0 and 100", args.tracks)));
    }
    let mut kinds = vec![EstimatorKind::FixedSample, EstimatorKind::Recursive];
    if !kinds.contains(&kind) {
        kinds.push(kind);
    }
    let p = plan(&rs, &kinds, kind, cursor, args.tracks, args.runs);
    let mut text = String::from(csv::PLAN_HEADER);
    text.push('\n');
    let mut rows = |name: &str, t: &mut dyn Iterator<Item = f64>, pts: &[[f64; 2]]| {
        for (tt, q) in t.zip(pts) {
            text.push_str(&format!("{name},{tt},{},{}\n", q[0], q[1]));
        }
    };
    rows("truth", &mut p.t_s.iter().copied(), &p.truth);
    rows("plots", &mut p.t_s.iter().copied(), &p.plots);
    for (k, track) in &p.tracks {
        rows(&format!("estimate_{}", k.name()), &mut p.t_s.iter().skip(1).copied(), track);
    }
    for (i, track) in p.faded.iter().enumerate() {
        rows(&format!("mc_track_{}", i + 1), &mut p.t_s.iter().skip(1).copied(), track);
    }
    let e = &p.ellipse;
    rows("centre", &mut std::iter::once(e.t_s), &[e.centre]);
    rows("truth_at_cursor", &mut std::iter::once(e.t_s), &[e.truth]);
    for (name, cov, k) in [
        ("ellipse_total_1sigma", &e.total, 1.0),
        ("ellipse_total_2sigma", &e.total, 2.0),
        ("ellipse_svme_1sigma", &e.svme, 1.0),
        ("ellipse_svme_2sigma", &e.svme, 2.0),
        ("ellipse_noise_1sigma", &e.noise, 1.0),
        ("ellipse_noise_2sigma", &e.noise, 2.0),
    ] {
        rows(name, &mut std::iter::repeat(e.t_s), &ellipse(e.centre, cov, k, 72));
    }
    rows("mc_scatter", &mut std::iter::repeat(e.t_s), &p.scatter);
    write_all(out, &text)
}

/// Parses the arguments and runs a subcommand; returns the process exit code.
/// `None` means no subcommand was given (the caller opens the app or prints help).
pub fn main_with_args(args: impl IntoIterator<Item = std::ffi::OsString>) -> Option<i32> {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            return Some(match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    let _ = e.print();
                    0
                }
                _ => {
                    let rendered = e.render().to_string();
                    // One line: clap's first paragraph (a missing argument is named on its second line).
                    let para: Vec<&str> =
                        rendered.lines().take_while(|l| !l.trim().is_empty()).map(str::trim).collect();
                    let line = if para.is_empty() { "error: bad arguments".to_owned() } else { para.join(" ") };
                    eprintln!("{line}");
                    EXIT_USAGE
                }
            });
        }
    };
    let command = cli.command?;
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    let result = match &command {
        Command::Curves(a) => curves(a, &mut lock),
        Command::Mc(a) => mc(a, &mut lock),
        Command::Sweep(a) => sweep(a, &mut lock),
        Command::Plan(a) => plan(a, &mut lock),
        Command::Digest => write_all(&mut lock, &format!("{}\n", crate::analysis::digest::reference_digest())),
        Command::Errata => write_all(&mut lock, &format!("{}\n", crate::paper::errata::markdown())),
    };
    Some(match result {
        Ok(()) => 0,
        Err(UsageError(msg)) => {
            eprintln!("error: {msg}");
            EXIT_USAGE
        }
    })
}

/// The help text, for `svme-lab` with no arguments when there is no app.
pub fn print_help() {
    use clap::CommandFactory as _;
    let _ = Cli::command().print_help();
}
