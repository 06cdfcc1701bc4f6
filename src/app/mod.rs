//! The interactive app (feature `gui`): controls on the left, the views in the middle,
//! a status bar below. It reads results from the numerical core and draws them.
//!
//! One way through each frame ([`SvmeApp::ui_root`]): the update step (`update.rs`)
//! compares what each view's results depend on with what they were computed for, starts
//! or finishes background work and moves the playing cursor; then the drawing
//! (`shell.rs`, `views/`) reads that state and writes the user's edits and actions to one
//! place ([`views::Changes`]); the app applies them at the end of the frame.

mod background;
pub mod bench;
mod coincide;
pub mod controls;
#[cfg(not(target_arch = "wasm32"))]
pub mod export;
mod figure_export;
pub mod figures;
mod files;
pub mod fonts;
pub mod highlight;
pub mod i18n;
pub mod layout;
pub mod link;
mod link_sources;
mod mc;
pub mod messages;
mod param;
pub mod presets;
#[cfg(not(target_arch = "wasm32"))]
pub mod priority;
pub mod recompute;
pub mod results;
pub mod settings;
mod shell;
mod sources_ui;
pub mod style;
pub mod tour;
mod update;
pub mod views;
#[cfg(target_arch = "wasm32")]
mod web;

use web_time::Instant;

use self::i18n::fill;
use self::messages::{Arg, Message};
use self::results::{McShown, Results, compute};
use self::settings::Settings;
use self::views::{Changes, ViewCtx};

pub use self::presets::PRESETS;

/// Key of the settings in eframe's storage.
pub const STORAGE_KEY: &str = "svme-lab-settings";

/// The app.
pub struct SvmeApp {
    /// The persistent settings.
    pub settings: Settings,
    /// Results of the scenario (the tracks and error views).
    pub results: Results,
    /// The Monte Carlo the views show (same frame or background), and whether it is current.
    pub mc: McShown,
    /// Messages for the status bar (exports, loads, errors); they age.
    pub messages: messages::Messages,
    /// The tracks view.
    pub tracks: views::tracks::TracksState,
    /// The error view.
    pub errors: views::errors::ErrorsState,
    /// The sweep view's computation and result.
    pub sweep: views::sweep::SweepState,
    /// The plan view's computation.
    pub plan: views::plan::PlanState,
    /// The Paper view's Fig. 3.
    pub paper: views::paper::PaperState,
    /// The budget view's budget.
    pub budget: views::budget::BudgetState,
    /// The guided tour.
    pub tour: tour::Tour,
    /// What the scenario's results and Monte Carlo depend on, when last computed.
    computed_for: Option<Settings>,
    /// Counts new results (the views' series follow it).
    results_generation: u64,
    /// Counts Monte Carlo results received.
    mc_generation: u64,
    runner: mc::McRunner,
    /// A recompute too large for the frame, in the background ([`recompute`]).
    recompute: recompute::RecomputeRunner,
    /// What that recompute is for (its settings' [`update::compute_key`]).
    recomputing_for: Option<Settings>,
    last_frame: Option<Instant>,
    frame_ms: f64,
    /// "Reset view" was asked for: the next frame refits every plot.
    reset_view: bool,
    /// Why the current settings are not computed (the last good results stay).
    invalid: Option<crate::model::ScenarioError>,
    inbox: std::sync::Arc<std::sync::Mutex<Vec<String>>>,
    /// Settings last written to the page's URL and title (browser).
    published: Option<Settings>,
    /// The page was opened with `#bench`: keep the benchmark title.
    bench_mode: bool,
    /// Normal, presentation or embed.
    pub mode: layout::Mode,
    /// The controls' drawer is open (narrow windows, presentation).
    pub drawer_open: bool,
    /// The UI scale before the presentation mode set its own.
    zoom_before: Option<f32>,
    /// The preset applied last (the presentation's arrow keys step from it).
    last_preset: Option<usize>,
    /// This frame's layout.
    layout: layout::Layout,
}

impl SvmeApp {
    /// A new app with these settings.
    pub fn new(settings: Settings) -> Self {
        // Replaced at once, below: the settings' own results are computed in this frame
        // whatever their size (no earlier results to show meanwhile).
        let results = compute(&Settings::default());
        let mut app = Self {
            settings,
            results,
            mc: McShown::default(),
            messages: messages::Messages::default(),
            tracks: Default::default(),
            errors: Default::default(),
            sweep: Default::default(),
            plan: Default::default(),
            paper: Default::default(),
            budget: Default::default(),
            tour: tour::Tour::default(),
            computed_for: None,
            results_generation: 0,
            mc_generation: 0,
            runner: mc::McRunner::default(),
            recompute: recompute::RecomputeRunner::default(),
            recomputing_for: None,
            last_frame: None,
            frame_ms: 0.0,
            reset_view: false,
            invalid: None,
            inbox: Default::default(),
            published: None,
            bench_mode: false,
            mode: layout::Mode::Normal,
            drawer_open: false,
            zoom_before: None,
            last_preset: None,
            layout: layout::Layout::default(),
        };
        app.recompute(true);
        app
    }

    /// Restores the settings from eframe's storage; a store that fails to load gives the
    /// defaults and a notice.
    pub fn from_storage(storage: Option<&dyn eframe::Storage>) -> Self {
        Self::from_saved(storage.and_then(|s| s.get_string(STORAGE_KEY)))
    }

    /// The app with saved settings (JSON), if any; settings that fail to load give the
    /// defaults and a notice.
    pub fn from_saved(saved: Option<String>) -> Self {
        let mut notice = None;
        let settings = match saved {
            Some(text) => Settings::from_json(&text).unwrap_or_else(|e| {
                notice = Some(fill("Saved settings could not be loaded ({e}); defaults restored", &[("e", &e)]));
                Settings::default()
            }),
            None => Settings::default(),
        };
        let mut app = Self::new(settings);
        if let Some(n) = notice {
            app.messages.push(Message::error("{text}", vec![("text", Arg::Plain(n))]));
        }
        app
    }

    /// Says that the settings store exists but could not be read (truncated or garbage):
    /// the defaults are in use.
    pub fn notice_unreadable_store(&mut self) {
        self.messages.push(Message::error("The saved settings could not be read; defaults restored", vec![]));
    }

    /// The whole UI, inside a root `Ui` (called by eframe, and by the UI tests): the update
    /// step, then the drawing, then the user's changes applied (the next update sees them).
    pub fn ui_root(&mut self, ui: &mut egui::Ui) {
        let now = Instant::now();
        let dt_s = self.last_frame.map_or(0.0, |t| now.duration_since(t).as_secs_f64()).min(0.1);
        self.last_frame = Some(now);
        self.update(ui.ctx(), dt_s);
        let mut changes = Changes::new(&self.settings);
        let cx = ViewCtx {
            settings: &self.settings,
            results: &self.results,
            reset: std::mem::take(&mut self.reset_view),
            highlight: self.tour.target(),
            layout: self.layout,
        };
        self.draw(ui, &cx, &mut changes);
        if self.apply(changes, ui.ctx()) {
            ui.ctx().request_repaint();
        }
        self.publish();
        self.frame_ms = now.elapsed().as_secs_f64() * 1e3;
    }

    /// This frame's layout (the window's size in points and the mode).
    pub fn layout(&self) -> layout::Layout {
        self.layout
    }

    /// Keeps the page's URL fragment and title in step with the settings (browser only).
    fn publish(&mut self) {
        if self.bench_mode || self.published.as_ref() == Some(&self.settings) {
            return;
        }
        #[cfg(target_arch = "wasm32")]
        web::publish(&self.settings, self.mode == layout::Mode::Embed);
        self.published = Some(self.settings.clone());
    }
}

impl eframe::App for SvmeApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let lang = self.settings.lang;
        self.ui_root(ui);
        // A language switch is written at once, not at the next autosave (an idle app
        // draws no frames, so eframe's periodic save may not come before a kill).
        if self.settings.lang != lang {
            if let Some(storage) = frame.storage_mut() {
                self.save(storage);
                storage.flush();
            }
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(STORAGE_KEY, self.settings.to_json());
    }
}
