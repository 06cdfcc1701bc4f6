//! What the app remembers between sessions: the scenario and the view layout.

use serde::{Deserialize, Serialize};

use super::i18n::Lang;
use crate::analysis::sweep::{AxisScale, Metric, SweepAxis, SweepParam};
use crate::estimate::{EstimatorKind, EstimatorSet};
use crate::model::{Scenario, ScenarioError, ranges};
use crate::radar::RadarScenario;
use crate::study::{FileKind, McSettings, PlanSettings, Study, SweepSettings as StudySweep};

/// Contour levels typed as text (numbers separated by commas, semicolons or spaces): the
/// valid ones, at most a study's [`crate::study::MAX_CONTOUR_LEVELS`].
pub fn levels_of(text: &str) -> Vec<f64> {
    text.split([',', ';', ' '])
        .filter_map(|t| t.trim().parse::<f64>().ok())
        .filter(|v| v.is_finite())
        .take(crate::study::MAX_CONTOUR_LEVELS)
        .collect()
}

/// The plan view's settings from a store: today's form (a study file's `radar`), or the
/// form stores had before (`ellipse_kind` for the estimator, the cursor always set),
/// which loads unchanged.
fn radar_from_store<'de, D: serde::Deserializer<'de>>(d: D) -> Result<PlanSettings, D::Error> {
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Before {
        scenario: RadarScenario,
        ellipse_kind: EstimatorKind,
        cursor_s: f64,
        runs: usize,
    }
    use serde::de::Error as _;
    let v = serde_json::Value::deserialize(d)?;
    if v.get("ellipse_kind").is_some() {
        let b = Before::deserialize(v).map_err(D::Error::custom)?;
        Ok(PlanSettings {
            scenario: b.scenario,
            estimator: b.ellipse_kind,
            cursor_s: Some(b.cursor_s),
            runs: b.runs,
            ..radar_default()
        })
    } else {
        PlanSettings::deserialize(v).map_err(D::Error::custom)
    }
}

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

/// The plan view's settings: a study file's `radar` (the radar scenario, the ellipses'
/// estimator and time, the Monte Carlo runs and faded tracks), as the app starts them.
pub fn radar_default() -> PlanSettings {
    PlanSettings { cursor_s: Some(60.0), runs: 300, ..PlanSettings::default() }
}

/// What the sweep view computes and how it draws it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepSettings {
    /// The axes, the metric, its estimator and the contour levels, as a study file's
    /// `sweep` holds them.
    pub study: StudySweep,
    /// Colour by the logarithm of the value.
    pub log_colour: bool,
}

impl Default for SweepSettings {
    /// The engineer's question: which tracking time (= Tn) and revisit rate keep the
    /// velocity error small.
    fn default() -> Self {
        Self {
            study: StudySweep {
                x: SweepAxis { param: SweepParam::Tn, lo: 10.0, hi: 600.0, scale: AxisScale::Log, n: 40 },
                y: SweepAxis { param: SweepParam::Rate, lo: 0.5, hi: 50.0, scale: AxisScale::Log, n: 30 },
                metric: Metric::TotalRmsVel,
                estimator: EstimatorKind::Recursive,
                levels: vec![0.01, 0.03],
            },
            log_colour: true,
        }
    }
}

impl<'de> Deserialize<'de> for SweepSettings {
    /// Today's form `{study, log_colour}`, or the form stores had before (the axes, the
    /// metric and the estimator beside the levels as typed), which loads unchanged.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Now {
            study: StudySweep,
            #[serde(default = "yes")]
            log_colour: bool,
        }
        #[derive(Deserialize)]
        #[serde(default, deny_unknown_fields)]
        struct Before {
            x: SweepAxis,
            y: SweepAxis,
            metric: Metric,
            estimator: EstimatorKind,
            levels: String,
            log_colour: bool,
        }
        impl Default for Before {
            fn default() -> Self {
                let d = SweepSettings::default();
                let levels = d.study.levels.iter().map(|v| format!("{v}")).collect::<Vec<_>>().join(", ");
                let StudySweep { x, y, metric, estimator, .. } = d.study;
                Self { x, y, metric, estimator, levels, log_colour: d.log_colour }
            }
        }
        fn yes() -> bool {
            true
        }
        use serde::de::Error as _;
        let v = serde_json::Value::deserialize(d)?;
        if v.get("study").is_some() {
            let Now { study, log_colour } = Now::deserialize(v).map_err(D::Error::custom)?;
            Ok(Self { study, log_colour })
        } else {
            let b = Before::deserialize(v).map_err(D::Error::custom)?;
            let levels = levels_of(&b.levels);
            Ok(Self {
                study: StudySweep { x: b.x, y: b.y, metric: b.metric, estimator: b.estimator, levels },
                log_colour: b.log_colour,
            })
        }
    }
}

/// The file format of an exported figure.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FigureFormat {
    /// A vector figure (SVG 1.1).
    #[default]
    Svg,
    /// A raster figure (PNG).
    Png,
}

impl FigureFormat {
    /// The file name's extension.
    pub fn extension(self) -> &'static str {
        match self {
            Self::Svg => "svg",
            Self::Png => "png",
        }
    }
}

/// How "Save figure" writes a plot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FigureSettings {
    /// The plot (of the current view: another view's plot means its first).
    pub plot: PlotKey,
    /// SVG or PNG.
    pub format: FigureFormat,
    /// Width, px ([`ranges::FIGURE_WIDTH_PX`]).
    pub width_px: u32,
    /// Height, px ([`ranges::FIGURE_HEIGHT_PX`]).
    pub height_px: u32,
}

impl Default for FigureSettings {
    /// A slide's figure: 1200 × 800 px, as the CLI's `figure`.
    fn default() -> Self {
        Self { plot: PlotKey::Velocity, format: FigureFormat::Svg, width_px: 1200, height_px: 800 }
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
    /// The plan view: a study file's `radar`.
    #[serde(deserialize_with = "radar_from_store")]
    pub radar: PlanSettings,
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
    /// "Save figure": format and size.
    pub figure: FigureSettings,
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
            radar: radar_default(),
            lang: Lang::En,
            paper_page: PaperPage::Equations,
            theme: Theme::System,
            plot: PlotKey::Position,
            present_scale: 1.5,
            figure: FigureSettings::default(),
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
    /// "Save figure"'s format and size.
    pub figure: FigureSettings,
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
            figure: self.figure,
        }
    }

    /// Puts preferences back after the settings were rebuilt.
    pub fn restore(&mut self, p: Preferences) {
        self.lang = p.lang;
        self.export_dir = p.export_dir;
        self.scenario_file = p.scenario_file;
        self.theme = p.theme;
        self.present_scale = p.present_scale;
        self.figure = p.figure;
    }

    /// The plot "Save figure" writes: the chosen one when it is of the current view, else
    /// the plot shown alone.
    pub fn figure_plot(&self) -> PlotKey {
        if self.figure.plot.view() == self.view { self.figure.plot } else { self.single_plot() }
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
        ranges::FIGURE_WIDTH_PX.check(f64::from(self.figure.width_px))?;
        ranges::FIGURE_HEIGHT_PX.check(f64::from(self.figure.height_px))?;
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
        if let Some(c) = r.cursor_s.filter(|c| !(c.is_finite() && *c > 0.0 && *c <= r.scenario.t_max_s)) {
            return Err(ScenarioError {
                field: "radar.cursor_s",
                value: ranges::short_number(c),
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
        if r.tracks > crate::study::MAX_PLAN_TRACKS {
            return Err(ScenarioError {
                field: "radar.tracks",
                value: r.tracks.to_string(),
                range: "must be a whole number between 0 and 100",
            });
        }
        if let Err(e) = self.sweep.study.validate() {
            return Err(ScenarioError {
                field: "sweep",
                value: e.to_string(),
                range: "must be a valid sweep (axes, points)",
            });
        }
        let spec = self.sweep.study.spec(&self.scenario, false);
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
            radar: self.radar.clone(),
            sweep: self.sweep.study.clone(),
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
            s.radar = study.radar;
            s.sweep.study = study.sweep;
        }
        s.validate()?;
        Ok(s)
    }

    /// As JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}
