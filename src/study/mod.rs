//! A study: everything one design study needs, saved as one JSON file that the app, the
//! CLI (`--scenario FILE.json`) and the Python package (`scenario=`) all read.
//!
//! A study file holds the scenario, the enabled estimators, the Monte Carlo runs (the seed
//! is the scenario's), the radar plan settings and the sweep settings. A plain scenario
//! file (what [`Scenario::to_json`] writes, as the app saved before studies) loads too: it
//! is a study with that scenario and every other setting at its default.
//!
//! Names are as on the command line: estimators `ls`, `recursive`…, metrics
//! `total_rms_vel`…, sweep axes `tn:10..600:log:40`.

pub mod flags;
pub mod names;
pub mod run;

use serde::{Deserialize, Serialize};

use crate::analysis::monte_carlo::MAX_RUNS;
use crate::analysis::sweep::{AxisProblem, AxisScale, Metric, SweepAxis, SweepParam};
use crate::estimate::EstimatorKind;
use crate::model::{Scenario, ScenarioError};
use crate::radar::RadarScenario;

/// Most contour levels a sweep carries.
pub const MAX_CONTOUR_LEVELS: usize = 8;

/// Most Monte Carlo runs of the plan's scatter.
pub const MAX_PLAN_RUNS: usize = 100_000;

/// Most faded Monte Carlo tracks of the plan.
pub const MAX_PLAN_TRACKS: usize = 100;

/// The Monte Carlo settings (the seed is the scenario's).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct McSettings {
    /// Runs per estimator (0 = no Monte Carlo; `svme-lab mc` needs ≥ 1).
    pub runs: usize,
}

impl Default for McSettings {
    /// The CLI's `mc --runs` default.
    fn default() -> Self {
        Self { runs: 1000 }
    }
}

/// The radar plan settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlanSettings {
    /// The radar scenario (its own seed).
    pub scenario: RadarScenario,
    /// Estimator of the ellipses, the Monte Carlo tracks and the scatter.
    #[serde(with = "names::estimator")]
    pub estimator: EstimatorKind,
    /// Time of the ellipses, s; `None` (absent or `null`) is the end of tracking.
    pub cursor_s: Option<f64>,
    /// Monte Carlo runs of the scatter at the cursor (0 … 100,000).
    pub runs: usize,
    /// Faded Monte Carlo tracks (0 … 100).
    pub tracks: usize,
}

impl Default for PlanSettings {
    /// The CLI's `plan` defaults.
    fn default() -> Self {
        Self {
            scenario: RadarScenario::default(),
            estimator: EstimatorKind::Recursive,
            cursor_s: None,
            runs: 500,
            tracks: 8,
        }
    }
}

/// The sweep settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SweepSettings {
    /// Horizontal axis, `name:lo..hi:lin|log:n`.
    #[serde(with = "names::axis")]
    pub x: SweepAxis,
    /// Vertical axis.
    #[serde(with = "names::axis")]
    pub y: SweepAxis,
    /// The metric at the last sample.
    #[serde(with = "names::metric")]
    pub metric: Metric,
    /// The estimator the metric is of.
    #[serde(with = "names::estimator")]
    pub estimator: EstimatorKind,
    /// Contour levels, in the metric's unit (at most 8 finite numbers).
    pub levels: Vec<f64>,
}

impl Default for SweepSettings {
    /// The Python package's `sweep` defaults: Tn 10 … 600 s by rate 0.1 … 100 Hz, log, 40 × 40.
    fn default() -> Self {
        Self {
            x: SweepAxis { param: SweepParam::Tn, lo: 10.0, hi: 600.0, scale: AxisScale::Log, n: 40 },
            y: SweepAxis { param: SweepParam::Rate, lo: 0.1, hi: 100.0, scale: AxisScale::Log, n: 40 },
            metric: Metric::TotalRmsVel,
            estimator: EstimatorKind::Recursive,
            levels: Vec::new(),
        }
    }
}

/// Everything a study needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Study {
    /// The scenario of the curves, the Monte Carlo and the sweep's base point.
    pub scenario: Scenario,
    /// The enabled estimators, in display order, by name.
    #[serde(with = "names::estimators")]
    pub estimators: Vec<EstimatorKind>,
    /// The Monte Carlo.
    pub mc: McSettings,
    /// The radar plan.
    pub radar: PlanSettings,
    /// The sweep.
    pub sweep: SweepSettings,
}

impl Default for Study {
    /// The default scenario, every estimator, and the CLI's defaults elsewhere.
    fn default() -> Self {
        Self {
            scenario: Scenario::default(),
            estimators: EstimatorKind::ALL.to_vec(),
            mc: McSettings::default(),
            radar: PlanSettings::default(),
            sweep: SweepSettings::default(),
        }
    }
}

/// What a loaded file was.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// A study file.
    Study,
    /// A plain scenario file (the app's format before studies): only the scenario is set.
    Scenario,
}

/// Why a study (or scenario) file could not be used: the field's path in the file, the
/// offending value when there is one, and the valid range or the problem.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field}{}: {problem}", value.as_ref().map(|v| format!(" = {v}")).unwrap_or_default())]
pub struct StudyError {
    /// Path of the field, as in the file: `radar.scenario.speed_mps`, `tn_s`, or `(file)`.
    pub field: String,
    /// The offending value, as text.
    pub value: Option<String>,
    /// The valid range or form, in words with units.
    pub problem: String,
}

impl StudyError {
    fn range(prefix: &str, e: ScenarioError) -> Self {
        Self { field: format!("{prefix}{}", path_of(e.field)), value: Some(e.value), problem: e.range.to_owned() }
    }
}

impl Study {
    /// Parses and validates a study, or a plain scenario (as [`Scenario::to_json`] writes
    /// it). Missing fields take their defaults; unknown fields, wrong types and values out
    /// of range are errors naming the field's path.
    pub fn from_json(text: &str) -> Result<Self, StudyError> {
        Self::from_json_kind(text).map(|(study, _)| study)
    }

    /// As [`Self::from_json`], also telling whether the file was a study or a plain
    /// scenario (whose other settings a caller may want to keep rather than reset).
    pub fn from_json_kind(text: &str) -> Result<(Self, FileKind), StudyError> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| StudyError {
            field: "(file)".to_owned(),
            value: None,
            problem: format!("not JSON: {e}"),
        })?;
        let Some(object) = value.as_object() else {
            return Err(StudyError {
                field: "(file)".to_owned(),
                value: None,
                problem: "must be a JSON object (a study or a scenario)".to_owned(),
            });
        };
        // A scenario has none of these keys, and its `estimators` is an object (the
        // settings), a study's a list of names.
        let is_study = ["scenario", "mc", "radar", "sweep"].iter().any(|k| object.contains_key(*k))
            || object.get("estimators").is_some_and(serde_json::Value::is_array);
        let study = if is_study {
            let s: Self = serde_path_to_error::deserialize(&value).map_err(format_error)?;
            s.validate()?;
            (s, FileKind::Study)
        } else {
            let scenario: Scenario = serde_path_to_error::deserialize(&value).map_err(format_error)?;
            scenario.validate().map_err(|e| StudyError::range("", e))?;
            (Self { scenario, ..Self::default() }, FileKind::Scenario)
        };
        Ok(study)
    }

    /// The study as pretty-printed JSON (readable back by [`Self::from_json`]).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Checks every field; the first bad one is named by its path in the file.
    pub fn validate(&self) -> Result<(), StudyError> {
        self.scenario.validate().map_err(|e| StudyError::range("scenario.", e))?;
        for (i, k) in self.estimators.iter().enumerate() {
            if self.estimators[..i].contains(k) {
                return Err(StudyError {
                    field: format!("estimators[{i}]"),
                    value: Some(k.name().to_owned()),
                    problem: "each estimator may appear once".to_owned(),
                });
            }
        }
        if self.mc.runs > MAX_RUNS {
            return Err(StudyError {
                field: "mc.runs".to_owned(),
                value: Some(self.mc.runs.to_string()),
                problem: "must be between 0 and 1,000,000".to_owned(),
            });
        }
        self.radar.validate()?;
        self.sweep.validate()
    }
}

impl PlanSettings {
    /// Checks the radar scenario, the cursor and the counts (paths start `radar.`).
    pub fn validate(&self) -> Result<(), StudyError> {
        self.scenario.validate().map_err(|e| StudyError::range("radar.scenario.", e))?;
        if let Some(c) = self.cursor_s
            && !(c.is_finite() && c > 0.0 && c <= self.scenario.t_max_s)
        {
            return Err(StudyError {
                field: "radar.cursor_s".to_owned(),
                value: Some(format!("{c}")),
                problem: format!("must be > 0 s and ≤ radar.scenario.t_max_s ({} s)", self.scenario.t_max_s),
            });
        }
        if self.runs > MAX_PLAN_RUNS {
            return Err(StudyError {
                field: "radar.runs".to_owned(),
                value: Some(self.runs.to_string()),
                problem: "must be between 0 and 100,000".to_owned(),
            });
        }
        if self.tracks > MAX_PLAN_TRACKS {
            return Err(StudyError {
                field: "radar.tracks".to_owned(),
                value: Some(self.tracks.to_string()),
                problem: "must be between 0 and 100".to_owned(),
            });
        }
        Ok(())
    }
}

impl SweepSettings {
    /// The sweep of these axes, metric and estimator about the scenario `base`;
    /// `t_max_follows_tn`: sweeping `Tn` moves the tracking time with it.
    pub fn spec(&self, base: &crate::model::Scenario, t_max_follows_tn: bool) -> crate::analysis::sweep::SweepSpec {
        crate::analysis::sweep::SweepSpec {
            base: base.clone(),
            x: self.x,
            y: self.y,
            metric: self.metric,
            estimator: self.estimator,
            t_max_follows_tn,
        }
    }

    /// Checks the axes, the grid size and the levels (paths start `sweep.`). Whether each
    /// grid point gives a valid scenario depends on the scenario; `svme-lab sweep` checks it.
    pub fn validate(&self) -> Result<(), StudyError> {
        for (name, axis) in [("sweep.x", &self.x), ("sweep.y", &self.y)] {
            axis.check().map_err(|p| StudyError {
                field: name.to_owned(),
                value: Some(axis.spec()),
                problem: p.to_string(),
            })?;
        }
        if self.x.param == self.y.param {
            return Err(StudyError {
                field: "sweep.y".to_owned(),
                value: Some(self.y.spec()),
                problem: AxisProblem::SameParam(self.y.param).to_string(),
            });
        }
        let cells = self.x.n * self.y.n;
        if cells > crate::analysis::sweep::MAX_CELLS {
            let p = AxisProblem::TooManyCells { nx: self.x.n, ny: self.y.n, max: crate::analysis::sweep::MAX_CELLS };
            return Err(StudyError { field: "sweep.x × sweep.y".to_owned(), value: None, problem: p.to_string() });
        }
        if self.levels.len() > MAX_CONTOUR_LEVELS {
            return Err(StudyError {
                field: "sweep.levels".to_owned(),
                value: Some(format!("{} levels", self.levels.len())),
                problem: "at most 8 levels".to_owned(),
            });
        }
        if let Some((i, v)) = self.levels.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(StudyError {
                field: format!("sweep.levels[{i}]"),
                value: Some(format!("{v}")),
                problem: "must be a finite number".to_owned(),
            });
        }
        Ok(())
    }
}

/// The path in a scenario file of a field named by [`Scenario::validate`] (the estimator
/// settings sit in `estimators`).
fn path_of(field: &str) -> String {
    match field {
        "q" | "n_max" => format!("estimators.{field}"),
        f if f.starts_with("calibration.") => format!("estimators.{f}"),
        f => f.to_owned(),
    }
}

fn format_error(e: serde_path_to_error::Error<serde_json::Error>) -> StudyError {
    let path = e.path().to_string();
    let field = if path == "." || path == "?" || path.is_empty() { "(file)".to_owned() } else { path };
    StudyError { field, value: None, problem: e.inner().to_string() }
}
