//! What the app remembers between sessions: the scenario and the view layout.

use serde::{Deserialize, Serialize};

use super::i18n::Lang;
use crate::analysis::sweep::{AxisScale, Metric, SweepAxis, SweepParam, SweepSpec};
use crate::estimate::{EstimatorKind, EstimatorSet};
use crate::model::{Scenario, ScenarioError, ranges};
use crate::study::{FileKind, McSettings, PlanSettings, Study, SweepSettings as StudySweep};

/// Faded Monte Carlo tracks of the plan view (a study file's `radar.tracks`).
pub const PLAN_TRACKS: usize = 8;

/// Contour levels typed as text (numbers separated by commas, semicolons or spaces): the
/// valid ones, at most a study's [`crate::study::MAX_CONTOUR_LEVELS`].
pub fn levels_of(text: &str) -> Vec<f64> {
    text.split([',', ';', ' '])
        .filter_map(|t| t.trim().parse::<f64>().ok())
        .filter(|v| v.is_finite())
        .take(crate::study::MAX_CONTOUR_LEVELS)
        .collect()
}
use crate::radar::RadarScenario;

pub use super::views::budget::BudgetSettings;

/// Which page of the Paper view is shown.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PaperPage {
    /// Equations 1–13 and the ψn lines, printed beside corrected.
    #[default]
    Equations,
    /// Fig. 3 and the conclusion's figures.
    Figure,
    /// Why rounding decides the consider filter's curve when σ_am ≫ σ_n.
    Stability,
}

/// The colour theme.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Theme {
    /// Follow the system (the desktop default).
    #[default]
    System,
    /// Dark text on a light background: a lit lecture hall, print.
    Light,
    /// Light text on a dark background.
    Dark,
}

impl Theme {
    /// Every theme, in menu order.
    pub const ALL: [Self; 3] = [Self::System, Self::Light, Self::Dark];

    /// The link's name (`theme=light`).
    pub fn code(self) -> &'static str {
        match self {
            Self::System => "system",
            Self::Light => "light",
            Self::Dark => "dark",
        }
    }

    /// The theme of a link's name.
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.code() == code)
    }

    /// Its name in English (drawn through `t`).
    pub fn label(self) -> &'static str {
        match self {
            Self::System => "◐ System theme",
            Self::Light => "☀ Light theme",
            Self::Dark => "☾ Dark theme",
        }
    }
}

/// One plot of a view: what a narrow window, the presentation mode and an embed show
/// alone, and the `plot=` of an embed link.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PlotKey {
    /// Tracks view: truth, measurements, estimates.
    Tracks,
    /// Tracks view: the errors of the highlighted run.
    TrackErrors,
    /// Error view: current position error.
    #[default]
    Position,
    /// Error view: velocity error.
    Velocity,
    /// Error view: position error at epoch 0.
    Position0,
    /// Error view: the cross term.
    Cross,
    /// Error view: mean NEES.
    Nees,
    /// The sweep map.
    Sweep,
    /// Plan view: the overview in km.
    Plan,
    /// Plan view: the zoom around the cursor in m.
    PlanZoom,
    /// Paper view: Fig. 3.
    Fig3,
    /// Budget view: the shares of the position error variance.
    BudgetPosition,
    /// Budget view: the shares of the velocity error variance.
    BudgetVelocity,
}

impl PlotKey {
    /// Every plot.
    pub const ALL: [Self; 13] = [
        Self::Tracks,
        Self::TrackErrors,
        Self::Position,
        Self::Velocity,
        Self::Position0,
        Self::Cross,
        Self::Nees,
        Self::Sweep,
        Self::Plan,
        Self::PlanZoom,
        Self::Fig3,
        Self::BudgetPosition,
        Self::BudgetVelocity,
    ];

    /// The link's name (`plot=velocity`).
    pub fn code(self) -> &'static str {
        match self {
            Self::Tracks => "tracks",
            Self::TrackErrors => "track-errors",
            Self::Position => "position",
            Self::Velocity => "velocity",
            Self::Position0 => "position0",
            Self::Cross => "cross",
            Self::Nees => "nees",
            Self::Sweep => "sweep",
            Self::Plan => "plan",
            Self::PlanZoom => "plan-zoom",
            Self::Fig3 => "fig3",
            Self::BudgetPosition => "budget-position",
            Self::BudgetVelocity => "budget-velocity",
        }
    }

    /// The plot of a link's name.
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.code() == code)
    }

    /// The view the plot is in.
    pub fn view(self) -> View {
        match self {
            Self::Tracks | Self::TrackErrors => View::Tracks,
            Self::Position | Self::Velocity | Self::Position0 | Self::Cross | Self::Nees => View::Errors,
            Self::Sweep => View::Sweep,
            Self::Plan | Self::PlanZoom => View::Plan,
            Self::Fig3 => View::Paper,
            Self::BudgetPosition | Self::BudgetVelocity => View::Budget,
        }
    }

    /// The plots of a view, in the order of its selector.
    pub fn of_view(view: View) -> Vec<Self> {
        Self::ALL.into_iter().filter(|p| p.view() == view).collect()
    }

    /// Its short name in English (drawn through `t`).
    pub fn label(self) -> &'static str {
        match self {
            Self::Tracks => "Tracks",
            Self::TrackErrors => "Errors of this run",
            Self::Position => "Position now",
            Self::Velocity => "Velocity",
            Self::Position0 => "Position at epoch 0",
            Self::Cross => "Cross term",
            Self::Nees => "NEES",
            Self::Sweep => "Map",
            Self::Plan => "Overview (km)",
            Self::PlanZoom => "Zoom (m)",
            Self::Fig3 => "Fig. 3",
            Self::BudgetPosition => "Position shares",
            Self::BudgetVelocity => "Velocity shares",
        }
    }
}

/// Which view fills the central area.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum View {
    /// Tracks, measurements and estimates over time, with the errors of one run.
    Tracks,
    /// Error components over tracking time: closed forms, exact curves, Monte Carlo, NEES.
    Errors,
    /// A metric over a grid of two parameters: heatmap and contour lines.
    Sweep,
    /// A radar's plan view: range and azimuth channels, tracks and error ellipses.
    Plan,
    /// The paper: equations printed and corrected, Fig. 3 and the conclusion computed live.
    Paper,
    /// The error budget: each error source's share of the error variance.
    Budget,
}

/// Most Monte Carlo runs of the plan view's scatter (as in a study file; the view caps
/// the work per frame with a notice).
pub const RADAR_MAX_RUNS: usize = crate::study::MAX_PLAN_RUNS;

/// What the plan view shows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RadarSettings {
    /// The radar scenario.
    pub scenario: RadarScenario,
    /// The estimator of the ellipses, the Monte Carlo tracks and scatter.
    pub ellipse_kind: EstimatorKind,
    /// Time of the ellipses, s.
    pub cursor_s: f64,
    /// Monte Carlo runs of the scatter at the cursor.
    pub runs: usize,
}

impl Default for RadarSettings {
    fn default() -> Self {
        Self { scenario: RadarScenario::default(), ellipse_kind: EstimatorKind::Recursive, cursor_s: 60.0, runs: 300 }
    }
}

/// What the sweep view computes and how it draws it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SweepSettings {
    /// Horizontal axis.
    pub x: SweepAxis,
    /// Vertical axis.
    pub y: SweepAxis,
    /// The metric.
    pub metric: Metric,
    /// The estimator the metric is of.
    pub estimator: EstimatorKind,
    /// Contour levels, as typed (numbers separated by commas), in the metric's unit.
    pub levels: String,
    /// Colour by the logarithm of the value.
    pub log_colour: bool,
}

impl Default for SweepSettings {
    /// The engineer's question: which tracking time (= Tn) and revisit rate keep the
    /// velocity error small.
    fn default() -> Self {
        Self {
            x: SweepAxis { param: SweepParam::Tn, lo: 10.0, hi: 600.0, scale: AxisScale::Log, n: 40 },
            y: SweepAxis { param: SweepParam::Rate, lo: 0.5, hi: 50.0, scale: AxisScale::Log, n: 30 },
            metric: Metric::TotalRmsVel,
            estimator: EstimatorKind::Recursive,
            levels: "0.01, 0.03".to_owned(),
            log_colour: true,
        }
    }
}

/// The app's persistent settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// The scenario.
    pub scenario: Scenario,
    /// Which estimators are shown.
    pub enabled: EstimatorSet,
    /// Monte Carlo runs (0 = none).
    pub mc_runs: usize,
    /// The run shown in the tracks view.
    pub highlighted_run: u64,
    /// The central view.
    pub view: View,
    /// Normalised axes (÷ σ_am, ÷ σ_am/Tn, time as t/Tn), as in the paper's Fig. 3.
    pub normalised: bool,
    /// Show the SVME-induced components.
    pub show_svme: bool,
    /// Show the white-noise-induced components.
    pub show_noise: bool,
    /// Show the totals.
    pub show_total: bool,
    /// Show the paper's continuous curve.
    pub show_paper: bool,
    /// Estimators hidden in the error view (by a click on the legend).
    pub hidden: Vec<EstimatorKind>,
    /// Time cursor of the tracks view, s.
    pub cursor_s: f64,
    /// Folder that exports are written to (desktop).
    pub export_dir: String,
    /// The scenario file of "Save scenario" and "Open scenario" (desktop).
    pub scenario_file: String,
    /// The sweep view.
    pub sweep: SweepSettings,
    /// The plan view.
    pub radar: RadarSettings,
    /// The interface language.
    pub lang: Lang,
    /// The page of the Paper view.
    pub paper_page: PaperPage,
    /// The colour theme.
    pub theme: Theme,
    /// The plot shown alone (narrow window, presentation, embed), per view: the view's
    /// first plot when this one is of another view.
    pub plot: PlotKey,
    /// The UI scale of the presentation mode (1 … 2): fonts, lines and legends for the back row.
    pub present_scale: f32,
    /// The error view draws a curve per error source (with the noise and the total).
    pub by_source: bool,
    /// The budget view.
    pub budget: BudgetSettings,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            scenario: Scenario { u0: 0.0, u_dot: 0.2, sigma_n: 0.3, ..Scenario::default() },
            enabled: EstimatorSet::ALL.without(EstimatorKind::Kalman),
            mc_runs: 200,
            highlighted_run: 0,
            view: View::Errors,
            normalised: false,
            show_svme: true,
            show_noise: true,
            show_total: true,
            show_paper: true,
            hidden: Vec::new(),
            cursor_s: 30.0,
            export_dir: ".".to_owned(),
            scenario_file: "scenario.json".to_owned(),
            sweep: SweepSettings::default(),
            radar: RadarSettings::default(),
            lang: Lang::En,
            paper_page: PaperPage::Equations,
            theme: Theme::System,
            plot: PlotKey::Position,
            present_scale: 1.5,
            by_source: false,
            budget: BudgetSettings::default(),
        }
    }
}

/// What a preset, "Reset to defaults" or a tour step keeps when it rebuilds the settings:
/// the user's own choices, not the scenario's.
#[derive(Clone, Debug, PartialEq)]
pub struct Preferences {
    /// The interface language.
    pub lang: Lang,
    /// The export folder.
    pub export_dir: String,
    /// The scenario file.
    pub scenario_file: String,
    /// The colour theme.
    pub theme: Theme,
    /// The presentation's UI scale.
    pub present_scale: f32,
}

impl Settings {
    /// The user's preferences in these settings.
    pub fn preferences(&self) -> Preferences {
        Preferences {
            lang: self.lang,
            export_dir: self.export_dir.clone(),
            scenario_file: self.scenario_file.clone(),
            theme: self.theme,
            present_scale: self.present_scale,
        }
    }

    /// Puts preferences back after the settings were rebuilt.
    pub fn restore(&mut self, p: Preferences) {
        self.lang = p.lang;
        self.export_dir = p.export_dir;
        self.scenario_file = p.scenario_file;
        self.theme = p.theme;
        self.present_scale = p.present_scale;
    }

    /// The plot shown alone in the current view.
    pub fn single_plot(&self) -> PlotKey {
        if self.plot.view() == self.view {
            self.plot
        } else {
            PlotKey::of_view(self.view).first().copied().unwrap_or_default()
        }
    }

    /// The enabled estimators, in display order.
    pub fn enabled_kinds(&self) -> Vec<EstimatorKind> {
        self.enabled.to_vec()
    }

    /// Is `kind` shown?
    pub fn is_enabled(&self, kind: EstimatorKind) -> bool {
        self.enabled.contains(kind)
    }

    /// Checks every field against the range table ([`crate::model::ranges`]) and the
    /// radar's and the sweep's own checks: what a store or a link holds is taken as it is
    /// or refused by name, never clamped.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        self.scenario.validate()?;
        ranges::MC_RUNS.check(self.mc_runs as f64)?;
        ranges::HIGHLIGHTED_RUN.check(self.highlighted_run as f64)?;
        if !(self.present_scale.is_finite() && (1.0..=2.0).contains(&self.present_scale)) {
            return Err(ScenarioError {
                field: "present_scale",
                value: ranges::short_number(f64::from(self.present_scale)),
                range: "must be between 1 and 2",
            });
        }
        if !(self.cursor_s.is_finite() && self.cursor_s >= 0.0) {
            return Err(ScenarioError {
                field: "cursor_s",
                value: ranges::short_number(self.cursor_s),
                range: "must be ≥ 0 s",
            });
        }
        let r = &self.radar;
        r.scenario.validate()?;
        if !(r.cursor_s.is_finite() && r.cursor_s > 0.0 && r.cursor_s <= r.scenario.t_max_s) {
            return Err(ScenarioError {
                field: "radar.cursor_s",
                value: ranges::short_number(r.cursor_s),
                range: "must be > 0 s and ≤ the radar's tracking time",
            });
        }
        if r.runs > RADAR_MAX_RUNS {
            return Err(ScenarioError {
                field: "radar.runs",
                value: r.runs.to_string(),
                range: "must be a whole number between 0 and 100,000",
            });
        }
        let spec = SweepSpec {
            base: self.scenario.clone(),
            x: self.sweep.x,
            y: self.sweep.y,
            metric: self.sweep.metric,
            estimator: self.sweep.estimator,
            t_max_follows_tn: false,
        };
        if let Err(e) = spec.check_grid() {
            return Err(ScenarioError {
                field: "sweep",
                value: e.to_string(),
                range: "must be a valid sweep (axes, points)",
            });
        }
        Ok(())
    }

    /// Parses saved settings and checks every field in them ([`Self::validate`]).
    pub fn from_json(text: &str) -> Result<Self, String> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let s: Self = serde_path_to_error::deserialize(de).map_err(|e| format!("{}: {}", e.path(), e.inner()))?;
        s.validate().map_err(|e| super::i18n::scenario_error(&e))?;
        Ok(s)
    }

    /// Everything a study needs, as the file "Save scenario" writes (and the CLI's
    /// `--scenario` and the Python package read).
    pub fn to_study(&self) -> Study {
        Study {
            scenario: self.scenario.clone(),
            estimators: self.enabled_kinds(),
            mc: McSettings { runs: self.mc_runs },
            radar: PlanSettings {
                scenario: self.radar.scenario.clone(),
                estimator: self.radar.ellipse_kind,
                cursor_s: Some(self.radar.cursor_s),
                runs: self.radar.runs,
                tracks: PLAN_TRACKS,
            },
            sweep: StudySweep {
                x: self.sweep.x,
                y: self.sweep.y,
                metric: self.sweep.metric,
                estimator: self.sweep.estimator,
                levels: levels_of(&self.sweep.levels),
            },
        }
    }

    /// These settings with a loaded file applied: a plain scenario file sets the scenario
    /// alone; a study sets everything it holds. Refused (by name, nothing changed) when the
    /// result is outside the app's ranges.
    pub fn with_study(&self, study: Study, kind: FileKind) -> Result<Self, ScenarioError> {
        let mut s = self.clone();
        s.scenario = study.scenario;
        if kind == FileKind::Study {
            s.enabled = EstimatorSet::of(&study.estimators);
            s.mc_runs = study.mc.runs;
            let r = study.radar;
            s.radar = RadarSettings {
                cursor_s: r.cursor_s.unwrap_or(r.scenario.t_max_s),
                scenario: r.scenario,
                ellipse_kind: r.estimator,
                runs: r.runs,
            };
            let w = study.sweep;
            s.sweep.x = w.x;
            s.sweep.y = w.y;
            s.sweep.metric = w.metric;
            s.sweep.estimator = w.estimator;
            s.sweep.levels = w.levels.iter().map(|v| format!("{v}")).collect::<Vec<_>>().join(", ");
        }
        s.validate()?;
        Ok(s)
    }

    /// As JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}
