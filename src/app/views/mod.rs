//! The central views. Each is a folder: `state.rs` holds what the view computes and
//! caches (no drawing; updated in the app's update step, before any drawing), `ui.rs`
//! draws it from a read-only [`ViewCtx`] and writes what the user asks for to
//! [`Changes`], which the app applies after the frame's drawing.

pub mod budget;
pub mod errors;
pub mod legend;
pub mod paper;
pub mod plan;
pub mod sweep;
pub mod tracks;

use super::highlight::Target;
use super::i18n::t;
use super::layout::{Layout, Mode};
use super::messages::Message;
use super::results::Results;
use super::settings::{PlotKey, Settings};
use crate::model::Scenario;

/// What every view reads while it draws.
pub struct ViewCtx<'a> {
    /// The settings at the start of the frame.
    pub settings: &'a Settings,
    /// The scenario's results (tracks and error views).
    pub results: &'a Results,
    /// "Reset view" was asked for: every plot refits this frame.
    pub reset: bool,
    /// The plot the guided tour points at, if any.
    pub highlight: Option<Target>,
    /// This frame's layout.
    pub layout: Layout,
}

impl ViewCtx<'_> {
    /// Is this an embed (only the plot and its legend: no controls)?
    pub fn embed(&self) -> bool {
        self.layout.mode == Mode::Embed
    }
}

/// In a one-plot layout, the selector of the view's plots (not in an embed, which shows
/// the plot of its link); returns the plot to draw.
pub fn plot_selector(ui: &mut egui::Ui, cx: &ViewCtx<'_>, out: &mut Changes) -> PlotKey {
    let shown = cx.settings.single_plot();
    let plots = PlotKey::of_view(cx.settings.view);
    if cx.layout.compact && plots.len() > 1 {
        // A phone: one row, a menu of the plots.
        let label = ui.label(t("Plot"));
        egui::ComboBox::from_id_salt("plot-selector")
            .selected_text(t(shown.label()))
            .show_ui(ui, |ui| {
                for p in plots {
                    if ui.selectable_label(p == shown, t(p.label())).clicked() {
                        out.settings.plot = p;
                    }
                }
            })
            .response
            .labelled_by(label.id);
    } else if cx.layout.mode != Mode::Embed && plots.len() > 1 {
        ui.horizontal_wrapped(|ui| {
            for p in plots {
                if ui.selectable_label(p == shown, t(p.label())).clicked() {
                    out.settings.plot = p;
                }
            }
        });
    }
    shown
}

/// What the user asked for besides editing a setting.
#[derive(Clone, Debug)]
pub enum Action {
    /// Make this the scenario (a sweep grid point, a radar channel), saying so.
    UseScenario(Box<Scenario>, Message),
    /// Start or stop the tracks view's playing cursor.
    TogglePlayback,
    /// Stop the background Monte Carlo (the last complete result stays).
    CancelMonteCarlo,
    /// Stop the background sweep (the last complete map stays).
    CancelSweep,
    /// Fit every plot to its data.
    ResetView,
    /// Apply a preset (its index in [`super::PRESETS`]).
    Preset(usize),
    /// Every parameter back to its default (the user's preferences kept).
    ResetDefaults,
    /// Open the guided tour at a step (`None`: close it).
    Tour(Option<usize>),
    /// Show a message in the status bar.
    Notify(Message),
    /// Write the exact curves (and a current Monte Carlo) as CSV files (desktop).
    ExportCurves,
    /// Save a picture of the window (desktop).
    SavePng,
    /// Save (desktop) or download (browser) one plot as SVG or PNG, as the figure settings say.
    SaveFigure,
    /// Save the settings as a study file (desktop).
    SaveScenario,
    /// Open a study or scenario file (desktop).
    OpenScenario,
    /// Enter (`true`) or leave the presentation mode.
    Present(bool),
    /// Open or close the controls' drawer.
    ToggleDrawer,
    /// The presentation's UI scale (1 … 2).
    PresentScale(f32),
    /// A step forward (`+1`) or back through the tour when it is open, else the presets.
    StepBy(isize),
}

/// Where the drawing writes: the settings as the user edits them this frame, and the
/// actions asked for. The app applies them after drawing; the next update step sees them.
pub struct Changes {
    /// The settings being edited (a copy of [`ViewCtx::settings`] at the start).
    pub settings: Settings,
    /// The actions, in the order asked for.
    pub actions: Vec<Action>,
}

impl Changes {
    /// No change yet to `settings`.
    pub fn new(settings: &Settings) -> Self {
        Self { settings: settings.clone(), actions: Vec::new() }
    }

    /// Asks for an action.
    pub fn push(&mut self, action: Action) {
        self.actions.push(action);
    }
}
