//! The interactive app (feature `gui`): controls on the left, the views in the middle,
//! a status bar below. It reads results from the numerical core and draws them.

mod background;
mod controls;
mod errors_view;
#[cfg(not(target_arch = "wasm32"))]
pub mod export;
pub mod fonts;
pub mod i18n;
pub mod link;
mod mc;
pub mod messages;
pub mod paper_view;
mod param;
pub mod plan_view;
mod presets;
pub mod results;
pub mod series;
pub mod settings;
pub mod style;
mod sweep_runner;
pub mod sweep_view;
pub mod tour;
mod tracks_view;
#[cfg(target_arch = "wasm32")]
mod web;

use web_time::Instant;

use self::i18n::{fill, t};
use self::messages::{Arg, Message};
use self::results::{McShown, McStatus, Results, capped_runs, compute, live_scenario, sync_monte_carlo};
use self::series::{ErrorSeries, Scale, TrackSeries};
use self::settings::{Settings, View};
use crate::analysis::monte_carlo::McJob;

pub use self::presets::PRESETS;

/// Key of the settings in eframe's storage.
pub const STORAGE_KEY: &str = "svme-lab-settings";

/// The app.
pub struct SvmeApp {
    /// The persistent settings.
    pub settings: Settings,
    /// Results of the last computation.
    pub results: Results,
    /// The Monte Carlo the views show (same frame or background), and whether it is current.
    pub mc: McShown,
    /// Messages for the status bar (exports, loads, errors); they age.
    pub messages: messages::Messages,
    computed_for: Option<Settings>,
    series_for: Option<(Settings, u64)>,
    error_series: ErrorSeries,
    /// Counts rebuilds of the plotted series: a plot refits when it changes.
    series_generation: u64,
    track_series: TrackSeries,
    generation: u64,
    runner: mc::McRunner,
    playback: tracks_view::Playback,
    last_frame: Option<Instant>,
    frame_ms: f64,
    reset_view: bool,
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))] // files are desktop-only
    scenario_path: String,
    invalid: Option<crate::model::ScenarioError>,
    inbox: std::sync::Arc<std::sync::Mutex<Vec<String>>>,
    /// Settings last written to the page's URL and title (browser).
    published: Option<Settings>,
    /// The page was opened with `#bench`: keep the benchmark title.
    bench_mode: bool,
    /// The sweep view's computation and result.
    pub sweep: sweep_view::SweepState,
    /// The plan view's computation.
    pub plan: plan_view::PlanState,
    /// The Paper view's Fig. 3.
    pub paper: paper_view::PaperState,
    /// The guided tour.
    pub tour: tour::Tour,
}

impl SvmeApp {
    /// A new app with these settings.
    pub fn new(settings: Settings) -> Self {
        let results = compute(&settings);
        let mut app = Self {
            settings,
            results,
            mc: McShown::default(),
            messages: messages::Messages::default(),
            computed_for: None,
            series_for: None,
            error_series: ErrorSeries::default(),
            series_generation: 0,
            track_series: TrackSeries::default(),
            generation: 0,
            runner: mc::McRunner::default(),
            playback: tracks_view::Playback::default(),
            last_frame: None,
            frame_ms: 0.0,
            reset_view: false,
            scenario_path: "scenario.json".to_owned(),
            invalid: None,
            inbox: Default::default(),
            published: None,
            bench_mode: false,
            sweep: sweep_view::SweepState::default(),
            plan: plan_view::PlanState::default(),
            paper: paper_view::PaperState::default(),
            tour: tour::Tour::default(),
        };
        app.recompute_if_needed();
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
            app.messages.push(messages::Message::error("{text}", vec![("text", messages::Arg::Plain(n))]));
        }
        app
    }

    /// Says that the settings store exists but could not be read (truncated or garbage):
    /// the defaults are in use.
    pub fn notice_unreadable_store(&mut self) {
        self.messages.push(Message::error("The saved settings could not be read; defaults restored", vec![]));
    }

    /// Recomputes when a setting that the results depend on changed.
    fn recompute_if_needed(&mut self) {
        let key = compute_key(&self.settings);
        if self.computed_for.as_ref() != Some(&key) {
            let (live, _) = live_scenario(&self.settings);
            if let Err(e) = live.validate().and_then(|()| results::check_live(&live)) {
                // Keep the last good results; say what is wrong.
                self.invalid = Some(e);
                return;
            }
            self.invalid = None;
            self.results = compute(&self.settings);
            self.generation += 1;
            self.runner.cancel();
            self.restart_monte_carlo(&live);
            self.computed_for = Some(key);
        }
        let series_key = (series_key(&self.settings), self.generation);
        if self.series_for.as_ref() != Some(&series_key) {
            self.error_series = series::error_series(&self.settings, &self.results, &self.mc);
            self.track_series = series::track_series(&self.results);
            self.series_for = Some(series_key);
            self.series_generation += 1;
        }
    }

    /// The Monte Carlo of new settings: in the frame when it is small, else in the
    /// background, the last complete result staying on screen (marked stale) meanwhile.
    fn restart_monte_carlo(&mut self, live: &crate::model::Scenario) {
        if let Some(result) = sync_monte_carlo(live, &self.settings) {
            self.mc = McShown { result: Some(result), computed_for: Some(live.clone()), status: McStatus::Current };
            return;
        }
        let runs = capped_runs(live, &self.settings);
        let every = (live.n_samples() / 400).max(1);
        let jobs: Vec<McJob> = if self.settings.mc_runs == 0 {
            Vec::new()
        } else {
            self.settings.enabled_kinds().into_iter().filter_map(|k| McJob::new(live, k, runs, every).ok()).collect()
        };
        if jobs.is_empty() {
            self.mc = McShown::default();
        } else {
            self.runner.start(mc::McBatch::new(jobs), self.generation);
            self.mc.status = McStatus::Updating;
        }
    }

    fn poll_monte_carlo(&mut self, ctx: &egui::Context) {
        if let Some((generation, res)) = self.runner.poll(8.0) {
            if generation == self.generation {
                let computed_for = Some(self.results.scenario.clone());
                self.mc = McShown { result: Some(res), computed_for, status: McStatus::Current };
                self.series_for = None;
            }
        }
        if self.runner.is_running() {
            ctx.request_repaint();
        }
    }

    /// The whole UI, inside a root `Ui` (called by eframe, and by the UI tests): one update
    /// step, then the drawing. What the drawing changes takes effect at the next update.
    pub fn ui_root(&mut self, ui: &mut egui::Ui) {
        let now = Instant::now();
        let dt_s = self.last_frame.map_or(0.0, |t| now.duration_since(t).as_secs_f64()).min(0.1);
        self.last_frame = Some(now);
        self.update(ui.ctx(), dt_s);
        let before = self.settings.clone();
        self.draw(ui);
        if self.settings != before {
            ui.ctx().request_repaint();
        }
        self.publish();
        self.frame_ms = now.elapsed().as_secs_f64() * 1e3;
    }

    /// The update step, before any drawing: results, background work, view states.
    fn update(&mut self, ctx: &egui::Context, dt_s: f64) {
        i18n::set_lang(self.settings.lang);
        self.poll_monte_carlo(ctx);
        self.drain_inbox();
        let now_s = ctx.input(|i| i.time);
        if let Some(wait_s) = self.messages.age(now_s, &self.settings.scenario) {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait_s.max(0.05)));
        }
        #[cfg(not(target_arch = "wasm32"))]
        self.handle_dropped_files(ctx);
        self.recompute_if_needed();
        self.advance_playback(dt_s, ctx);
        match self.settings.view {
            View::Sweep => self.sweep.update(&self.settings, ctx),
            View::Plan => self.plan.update(&self.settings.radar),
            View::Paper => self.paper.update(&self.settings),
            View::Tracks | View::Errors => {}
        }
        self.tour.publish_target();
    }

    /// Moves the playing cursor (before drawing, so the field and the readout agree).
    fn advance_playback(&mut self, dt_s: f64, ctx: &egui::Context) {
        if !self.playback.playing {
            return;
        }
        let t_end = self.results.track.t_s.last().copied().unwrap_or(0.0);
        self.settings.cursor_s = (self.settings.cursor_s + dt_s * t_end / 12.0).min(t_end);
        if self.settings.cursor_s >= t_end {
            self.playback.playing = false;
        }
        ctx.request_repaint();
    }

    /// The drawing: panels and the current view.
    fn draw(&mut self, ui: &mut egui::Ui) {
        if self.tour.window_ui(ui.ctx(), &mut self.settings) {
            self.reset_view = true;
        }
        egui::Panel::top("top").show(ui, |ui| self.top_bar_ui(ui));
        egui::Panel::bottom("status").show(ui, |ui| self.status_ui(ui));
        egui::Panel::left("controls").resizable(true).default_size(330.0).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                let preferences = self.settings.preferences();
                let view = self.settings.view;
                let actions = controls::controls_ui(ui, &mut self.settings);
                if actions.reset || actions.preset.is_some() {
                    self.settings.restore(preferences);
                    self.reset_view = true;
                    if self.settings.view != view {
                        self.messages.push(
                            Message::new(
                                "The preset switched to the {view} view",
                                vec![("view", Arg::Key(view_name(self.settings.view)))],
                            )
                            .about(&self.settings.scenario),
                        );
                    }
                }
                ui.separator();
                self.files_ui(ui);
            });
        });
        let reset = std::mem::take(&mut self.reset_view);
        egui::CentralPanel::default().show(ui, |ui| self.view_ui(ui, reset));
    }

    /// The central view.
    fn view_ui(&mut self, ui: &mut egui::Ui, reset: bool) {
        let series_fit = style::Fit::of(self.series_generation, reset);
        match self.settings.view {
            View::Tracks => tracks_view::tracks_ui(
                ui,
                &mut self.settings,
                &self.results,
                &self.track_series,
                &mut self.playback,
                series_fit,
            ),
            View::Errors => {
                let sc = Scale::of(&self.settings, &self.results);
                errors_view::errors_ui(ui, &mut self.settings, &self.error_series, sc, series_fit);
            }
            View::Sweep => {
                let fit = style::Fit::of(self.sweep.results_received(), reset);
                if let Some(s) = sweep_view::sweep_ui(ui, &mut self.settings, &mut self.sweep, fit) {
                    let sw = &self.settings.sweep;
                    let m = Message::new(
                        "Loaded from the sweep: {x} = {x_value}, {y} = {y_value}",
                        vec![
                            ("x", Arg::Key(sw.x.param.label())),
                            ("x_value", Arg::Plain(style::format_value(sw.x.param.get(&s)))),
                            ("y", Arg::Key(sw.y.param.label())),
                            ("y_value", Arg::Plain(style::format_value(sw.y.param.get(&s)))),
                        ],
                    );
                    self.messages.push(m.about(&s));
                    self.settings.scenario = s;
                }
            }
            View::Paper => {
                let fit = style::Fit::of(self.paper.generation(), reset);
                paper_view::paper_ui(ui, &mut self.settings, &self.paper, fit);
            }
            View::Plan => {
                let fit = style::Fit::of(self.plan.generation(), reset);
                if let Some(s) = plan_view::plan_ui(ui, &mut self.settings, &mut self.plan, fit) {
                    let m = Message::new("Opened a radar channel as the scenario (its unit u: m or mrad)", vec![]);
                    self.messages.push(m.about(&s));
                    self.settings.scenario = s;
                }
            }
        }
    }

    /// Keeps the page's URL fragment and title in step with the settings (browser only).
    fn publish(&mut self) {
        if self.bench_mode || self.published.as_ref() == Some(&self.settings) {
            return;
        }
        #[cfg(target_arch = "wasm32")]
        web::publish(&self.settings);
        self.published = Some(self.settings.clone());
    }

    fn top_bar_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.heading("SVME Lab");
            ui.separator();
            let tabs = [
                (View::Tracks, "Tracks", "Truth, measurements and estimates over time"),
                (View::Errors, "Error components", "SVME, noise and total errors over tracking time"),
                (View::Sweep, "Sweep", "A metric at the end of tracking over two parameters: heatmap and contours"),
                (
                    View::Plan,
                    "Radar plan",
                    "Range and azimuth channels of a radar: tracks and error ellipses in the plane",
                ),
                (
                    View::Paper,
                    "Paper",
                    "The paper's equations as printed and as corrected, its Fig. 3 and conclusion computed live",
                ),
            ];
            for (view, name, hint) in tabs {
                ui.selectable_value(&mut self.settings.view, view, t(name)).on_hover_text(t(hint));
            }
            ui.separator();
            if ui
                .button(t("⟲ Reset view"))
                .on_hover_text(t("Fit every plot to its data (or double-click a plot)"))
                .clicked()
            {
                self.reset_view = true;
            }
            if ui
                .button(t("Guided tour"))
                .on_hover_text(t("Eight steps through the paper's points, each setting up a scenario"))
                .clicked()
            {
                self.tour.go(0, &mut self.settings);
                self.reset_view = true;
            }
            #[cfg(target_arch = "wasm32")]
            if ui.button(t("Copy link")).on_hover_text(t("A link that opens exactly this scenario")).clicked() {
                ui.ctx().copy_text(web::href());
                self.messages.push(Message::new("Link copied", vec![]));
            }
            ui.separator();
            egui::ComboBox::from_id_salt("language")
                .selected_text(self.settings.lang.native_name())
                .show_ui(ui, |ui| {
                    for lang in i18n::Lang::ALL {
                        ui.selectable_value(&mut self.settings.lang, lang, lang.native_name());
                    }
                })
                .response
                .on_hover_text(t("Interface language"));
            ui.separator();
            ui.label(t("error = estimate − truth")).on_hover_text(t(
                "Sign convention of every error, curve and CSV column; u is the unit of the coordinate (m, mrad, …)",
            ));
        });
    }

    fn status_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label(fill(
                "computed in {compute} ms · frame {frame} ms",
                &[("compute", &format!("{:.2}", self.results.compute_ms)), ("frame", &format!("{:.1}", self.frame_ms))],
            ));
            let s = &self.results.scenario;
            ui.separator();
            ui.label(fill(
                "{n} samples at {rate} Hz",
                &[("n", &s.n_samples()), ("rate", &format!("{:.4}", s.rate_hz))],
            ));
            if self.runner.is_running() {
                let (done, total) = self.runner.progress();
                ui.separator();
                ui.label(t("Monte Carlo:"));
                ui.add(
                    egui::ProgressBar::new(done as f32 / total.max(1) as f32).desired_width(160.0).show_percentage(),
                );
                if ui.button(t("Cancel")).clicked() {
                    self.runner.cancel();
                    if self.mc.result.is_some() {
                        self.mc.status = McStatus::Cancelled;
                        self.series_for = None;
                    }
                    self.messages.push(Message::new("Monte Carlo cancelled", vec![]).about(&self.settings.scenario));
                }
            } else if let Some(mc) = &self.mc.result {
                ui.separator();
                ui.label(fill("Monte Carlo: {n} runs", &[("n", &mc.first().map_or(0, |m| m.runs))]));
            }
            if let Some(age) = self.mc_age() {
                ui.separator();
                ui.colored_label(ui.visuals().warn_fg_color, age);
            }
            if let Some(e) = &self.invalid {
                ui.separator();
                ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {}", i18n::scenario_error(e)));
            }
            for n in &self.results.notices {
                ui.separator();
                ui.colored_label(ui.visuals().warn_fg_color, format!("⚠ {n}"));
            }
            if let Some(m) = self.messages.last() {
                ui.separator();
                if m.is_error {
                    ui.colored_label(ui.visuals().error_fg_color, m.text());
                } else {
                    ui.label(m.text());
                }
            }
        });
    }

    fn files_ui(&mut self, ui: &mut egui::Ui) {
        ui.heading(t("Files"));
        #[cfg(not(target_arch = "wasm32"))]
        {
            ui.horizontal(|ui| {
                let label = ui.label(t("Export folder"));
                ui.text_edit_singleline(&mut self.settings.export_dir).labelled_by(label.id);
            });
            ui.horizontal_wrapped(|ui| {
                if ui
                    .button(t("Export curves CSV"))
                    .on_hover_text(t("One file per estimator, the CLI's columns"))
                    .clicked()
                {
                    let dir = std::path::PathBuf::from(&self.settings.export_dir);
                    let mc = if self.mc.is_stale() { None } else { self.mc.result.as_deref() };
                    let msg = match export::write_curves(&dir, &self.results, mc) {
                        Ok(files) => Message::new(
                            "Wrote {n} CSV files to {dir}",
                            vec![
                                ("n", Arg::Plain(files.len().to_string())),
                                ("dir", Arg::Plain(dir.display().to_string())),
                            ],
                        ),
                        Err(e) => Message::error("Export failed: {e}", vec![("e", Arg::Plain(e.to_string()))]),
                    };
                    self.messages.push(msg);
                }
                if ui.button(t("Save PNG")).on_hover_text(t("A picture of the window")).clicked() {
                    let path = std::path::PathBuf::from(&self.settings.export_dir).join("svme-lab.png");
                    let inbox = self.inbox.clone();
                    let ctx = ui.ctx().clone();
                    // The callback runs outside the frame: translate now.
                    let saved = t("Saved {path}").to_owned();
                    let failed = t("PNG failed: {e}").to_owned();
                    let callback = egui::ScreenshotCallback::new(move |image| {
                        let msg = match export::write_png(&path, &image) {
                            Ok(()) => saved.replace("{path}", &path.display().to_string()),
                            Err(e) => failed.replace("{e}", &e.to_string()),
                        };
                        if let Ok(mut m) = inbox.lock() {
                            m.push(msg);
                        }
                        ctx.request_repaint();
                    });
                    ui.ctx().send_viewport_cmd(egui::ViewportCommand::Screenshot(callback));
                }
            });
            ui.horizontal(|ui| {
                let label = ui.label(t("Scenario file"));
                ui.text_edit_singleline(&mut self.scenario_path).labelled_by(label.id);
            });
            ui.horizontal(|ui| {
                if ui
                    .button(t("Save scenario"))
                    .on_hover_text(t("The scenario and every view's settings (estimators, Monte Carlo, radar plan, sweep), as the CLI's --scenario and the Python package read it"))
                    .clicked()
                {
                    let path = std::path::PathBuf::from(&self.scenario_path);
                    let msg = match export::write_study(&path, &self.settings.to_study()) {
                        Ok(()) => Message::new("Saved {path}", vec![("path", Arg::Plain(path.display().to_string()))]),
                        Err(e) => Message::error("Save failed: {e}", vec![("e", Arg::Plain(e.to_string()))]),
                    };
                    self.messages.push(msg);
                }
                if ui.button(t("Open scenario")).on_hover_text(t("Or drop a JSON file on the window")).clicked() {
                    let path = std::path::PathBuf::from(&self.scenario_path);
                    self.open_scenario(&path);
                }
            });
        }
        #[cfg(target_arch = "wasm32")]
        ui.weak(t("Files are available in the desktop app."));
    }

    /// Loads a study or a plain scenario file; a bad one changes nothing and says which
    /// field is wrong.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn open_scenario(&mut self, path: &std::path::Path) {
        let loaded = export::read_study(path)
            .and_then(|(study, kind)| self.settings.with_study(study, kind).map_err(|e| i18n::scenario_error(&e)));
        match loaded {
            Ok(s) => {
                self.settings = s;
                self.reset_view = true;
                self.messages
                    .push(Message::new("Opened {path}", vec![("path", Arg::Plain(path.display().to_string()))]));
            }
            Err(e) => self.messages.push(Message::error("Not loaded: {e}", vec![("e", Arg::Plain(e.to_string()))])),
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn handle_dropped_files(&mut self, ctx: &egui::Context) {
        let dropped: Vec<std::path::PathBuf> = ctx.input(|i| {
            i.raw.dropped_files.iter().map(|f| f.path().to_path_buf()).filter(|p| !p.as_os_str().is_empty()).collect()
        });
        for path in dropped {
            self.open_scenario(&path);
        }
    }

    /// What the status bar says of a Monte Carlo result that is not of the current settings.
    fn mc_age(&self) -> Option<String> {
        if !self.mc.is_stale() {
            return None;
        }
        let changed = match &self.mc.computed_for {
            Some(old) => results::changed_fields(old, &self.results.scenario),
            None => Vec::new(),
        };
        let changed: Vec<&str> = changed.into_iter().map(t).collect();
        let what = if changed.is_empty() { t("earlier settings").to_owned() } else { changed.join(", ") };
        Some(match self.mc.status {
            McStatus::Cancelled => {
                fill("Monte Carlo cancelled: the faded points are of before the change of {what}", &[("what", &what)])
            }
            _ => fill("Monte Carlo updating…: the faded points are of before the change of {what}", &[("what", &what)]),
        })
    }

    /// Messages from work finished elsewhere (the screenshot callback).
    fn drain_inbox(&mut self) {
        if let Ok(mut m) = self.inbox.lock() {
            for text in m.drain(..) {
                self.messages.push_text(text);
            }
        }
    }
}

/// The English name of a view's tab (drawn through `t`).
fn view_name(view: View) -> &'static str {
    match view {
        View::Tracks => "Tracks",
        View::Errors => "Error components",
        View::Sweep => "Sweep",
        View::Plan => "Radar plan",
        View::Paper => "Paper",
    }
}

/// The settings that the computed results depend on.
fn compute_key(s: &Settings) -> Settings {
    Settings {
        scenario: s.scenario.clone(),
        enabled: s.enabled,
        mc_runs: s.mc_runs,
        highlighted_run: s.highlighted_run,
        ..Settings::default()
    }
}

/// The settings that the plotted series depend on (besides the results).
fn series_key(s: &Settings) -> Settings {
    Settings { normalised: s.normalised, lang: s.lang, ..compute_key(s) }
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
