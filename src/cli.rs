//! The headless command line: `svme-lab curves`, `mc`, `sweep`, `budget` and `plan` write CSV to stdout;
//! `svme-lab figure` writes an SVG or PNG figure.
//!
//! Bad arguments give one line on stderr naming the argument and its valid range,
//! exit code 2, and nothing on stdout.

use std::io::{IsTerminal as _, Write};

use clap::{Args, Parser, Subcommand};

use crate::analysis::conditioning::{self, CurvesMonitor};
use crate::analysis::csv;
use crate::analysis::exact::CurveStream;
use crate::analysis::sweep::{SweepJob, SweepSpec};
use crate::model::scenario::SizeCheck;
use crate::model::{Scenario, Source, SvmeModel};
use crate::study::Study;
use crate::study::flags::{PlanFlags, ScenarioFlags, parse_source};
use crate::study::run::{self, CurvesMethod, SweepFlags, read_study};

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
    /// Error budget as CSV: each source's share of the position and velocity error variance,
    /// the noise's and the total, per estimator, at the last sample or at `--t`
    /// (`source,estimator,pos_rms,vel_rms,pos_share,vel_share,pos_rms_without,vel_rms_without`).
    Budget(BudgetArgs),
    /// Radar plan view as CSV: true track, plots, estimated tracks, Monte Carlo tracks and
    /// scatter, and the error ellipses at a time cursor (`series,t,x_m,y_m`).
    Plan(PlanArgs),
    /// An error-view plot (RMS total, SVME and noise parts of each estimator's exact curves)
    /// as an SVG or PNG figure file.
    Figure(FigureArgs),
    /// Prints a hash of a fixed set of computations, to check that another build (the
    /// browser's `#selftest`) computes the same bits.
    Digest,
    /// Prints the equation section of `docs/errata.md` (Markdown), generated from the
    /// paper's equations as printed and as corrected (`core/src/paper/errata.rs`).
    Errata,
    /// Times the app's full recompute as the browser's `#bench` does (same cases, same
    /// warm-up, the median), to compare native and browser in one session.
    #[cfg(feature = "gui")]
    Bench,
}

/// Scenario options shared by the subcommands. Without `--scenario` the defaults are the
/// ones shown; with it, a flag given overrides the file's value and the rest come from it.
#[derive(Args, Debug, Clone)]
pub struct ScenarioArgs {
    /// A study or scenario file (JSON, as the app saves it); the flags below override its values.
    #[arg(long, value_name = "FILE.json")]
    pub scenario: Option<std::path::PathBuf>,
    /// SVME model: sine, linear, constant, gauss-markov (default: sine).
    #[arg(long, value_parser = parse_shape)]
    pub shape: Option<SvmeModel>,
    /// SVME correlation interval Tn, s (0.001 … 1e7; default: 60).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    pub tn: Option<f64>,
    /// RMS of the SVME amplitude σ_am, u (0 … 1e9; default: 1).
    #[arg(long = "sigma-am", value_parser = parse_f64, allow_hyphen_values = true)]
    pub sigma_am: Option<f64>,
    /// Sample rate, Hz (0.001 … 1e5; default: 10).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    pub rate: Option<f64>,
    /// RMS of the white measurement noise σ_n, u (0 … 1e9; default: 0).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    pub noise: Option<f64>,
    /// Tracking time, s (default: Tn; with --scenario, the file's, which follows --tn when the file has t_max_s = tn_s).
    #[arg(long = "t-max", value_parser = parse_f64, allow_hyphen_values = true)]
    pub t_max: Option<f64>,
    /// True coordinate at t = 0, u (|u0| ≤ 1e12; default: 10000).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    pub u0: Option<f64>,
    /// True coordinate rate, u/s (|u̇| ≤ 1e9; default: −150).
    #[arg(long = "u-dot", value_parser = parse_f64, allow_hyphen_values = true)]
    pub u_dot: Option<f64>,
    /// Process noise density of the Kalman, augmented and consider filters, u²/s³ (0 … 1e12; default: 0).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    pub q: Option<f64>,
    /// Memory limit of the memory-limited filter, samples (2 … 1e9; default: 100).
    #[arg(long = "n-max", value_parser = parse_count, allow_hyphen_values = true)]
    pub n_max: Option<usize>,
    /// Calibration measurement rate for the augmented filter, Hz (off when absent).
    #[arg(long = "cal-rate", value_parser = parse_f64, allow_hyphen_values = true)]
    pub cal_rate: Option<f64>,
    /// RMS noise of a calibration measurement, u (> 0; default: 0.2).
    #[arg(long = "cal-noise", value_parser = parse_f64, allow_hyphen_values = true)]
    pub cal_noise: Option<f64>,
    /// Random seed (default: 1).
    #[arg(long, value_parser = parse_seed, allow_hyphen_values = true)]
    pub seed: Option<u64>,
    /// An error source, NAME:MODEL:TN:SIGMA_AM[:unmodelled] (repeatable; MODEL: linear, sine,
    /// sine-phase, constant, gauss-markov; TN s, SIGMA_AM u; `:unmodelled` keeps it out of the
    /// augmented and consider filters). Given, the sources replace --shape/--tn/--sigma-am and
    /// the file's; --t-max then defaults to the first source's TN.
    #[arg(long = "source", value_name = "NAME:MODEL:TN:SIGMA_AM", value_parser = parse_source, allow_hyphen_values = true)]
    pub sources: Vec<Source>,
}

/// Options of `budget`.
#[derive(Args, Debug)]
pub struct BudgetArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Time of the budget, s: the last sample at or before it (default: the last sample).
    #[arg(long = "t", value_parser = parse_f64, allow_hyphen_values = true)]
    t: Option<f64>,
    /// ls | recursive | memory | kalman | augmented | consider (repeatable; default: the
    /// file's estimators, or all).
    #[arg(long = "estimator")]
    estimators: Vec<String>,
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
    #[arg(long, default_value_t = 200, value_parser = parse_count, allow_hyphen_values = true)]
    points: usize,
    /// Discrete methods: write every K-th sample (and the last) (≥ 1).
    #[arg(long, default_value_t = 1, value_parser = parse_count, allow_hyphen_values = true)]
    every: usize,
}

/// Options of `figure`.
#[derive(Args, Debug)]
pub struct FigureArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// The plot: velocity, position (now), position0 (at epoch 0).
    #[arg(long, default_value = "velocity")]
    plot: String,
    /// Estimators, comma-separated: ls, recursive, memory, kalman, augmented, consider
    /// (default: the file's, or all but kalman as the app starts).
    #[arg(long, value_delimiter = ',')]
    estimators: Option<Vec<String>>,
    /// The file to write; `.png` writes a PNG, anything else an SVG; `-` writes the SVG to stdout.
    #[arg(long, value_name = "FILE")]
    out: std::path::PathBuf,
    /// Width×height in px (16 … 16384 each), e.g. 1200x800.
    #[arg(long, default_value = "1200x800", value_parser = parse_size)]
    size: (u32, u32),
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("'{s}' is not WIDTHxHEIGHT with each between 16 and 16384, e.g. 1200x800");
    let (w, h) = s.trim().split_once(['x', 'X', '×']).ok_or_else(bad)?;
    let (w, h) = (w.trim().parse::<u32>().map_err(|_| bad())?, h.trim().parse::<u32>().map_err(|_| bad())?);
    use crate::model::ranges::{FIGURE_HEIGHT_PX, FIGURE_WIDTH_PX};
    let ok = FIGURE_WIDTH_PX.contains(f64::from(w)) && FIGURE_HEIGHT_PX.contains(f64::from(h));
    if ok { Ok((w, h)) } else { Err(bad()) }
}

/// Options of `mc`.
#[derive(Args, Debug)]
pub struct McArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Number of runs (1 … 1,000,000; default: 1000, or the file's mc.runs).
    #[arg(long, value_parser = parse_count, allow_hyphen_values = true)]
    runs: Option<usize>,
    /// ls | recursive | memory | kalman | augmented | consider.
    #[arg(long, default_value = "kalman")]
    estimator: String,
    /// Write every K-th sample (and the last) (≥ 1).
    #[arg(long, default_value_t = 1, value_parser = parse_count, allow_hyphen_values = true)]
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
    /// Horizontal axis, name:lo..hi:lin|log:n (name: tn, sigma-am, rate, noise, t-max, q, n-max, cal-rate, cal-noise);
    /// with --scenario, the file's sweep.x when absent.
    #[arg(long = "x", allow_hyphen_values = true, required_unless_present = "scenario")]
    x: Option<String>,
    /// Vertical axis, same form as --x (with --scenario, the file's sweep.y when absent).
    #[arg(long = "y", allow_hyphen_values = true, required_unless_present = "scenario")]
    y: Option<String>,
    /// total_rms_vel | svme_rms_vel | noise_rms_vel | total_rms_pos | svme_rms_pos | noise_rms_pos |
    /// augmented_gain_vel | augmented_gain_pos | mean_nees (at the last sample; default: total_rms_vel,
    /// or the file's sweep.metric).
    #[arg(long)]
    metric: Option<String>,
    /// The estimator the metric is of: ls | recursive | memory | kalman | augmented | consider
    /// (default: recursive, or the file's sweep.estimator).
    #[arg(long)]
    estimator: Option<String>,
    /// Run on one thread (the numbers are the same either way).
    #[arg(long)]
    serial: bool,
}

/// Options of `plan`. Range in m, azimuth in mrad; x east, y north; headings clockwise from north.
/// With `--scenario`, the file's `radar` settings replace the defaults shown.
#[derive(Args, Debug)]
pub struct PlanArgs {
    /// A study file (JSON, as the app saves it): its radar settings; the flags below override them.
    #[arg(long, value_name = "FILE.json")]
    scenario: Option<std::path::PathBuf>,
    /// Target east coordinate at t = 0, m (|x0| ≤ 1e7; default: 30000).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    x0: Option<f64>,
    /// Target north coordinate at t = 0, m (|y0| ≤ 1e7; default: 40000).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    y0: Option<f64>,
    /// Course, degrees clockwise from north (−360 … 360; default: 225).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    heading: Option<f64>,
    /// Speed, m/s (0 … 1e4; default: 250).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    speed: Option<f64>,
    /// Revisit rate, Hz (default: 1).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    rate: Option<f64>,
    /// Tracking time, s (default: 60).
    #[arg(long = "t-max", value_parser = parse_f64, allow_hyphen_values = true)]
    t_max: Option<f64>,
    /// Range SVME model: sine, linear, constant, gauss-markov (default: sine).
    #[arg(long = "range-shape", value_parser = parse_shape)]
    range_shape: Option<SvmeModel>,
    /// Range SVME correlation interval, s (default: 60).
    #[arg(long = "range-tn", value_parser = parse_f64, allow_hyphen_values = true)]
    range_tn: Option<f64>,
    /// Range SVME RMS amplitude, m (default: 20).
    #[arg(long = "range-sigma-am", value_parser = parse_f64, allow_hyphen_values = true)]
    range_sigma_am: Option<f64>,
    /// Range white noise RMS, m (default: 10).
    #[arg(long = "range-noise", value_parser = parse_f64, allow_hyphen_values = true)]
    range_noise: Option<f64>,
    /// Azimuth SVME model: sine, linear, constant, gauss-markov (default: linear).
    #[arg(long = "az-shape", value_parser = parse_shape)]
    az_shape: Option<SvmeModel>,
    /// Azimuth SVME correlation interval, s (default: 60).
    #[arg(long = "az-tn", value_parser = parse_f64, allow_hyphen_values = true)]
    az_tn: Option<f64>,
    /// Azimuth SVME RMS amplitude, mrad (default: 1).
    #[arg(long = "az-sigma-am", value_parser = parse_f64, allow_hyphen_values = true)]
    az_sigma_am: Option<f64>,
    /// Azimuth white noise RMS, mrad (default: 0.5).
    #[arg(long = "az-noise", value_parser = parse_f64, allow_hyphen_values = true)]
    az_noise: Option<f64>,
    /// Estimator of both channels for the ellipses, Monte Carlo tracks and scatter (default: recursive).
    #[arg(long)]
    estimator: Option<String>,
    /// Time of the ellipses, s (default: the end of tracking).
    #[arg(long, value_parser = parse_f64, allow_hyphen_values = true)]
    cursor: Option<f64>,
    /// Monte Carlo runs for the scatter at the cursor (0 … 100,000; default: 500).
    #[arg(long, value_parser = parse_count, allow_hyphen_values = true)]
    runs: Option<usize>,
    /// Faded Monte Carlo tracks (0 … 100; default: 8).
    #[arg(long, value_parser = parse_count, allow_hyphen_values = true)]
    tracks: Option<usize>,
    /// Random seed (default: 1).
    #[arg(long, value_parser = parse_seed, allow_hyphen_values = true)]
    seed: Option<u64>,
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

impl ScenarioArgs {
    /// The flags as the core's optional values.
    pub fn flags(&self) -> ScenarioFlags {
        ScenarioFlags {
            shape: self.shape,
            tn: self.tn,
            sigma_am: self.sigma_am,
            rate: self.rate,
            noise: self.noise,
            t_max: self.t_max,
            u0: self.u0,
            u_dot: self.u_dot,
            q: self.q,
            n_max: self.n_max,
            cal_rate: self.cal_rate,
            cal_noise: self.cal_noise,
            seed: self.seed,
            sources: self.sources.clone(),
        }
    }

    /// The study file, when `--scenario` is given.
    pub fn study(&self) -> Result<Option<Study>, UsageError> {
        self.scenario.as_deref().map(read_study).transpose().map_err(UsageError)
    }

    /// The scenario these options describe (over the file's, if any), validated.
    pub fn scenario(&self) -> Result<Scenario, UsageError> {
        let study = self.study()?;
        Ok(self.flags().resolve(study.as_ref()).map_err(UsageError)?.scenario)
    }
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
    let study = args.scenario.study()?;
    let first = args.scenario.sources.first().map(|src| src.model.to_svme().0);
    let shape = args.scenario.shape.or(first).or(study.as_ref().map(|st| st.scenario.svme)).unwrap_or(SvmeModel::Sine);
    let method = run::curves_method(&args.method, shape).map_err(UsageError)?;
    let size = if matches!(method, CurvesMethod::Closed(_)) { SizeCheck::ClosedForm } else { SizeCheck::Streamed };
    let s = args.scenario.flags().resolve_with(study.as_ref(), size).map_err(UsageError)?.scenario;
    let kind = match method {
        CurvesMethod::Closed(_) if !s.is_single_source() => {
            return Err(usage(format!(
                "--method {}: the closed forms are of one source of a classic model (sine, linear, constant); this scenario has {} source(s){}: use an estimator's exact curves",
                args.method,
                s.n_sources(),
                if s.random_phase { " with a random phase" } else { "" }
            )));
        }
        CurvesMethod::Closed(_) => {
            let text = run::curves(&s, &args.method, args.points, args.every).map_err(UsageError)?.to_csv();
            return write_all(out, &text);
        }
        CurvesMethod::Exact(kind) => kind,
    };
    if args.every == 0 {
        return Err(usage("--every = 0: must be a whole number ≥ 1"));
    }
    let mut sink = Sink::new(out);
    let mut text = String::with_capacity(1 << 12);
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

/// Writes the `budget` CSV.
pub fn budget(args: &BudgetArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    let study = args.scenario.study()?;
    let s = args.scenario.flags().resolve(study.as_ref()).map_err(UsageError)?.scenario;
    let text = run::budget(&s, &args.estimators, args.t, study.as_ref()).map_err(UsageError)?.to_csv();
    write_all(out, &text)
}

/// Runs the Monte Carlo and writes its CSV.
pub fn mc(args: &McArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    let study = args.scenario.study()?;
    // The Monte Carlo streams its tracks: no sample cap (its outputs and run × samples are capped).
    let s = args.scenario.flags().resolve_with(study.as_ref(), SizeCheck::Streamed).map_err(UsageError)?.scenario;
    let mut job = run::mc_job(&s, &args.estimator, args.runs, args.every, study.as_ref()).map_err(UsageError)?;
    let mut bar = Progress::new(job.runs(), "runs");
    job.run_all(!args.serial, |done| bar.show(done));
    bar.finish();
    let result = job.result();
    let (table, monitor) = run::mc_table(&s, &result);
    let text = table.to_csv();
    write_all(out, &text)?;
    monitor.warn();
    Ok(())
}

/// The sweep these options describe, validated at every grid point.
pub fn sweep_spec(args: &SweepArgs) -> Result<SweepSpec, UsageError> {
    let study = args.scenario.study()?;
    let base = args.scenario.flags().resolve(study.as_ref()).map_err(UsageError)?;
    let flags = SweepFlags {
        x: args.x.clone(),
        y: args.y.clone(),
        metric: args.metric.clone(),
        estimator: args.estimator.clone(),
    };
    run::sweep_spec(&base, &flags, study.as_ref()).map_err(UsageError)
}

/// Runs a sweep and writes its CSV.
pub fn sweep(args: &SweepArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    let spec = sweep_spec(args)?;
    let mut job = SweepJob::new(spec.clone()).map_err(|e| usage(e.to_string()))?;
    let mut bar = Progress::new(job.cells(), "grid points");
    job.run_all(!args.serial, |done| bar.show(done));
    bar.finish();
    let r = job.result();
    let flags = run::sweep_reliable(&spec, &r, !args.serial);
    let mut sink = Sink::new(out);
    let mut text = String::with_capacity(1 << 12);
    text.push_str(csv::SWEEP_RELIABLE_HEADER);
    text.push('\n');
    let mut unreliable = 0;
    for (iy, &y) in r.ys.iter().enumerate() {
        for (ix, &x) in r.xs.iter().enumerate() {
            let ok = flags.get(iy * r.xs.len() + ix).copied().unwrap_or(true);
            unreliable += usize::from(!ok);
            for (i, v) in [x, y, r.get(ix, iy)].into_iter().enumerate() {
                if i > 0 {
                    text.push(',');
                }
                csv::write_number(&mut text, v);
            }
            text.push_str(if ok { ",1\n" } else { ",0\n" });
        }
        sink.write(&mut text)?;
        if sink.closed {
            return Ok(());
        }
    }
    if unreliable > 0 {
        let names: Vec<&str> = run::sweep_estimators(&spec).iter().map(|k| k.label()).collect();
        eprintln!(
            "warning: {} is unstable at {unreliable} of {} grid points: rounding decides their value (reliable = 0)",
            names.join(" or "),
            flags.len()
        );
    }
    sink.finish()
}

impl PlanArgs {
    /// The flags as the core's optional values.
    fn flags(&self) -> PlanFlags {
        PlanFlags {
            x0: self.x0,
            y0: self.y0,
            heading: self.heading,
            speed: self.speed,
            rate: self.rate,
            t_max: self.t_max,
            range_shape: self.range_shape,
            range_tn: self.range_tn,
            range_sigma_am: self.range_sigma_am,
            range_noise: self.range_noise,
            az_shape: self.az_shape,
            az_tn: self.az_tn,
            az_sigma_am: self.az_sigma_am,
            az_noise: self.az_noise,
            estimator: self.estimator.clone(),
            cursor: self.cursor,
            runs: self.runs,
            tracks: self.tracks,
            seed: self.seed,
        }
    }
}

/// Writes an error-view plot as an SVG (to `--out`, or stdout for `-`) or a PNG.
pub fn figure(args: &FigureArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    use crate::figure::errors::{ErrorPlot, error_figure};
    let plot = ErrorPlot::from_name(&args.plot)
        .ok_or_else(|| usage(format!("--plot '{}' is unknown: one of velocity, position, position0", args.plot)))?;
    let study = args.scenario.study()?;
    let s = args.scenario.flags().resolve(study.as_ref()).map_err(UsageError)?.scenario;
    let kinds: Vec<crate::EstimatorKind> = match (&args.estimators, &study) {
        (Some(names), _) => names
            .iter()
            .map(|n| {
                crate::EstimatorKind::from_name(n.trim()).ok_or_else(|| {
                    usage(format!("--estimators '{n}' is unknown: ls, recursive, memory, kalman, augmented, consider"))
                })
            })
            .collect::<Result<_, _>>()?,
        (None, Some(st)) => st.estimators.clone(),
        (None, None) => crate::EstimatorKind::ALL.into_iter().filter(|&k| k != crate::EstimatorKind::Kalman).collect(),
    };
    let fig = error_figure(&s, plot, &kinds);
    let (w, h) = args.size;
    if args.out.as_os_str() == "-" {
        return write_all(out, &fig.to_svg(w, h));
    }
    let is_png = args.out.extension().is_some_and(|e| e.eq_ignore_ascii_case("png"));
    let bytes = if is_png { png_bytes(&fig, w, h)? } else { fig.to_svg(w, h).into_bytes() };
    std::fs::write(&args.out, bytes).map_err(|e| usage(format!("cannot write {}: {e}", args.out.display())))
}

#[cfg(feature = "png-figures")]
fn png_bytes(fig: &crate::figure::Figure, w: u32, h: u32) -> Result<Vec<u8>, UsageError> {
    fig.to_png(w, h).map_err(|e| usage(e.to_string()))
}

#[cfg(not(feature = "png-figures"))]
fn png_bytes(_: &crate::figure::Figure, _: u32, _: u32) -> Result<Vec<u8>, UsageError> {
    Err(usage("--out *.png: this build has no PNG figures (feature png-figures); write an .svg"))
}

/// Writes the `plan` CSV.
pub fn plan(args: &PlanArgs, out: &mut dyn Write) -> Result<(), UsageError> {
    let study = args.scenario.as_deref().map(read_study).transpose().map_err(UsageError)?;
    let req = args.flags().resolve(study.as_ref()).map_err(UsageError)?;
    let text = run::plan_series(&req).to_csv();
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
        Command::Budget(a) => budget(a, &mut lock),
        Command::Figure(a) => figure(a, &mut lock),
        Command::Digest => write_all(&mut lock, &format!("{}\n", crate::analysis::digest::reference_digest())),
        Command::Errata => write_all(&mut lock, &format!("{}\n", crate::paper::errata::markdown())),
        #[cfg(feature = "gui")]
        Command::Bench => write_all(&mut lock, &format!("{}\n", crate::app::bench::run().0)),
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
