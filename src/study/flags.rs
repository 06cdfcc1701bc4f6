//! The command-line flags of a scenario and of a radar plan, as optional values over a
//! base (a study file, or the defaults), shared by the CLI and the Python package: the
//! same rules give the same scenario and the same messages.
//!
//! A message names the flag the user gave; a value the user did not give is named with
//! where it came from: `--t-max (default: --tn)`, `--rate (from the scenario file)`.

use super::names::{ESTIMATOR_NAMES, estimator_from_name};
use super::{PlanSettings, Study};
use crate::estimate::EstimatorKind;
use crate::model::scenario::{MAX_SAMPLES, SizeCheck, number_text};
use crate::model::{Calibration, Scenario, ScenarioError, Source, SourceModel, SvmeModel};
use crate::radar::{Channel, RadarScenario};

/// Calibration noise when `--cal-rate` turns calibration on and neither `--cal-noise` nor the
/// file gives it, u.
pub const DEFAULT_CAL_NOISE: f64 = 0.2;

/// The scenario flags (`--tn`, `--rate`…); `None` is a flag not given.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ScenarioFlags {
    /// `--shape`.
    pub shape: Option<SvmeModel>,
    /// `--tn`, s.
    pub tn: Option<f64>,
    /// `--sigma-am`, u.
    pub sigma_am: Option<f64>,
    /// `--rate`, Hz.
    pub rate: Option<f64>,
    /// `--noise`, u.
    pub noise: Option<f64>,
    /// `--t-max`, s.
    pub t_max: Option<f64>,
    /// `--u0`, u.
    pub u0: Option<f64>,
    /// `--u-dot`, u/s.
    pub u_dot: Option<f64>,
    /// `--q`, u²/s³.
    pub q: Option<f64>,
    /// `--n-max`, samples.
    pub n_max: Option<usize>,
    /// `--cal-rate`, Hz.
    pub cal_rate: Option<f64>,
    /// `--cal-noise`, u.
    pub cal_noise: Option<f64>,
    /// `--seed`.
    pub seed: Option<u64>,
    /// `--source` (repeatable): when given, every error source, replacing the file's
    /// sources and the single source of `--shape`, `--tn`, `--sigma-am`.
    pub sources: Vec<Source>,
}

/// The form of `--source`, for messages.
pub const SOURCE_FORM: &str = "NAME:MODEL:TN:SIGMA_AM[:unmodelled]";

/// Parses one `--source NAME:MODEL:TN:SIGMA_AM[:unmodelled]` (MODEL one of
/// [`SourceModel::NAMES`]); the ranges are checked with the scenario (naming the source).
pub fn parse_source(text: &str) -> Result<Source, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let bad = |what: String| format!("'{}': {what}", crate::model::ranges::quote(text));
    if !(4..=5).contains(&parts.len()) {
        return Err(bad(format!("must be {SOURCE_FORM}")));
    }
    let name = parts[0].trim();
    if let Some(problem) = crate::model::source::name_problem(name) {
        return Err(bad(format!("NAME '{name}' {problem}")));
    }
    let model = SourceModel::from_name(parts[1].trim())
        .ok_or_else(|| bad(format!("MODEL '{}' is unknown: one of {}", parts[1], SourceModel::NAMES)))?;
    let number =
        |what: &str, v: &str| v.trim().parse::<f64>().map_err(|_| bad(format!("{what} '{v}' is not a number")));
    let tn_s = number("TN", parts[2])?;
    let sigma_am = number("SIGMA_AM", parts[3])?;
    let modelled = match parts.get(4).map(|s| s.trim()) {
        None | Some("modelled") => true,
        Some("unmodelled") => false,
        Some(other) => return Err(bad(format!("'{other}' must be 'unmodelled' (or absent)"))),
    };
    Ok(Source { name: name.to_owned(), model, tn_s, sigma_am, modelled })
}

/// A resolved scenario and what the sweep needs to know of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    /// The scenario, valid.
    pub scenario: Scenario,
    /// The tracking time follows `Tn` (not given, and the defaults' or the file's `t_max_s = tn_s`).
    pub t_max_follows_tn: bool,
}

/// The flag of a scenario field.
pub fn flag_of(field: &str) -> &'static str {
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

/// Where a value the user did not give came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Origin {
    /// The user gave the flag.
    Given,
    /// The scenario file.
    File,
    /// The built-in default.
    Default,
}

/// `--flag`, with where its value came from when the user did not give it.
pub fn named(flag: &str, origin: Origin) -> String {
    match origin {
        Origin::Given => flag.to_owned(),
        Origin::File => format!("{flag} (from the scenario file)"),
        Origin::Default => format!("{flag} (default)"),
    }
}

fn origin<T>(flag: &Option<T>, file: bool) -> Origin {
    match (flag.is_some(), file) {
        (true, _) => Origin::Given,
        (false, true) => Origin::File,
        (false, false) => Origin::Default,
    }
}

/// [`message`]; a track too long to hold in memory also says what would fit and that
/// `curves` and `mc` stream any length.
fn size_message(s: &Scenario, e: &ScenarioError, name: String) -> String {
    let base = message(e, name);
    if e.field == "t_max_s" && s.t_max_s * s.rate_hz + 1.0 > MAX_SAMPLES as f64 {
        let fits = (MAX_SAMPLES as f64 - 1.0) / s.rate_hz;
        return format!(
            "{base} (this command holds the track in memory: at --rate {} that is --t-max ≤ {} s; `curves` and `mc` stream any length)",
            number_text(s.rate_hz),
            crate::analysis::conditioning::short_number(fits)
        );
    }
    base
}

/// The one-line message of a scenario field out of range.
fn message(e: &ScenarioError, name: String) -> String {
    format!("{name} = {}: {}", e.value, e.range)
}

impl ScenarioFlags {
    /// The scenario: the study's (or the default one) with the given flags over it, then
    /// validated. Without a study, `--t-max` defaults to `--tn` (as the CLI always did);
    /// with one, to the file's `t_max_s`, which follows `--tn` when the file has
    /// `t_max_s = tn_s` (the app's rule for the paper's setting).
    pub fn resolve(&self, study: Option<&Study>) -> Result<Resolved, String> {
        self.resolve_with(study, SizeCheck::Stored)
    }

    /// [`Self::resolve`] with the size limits of one use (streamed curves have no sample
    /// cap, closed forms no sample condition at all).
    pub fn resolve_with(&self, study: Option<&Study>, size: SizeCheck) -> Result<Resolved, String> {
        let file = study.is_some();
        let base = study.map_or_else(Scenario::default, |st| st.scenario.clone());
        let base_follows = !file || (base.t_max_s - base.tn_s).abs() <= 1e-9 * base.tn_s;
        let mut s = base.clone();
        if !self.sources.is_empty() {
            for (flag, given) in [
                ("--shape", self.shape.is_some()),
                ("--tn", self.tn.is_some()),
                ("--sigma-am", self.sigma_am.is_some()),
            ] {
                if given {
                    return Err(format!(
                        "{flag} cannot be combined with --source: give every source as --source {SOURCE_FORM}"
                    ));
                }
            }
            s.set_sources(self.sources.clone());
        }
        if let Some(v) = self.shape {
            s.svme = v;
        }
        set(&mut s.tn_s, self.tn);
        set(&mut s.sigma_am, self.sigma_am);
        set(&mut s.rate_hz, self.rate);
        set(&mut s.sigma_n, self.noise);
        set(&mut s.u0, self.u0);
        set(&mut s.u_dot, self.u_dot);
        set(&mut s.estimators.q, self.q);
        set(&mut s.estimators.n_max, self.n_max);
        set(&mut s.seed, self.seed);
        let t_max_follows_tn = self.t_max.is_none() && base_follows;
        s.t_max_s = match self.t_max {
            Some(t) => t,
            None if base_follows => s.tn_s,
            None => base.t_max_s,
        };
        let base_cal = base.estimators.calibration;
        s.estimators.calibration = match (self.cal_rate, base_cal) {
            (Some(rate_hz), cal) => Some(Calibration {
                rate_hz,
                sigma: self.cal_noise.or(cal.map(|c| c.sigma)).unwrap_or(DEFAULT_CAL_NOISE),
            }),
            (None, Some(cal)) => Some(Calibration { sigma: self.cal_noise.unwrap_or(cal.sigma), ..cal }),
            (None, None) => None,
        };
        s.validate_with(size).map_err(|e| size_message(&s, &e, self.name_of(e.field, file, t_max_follows_tn)))?;
        Ok(Resolved { scenario: s, t_max_follows_tn })
    }

    /// The name of a scenario field in a message, with the origin of its value.
    pub fn name_of(&self, field: &str, file: bool, t_max_follows_tn: bool) -> String {
        let by_flag = !self.sources.is_empty();
        if field.starts_with("sources") || (by_flag && matches!(field, "tn_s" | "sigma_am")) {
            let path = if field.starts_with("sources") {
                field.to_owned()
            } else {
                let name = self.sources.first().map_or("", |s| s.name.as_str());
                format!("sources[0] \"{name}\".{field}")
            };
            return if by_flag { format!("--source {path}") } else { format!("{path} (from the scenario file)") };
        }
        let o = match field {
            "tn_s" => origin(&self.tn, file),
            "sigma_am" => origin(&self.sigma_am, file),
            "rate_hz" => origin(&self.rate, file),
            "sigma_n" => origin(&self.noise, file),
            "t_max_s" if self.t_max.is_none() && t_max_follows_tn => return "--t-max (default: --tn)".to_owned(),
            "t_max_s" => origin(&self.t_max, file),
            "u0" => origin(&self.u0, file),
            "u_dot" => origin(&self.u_dot, file),
            "n_max" => origin(&self.n_max, file),
            "q" => origin(&self.q, file),
            "calibration.rate_hz" => origin(&self.cal_rate, file),
            "calibration.sigma" => origin(&self.cal_noise, file),
            _ => Origin::Given,
        };
        named(flag_of(field), o)
    }
}

fn set<T>(slot: &mut T, v: Option<T>) {
    if let Some(v) = v {
        *slot = v;
    }
}

/// Parses an estimator name given to `flag`.
pub fn estimator_flag(name: &str, flag: &str) -> Result<EstimatorKind, String> {
    estimator_from_name(name).ok_or_else(|| format!("{flag} '{name}' is unknown: one of {ESTIMATOR_NAMES}"))
}

/// The `plan` flags; `None` is a flag not given.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlanFlags {
    /// `--x0`, m.
    pub x0: Option<f64>,
    /// `--y0`, m.
    pub y0: Option<f64>,
    /// `--heading`, degrees clockwise from north.
    pub heading: Option<f64>,
    /// `--speed`, m/s.
    pub speed: Option<f64>,
    /// `--rate`, Hz.
    pub rate: Option<f64>,
    /// `--t-max`, s.
    pub t_max: Option<f64>,
    /// `--range-shape`.
    pub range_shape: Option<SvmeModel>,
    /// `--range-tn`, s.
    pub range_tn: Option<f64>,
    /// `--range-sigma-am`, m.
    pub range_sigma_am: Option<f64>,
    /// `--range-noise`, m.
    pub range_noise: Option<f64>,
    /// `--az-shape`.
    pub az_shape: Option<SvmeModel>,
    /// `--az-tn`, s.
    pub az_tn: Option<f64>,
    /// `--az-sigma-am`, mrad.
    pub az_sigma_am: Option<f64>,
    /// `--az-noise`, mrad.
    pub az_noise: Option<f64>,
    /// `--estimator`.
    pub estimator: Option<String>,
    /// `--cursor`, s.
    pub cursor: Option<f64>,
    /// `--runs`.
    pub runs: Option<usize>,
    /// `--tracks`.
    pub tracks: Option<usize>,
    /// `--seed`.
    pub seed: Option<u64>,
}

/// A resolved, valid plan request.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanRequest {
    /// The radar scenario.
    pub scenario: RadarScenario,
    /// The ellipse estimator.
    pub estimator: EstimatorKind,
    /// Time of the ellipses, s.
    pub cursor_s: f64,
    /// Monte Carlo runs of the scatter.
    pub runs: usize,
    /// Faded Monte Carlo tracks.
    pub tracks: usize,
}

impl PlanFlags {
    /// The plan: the study's radar settings (or the defaults) with the given flags over them, validated.
    pub fn resolve(&self, study: Option<&Study>) -> Result<PlanRequest, String> {
        let file = study.is_some();
        let base = study.map_or_else(PlanSettings::default, |st| st.radar.clone());
        let mut rs = base.scenario.clone();
        set(&mut rs.x0_m, self.x0);
        set(&mut rs.y0_m, self.y0);
        set(&mut rs.heading_deg, self.heading);
        set(&mut rs.speed_mps, self.speed);
        set(&mut rs.rate_hz, self.rate);
        set(&mut rs.t_max_s, self.t_max);
        set(&mut rs.seed, self.seed);
        let channel = |c: &mut Channel, shape, tn, am, n| {
            set(&mut c.svme, shape);
            set(&mut c.tn_s, tn);
            set(&mut c.sigma_am, am);
            set(&mut c.sigma_n, n);
        };
        channel(&mut rs.range, self.range_shape, self.range_tn, self.range_sigma_am, self.range_noise);
        channel(&mut rs.azimuth, self.az_shape, self.az_tn, self.az_sigma_am, self.az_noise);
        rs.validate().map_err(|e| message(&e, self.name_of(e.field, file)))?;
        let estimator = match &self.estimator {
            Some(name) => estimator_flag(name, "--estimator")?,
            None => base.estimator,
        };
        let cursor_s = self.cursor.or(base.cursor_s).unwrap_or(rs.t_max_s);
        if !(cursor_s.is_finite() && cursor_s > 0.0 && cursor_s <= rs.t_max_s) {
            let name = named("--cursor", origin(&self.cursor, file));
            return Err(format!("{name} = {cursor_s}: must be > 0 s and ≤ --t-max ({} s)", rs.t_max_s));
        }
        let runs = self.runs.unwrap_or(base.runs);
        if runs > super::MAX_PLAN_RUNS {
            return Err(format!(
                "{} = {runs}: must be between 0 and 100,000",
                named("--runs", origin(&self.runs, file))
            ));
        }
        let tracks = self.tracks.unwrap_or(base.tracks);
        if tracks > super::MAX_PLAN_TRACKS {
            let name = named("--tracks", origin(&self.tracks, file));
            return Err(format!("{name} = {tracks}: must be between 0 and 100"));
        }
        Ok(PlanRequest { scenario: rs, estimator, cursor_s, runs, tracks })
    }

    fn name_of(&self, field: &str, file: bool) -> String {
        let (flag, o) = match field {
            "x0_m" => ("--x0", origin(&self.x0, file)),
            "y0_m" => ("--y0", origin(&self.y0, file)),
            "heading_deg" => ("--heading", origin(&self.heading, file)),
            "speed_mps" => ("--speed", origin(&self.speed, file)),
            "rate_hz" => ("--rate", origin(&self.rate, file)),
            "t_max_s" => ("--t-max", origin(&self.t_max, file)),
            "range.tn_s" => ("--range-tn", origin(&self.range_tn, file)),
            "range.sigma_am" => ("--range-sigma-am", origin(&self.range_sigma_am, file)),
            "range.sigma_n" => ("--range-noise", origin(&self.range_noise, file)),
            "azimuth.tn_s" => ("--az-tn", origin(&self.az_tn, file)),
            "azimuth.sigma_am" => ("--az-sigma-am", origin(&self.az_sigma_am, file)),
            "azimuth.sigma_n" => ("--az-noise", origin(&self.az_noise, file)),
            _ => ("argument", Origin::Given),
        };
        named(flag, o)
    }
}
