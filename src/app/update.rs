//! The update step, before any drawing: results of the scenario, the Monte Carlo, every
//! view's state, the playing cursor; and, after the drawing, the user's changes applied.

use super::layout::{Layout, Mode};
use super::messages::{Arg, Message};
use super::results::{self, McShown, McStatus, capped_runs, compute, live_scenario, sync_monte_carlo};
use super::settings::{Settings, Theme, View};
use super::views::{Action, Changes};
use super::{SvmeApp, i18n, mc, recompute};

impl SvmeApp {
    /// The update step: everything the drawing reads is brought up to date here.
    pub(super) fn update(&mut self, ctx: &egui::Context, dt_s: f64) {
        i18n::set_lang(self.settings.lang);
        self.apply_theme(ctx);
        self.keys(ctx);
        self.layout = Layout::of(ctx.content_rect().size(), self.mode);
        // Finger-sized widgets where a phone shows the controls; an embed (a plot and its
        // legend) keeps its rows compact: its room is the plot's.
        touch_targets(ctx, self.layout.drawer && self.mode == Mode::Normal);
        self.poll_monte_carlo(ctx);
        self.drain_inbox();
        let now_s = ctx.input(|i| i.time);
        if let Some(wait_s) = self.messages.age(now_s, &self.settings.scenario) {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait_s.max(0.05)));
        }
        #[cfg(not(target_arch = "wasm32"))]
        self.open_dropped_files(ctx);
        self.recompute_if_needed();
        if self.is_recomputing() {
            ctx.request_repaint();
        }
        let t_end = self.results.track.t_s.last().copied().unwrap_or(0.0);
        if self.tracks.playing {
            self.settings.cursor_s = self.tracks.advance(self.settings.cursor_s, dt_s, t_end);
            ctx.request_repaint();
        }
        match self.settings.view {
            View::Tracks => self.tracks.update(&self.results, self.results_generation),
            View::Errors => {
                self.errors.update(&self.settings, &self.results, self.results_generation, &self.mc, self.mc_generation)
            }
            View::Sweep => self.sweep.update(&self.settings, ctx),
            View::Plan => self.plan.update(&self.settings.radar),
            View::Paper => self.paper.update(&self.settings),
            View::Budget => {
                self.budget.update(&self.settings, &self.results);
                if self.budget.is_updating() {
                    ctx.request_repaint();
                }
            }
        }
    }

    /// Recomputes when a setting that the results depend on changed: within the frame when
    /// that is small ([`recompute::fits_frame`]), else in the background, the results on
    /// screen staying (marked as updating) until it is done. A recompute under way is not
    /// cancelled by a further change: it finishes, is shown, and the latest settings are
    /// computed next, so that the curves keep following a slider while it is dragged.
    pub(super) fn recompute_if_needed(&mut self) {
        self.recompute(false);
    }

    /// [`Self::recompute_if_needed`]; `in_frame`: within the frame whatever its size (the
    /// app's first results).
    pub(super) fn recompute(&mut self, in_frame: bool) {
        if let Some((_, results)) = self.recompute.poll(8.0) {
            if let Some(key) = self.recomputing_for.take() {
                self.install(results, key);
            }
        }
        let key = compute_key(&self.settings);
        if self.computed_for.as_ref() == Some(&key) {
            // Back at the settings shown: what is under way is for others.
            self.cancel_recompute();
            return;
        }
        if self.recomputing_for.as_ref() == Some(&key) {
            return;
        }
        let (live, _) = live_scenario(&self.settings);
        if let Err(e) = live.validate().and_then(|()| results::check_live(&live)) {
            // Keep the last good results; say what is wrong.
            self.invalid = Some(e);
            self.cancel_recompute();
            return;
        }
        self.invalid = None;
        if in_frame || recompute::fits_frame(&key) {
            self.cancel_recompute();
            let results = compute(&key);
            self.install(results, key);
        } else if !self.recompute.is_running() {
            self.recompute.start(recompute::RecomputeJob::new(&key), self.results_generation);
            self.recomputing_for = Some(key);
        }
    }

    /// Whether the results shown are of earlier settings, a recompute of the current ones
    /// being under way.
    pub fn is_recomputing(&self) -> bool {
        self.recompute.is_running()
    }

    fn cancel_recompute(&mut self) {
        self.recompute.cancel();
        self.recomputing_for = None;
    }

    /// Shows the results computed for `key` (a [`compute_key`]), and starts their Monte
    /// Carlo when they are of the current settings (else it waits for those).
    fn install(&mut self, results: results::Results, key: Settings) {
        self.results = results;
        self.results_generation += 1;
        self.runner.cancel();
        if key == compute_key(&self.settings) {
            let (live, _) = live_scenario(&key);
            self.restart_monte_carlo(&live, &key);
        } else {
            self.mc_generation += 1;
            if self.mc.result.is_some() {
                self.mc.status = McStatus::Updating;
            }
        }
        self.computed_for = Some(key);
    }

    /// The Monte Carlo of new settings: in the frame when it is small, else in the
    /// background, the last complete result staying on screen (marked stale) meanwhile.
    fn restart_monte_carlo(&mut self, live: &crate::model::Scenario, settings: &Settings) {
        self.mc_generation += 1;
        if let Some(result) = sync_monte_carlo(live, settings) {
            self.mc = McShown { result: Some(result), computed_for: Some(live.clone()), status: McStatus::Current };
            return;
        }
        let runs = capped_runs(live, settings);
        let every = (live.n_samples() / 400).max(1);
        let kinds = if settings.mc_runs == 0 { Vec::new() } else { settings.enabled_kinds() };
        let batch = mc::McBatch::of(live, &kinds, runs, every);
        if batch.is_empty() {
            self.mc = McShown::default();
        } else {
            self.runner.start(batch, self.results_generation);
            self.mc.status = McStatus::Updating;
        }
    }

    fn poll_monte_carlo(&mut self, ctx: &egui::Context) {
        if let Some((generation, res)) = self.runner.poll(8.0) {
            if generation == self.results_generation {
                let computed_for = Some(self.results.scenario.clone());
                self.mc = McShown { result: Some(res), computed_for, status: McStatus::Current };
                self.mc_generation += 1;
            }
        }
        if self.runner.is_running() {
            ctx.request_repaint();
        }
    }

    /// Applies what the drawing wrote: the edited settings, then the actions in order.
    /// Returns whether anything changed (the next frame then comes at once).
    pub(super) fn apply(&mut self, changes: Changes, ctx: &egui::Context) -> bool {
        let Changes { settings, actions } = changes;
        let changed = settings != self.settings || !actions.is_empty();
        // A view switched to is brought up to date in the next update step; its plots
        // refit when their data changed meanwhile, else keep the user's zoom.
        self.settings = settings;
        for action in actions {
            self.act(action, ctx);
        }
        changed
    }

    fn act(&mut self, action: Action, ctx: &egui::Context) {
        match action {
            Action::UseScenario(s, m) => {
                self.messages.push(m);
                self.settings.scenario = *s;
            }
            Action::TogglePlayback => self.tracks.playing = !self.tracks.playing,
            Action::CancelMonteCarlo => {
                self.runner.cancel();
                if self.mc.result.is_some() {
                    self.mc.status = McStatus::Cancelled;
                }
                self.messages.push(Message::new("Monte Carlo cancelled", vec![]).about(&self.settings.scenario));
            }
            Action::CancelSweep => self.sweep.cancel(),
            Action::ResetView => self.reset_view = true,
            Action::Preset(i) => {
                if let Some(p) = super::PRESETS.get(i) {
                    self.rebuild_settings(p.apply);
                    self.last_preset = Some(i);
                }
            }
            Action::ResetDefaults => self.rebuild_settings(|s| *s = Settings::default()),
            Action::Tour(Some(i)) => self.act_tour(i),
            Action::Tour(None) => self.tour.step = None,
            Action::Notify(m) => self.messages.push(m),
            #[cfg(not(target_arch = "wasm32"))]
            Action::ExportCurves => self.export_curves(),
            #[cfg(not(target_arch = "wasm32"))]
            Action::SavePng => self.save_png(ctx),
            #[cfg(not(target_arch = "wasm32"))]
            Action::SaveScenario => self.save_scenario(),
            #[cfg(not(target_arch = "wasm32"))]
            Action::OpenScenario => {
                let path = std::path::PathBuf::from(&self.settings.scenario_file);
                self.open_scenario(&path);
            }
            Action::SaveFigure => self.save_figure(ctx),
            Action::Present(on) => self.present(on, ctx),
            Action::ToggleDrawer => self.drawer_open = !self.drawer_open,
            Action::StepBy(by) => self.step(by),
            Action::PresentScale(scale) => {
                self.settings.present_scale = scale.clamp(1.0, 2.0);
                if self.mode == Mode::Presentation {
                    ctx.set_zoom_factor(self.settings.present_scale);
                }
            }
            #[cfg(target_arch = "wasm32")]
            Action::ExportCurves | Action::SavePng | Action::SaveScenario | Action::OpenScenario => {
                let _ = ctx;
            }
        }
    }

    /// Rebuilds the settings (a preset, the defaults), keeping the user's preferences, and
    /// says when that switched the view.
    fn rebuild_settings(&mut self, rebuild: fn(&mut Settings)) {
        let preferences = self.settings.preferences();
        let view = self.settings.view;
        rebuild(&mut self.settings);
        self.settings.restore(preferences);
        self.reset_view = true;
        if self.settings.view != view {
            let m = Message::new(
                "The preset switched to the {view} view",
                vec![("view", Arg::Key(view_name(self.settings.view)))],
            );
            self.messages.push(m.about(&self.settings.scenario));
        }
    }

    /// Follows the theme setting (light, dark, or the system's).
    fn apply_theme(&self, ctx: &egui::Context) {
        let want = match self.settings.theme {
            Theme::System => egui::ThemePreference::System,
            Theme::Light => egui::ThemePreference::Light,
            Theme::Dark => egui::ThemePreference::Dark,
        };
        if ctx.options(|o| o.theme_preference) != want {
            ctx.set_theme(want);
        }
    }

    /// The presentation's keys: F5 or P enters and leaves, Esc leaves; the arrow keys step
    /// the guided tour when it is open, else the presets.
    fn keys(&mut self, ctx: &egui::Context) {
        use egui::Key;
        let typing = ctx.egui_wants_keyboard_input();
        let (f5, p, esc, left, right) = ctx.input(|i| {
            (
                i.key_pressed(Key::F5),
                i.key_pressed(Key::P),
                i.key_pressed(Key::Escape),
                i.key_pressed(Key::ArrowLeft),
                i.key_pressed(Key::ArrowRight),
            )
        });
        let presenting = self.mode == Mode::Presentation;
        if f5 || (p && !typing) {
            self.present(!presenting, ctx);
        } else if esc && presenting {
            self.present(false, ctx);
        } else if presenting && !typing && (left || right) {
            self.step(if right { 1 } else { -1 });
        }
    }

    /// One step forward (`+1`) or back through the tour when it is open, else the presets.
    fn step(&mut self, by: isize) {
        if let Some(i) = self.tour.step {
            let n = super::tour::STEPS.len() as isize;
            self.act_tour((i as isize + by).clamp(0, n - 1) as usize);
        } else {
            let n = super::PRESETS.len() as isize;
            let next = match self.last_preset {
                Some(i) => (i as isize + by).rem_euclid(n),
                None if by > 0 => 0,
                None => n - 1,
            };
            if let Some(p) = super::PRESETS.get(next as usize) {
                self.rebuild_settings(p.apply);
                self.last_preset = Some(next as usize);
            }
        }
    }

    fn act_tour(&mut self, i: usize) {
        self.tour.go(i, &mut self.settings);
        self.reset_view = true;
    }

    /// Enters or leaves the presentation mode: the UI scale goes to the presentation's
    /// (and back to what it was); the views show one plot each.
    fn present(&mut self, on: bool, ctx: &egui::Context) {
        if on == (self.mode == Mode::Presentation) || self.mode == Mode::Embed {
            return;
        }
        if on {
            self.zoom_before = Some(ctx.zoom_factor());
            ctx.set_zoom_factor(self.settings.present_scale);
            self.mode = Mode::Presentation;
        } else {
            ctx.set_zoom_factor(self.zoom_before.take().unwrap_or(1.0));
            self.mode = Mode::Normal;
        }
        self.drawer_open = false;
        self.reset_view = true;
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
pub(super) fn view_name(view: View) -> &'static str {
    match view {
        View::Tracks => "Tracks",
        View::Errors => "Error components",
        View::Sweep => "Sweep",
        View::Plan => "Radar plan",
        View::Paper => "Paper",
        View::Budget => "Budget",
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

/// Taller widgets for fingers in narrow (phone) layouts: sliders and buttons of ~40 points.
fn touch_targets(ctx: &egui::Context, on: bool) {
    let want = if on { 40.0 } else { egui::Spacing::default().interact_size.y };
    if ctx.global_style().spacing.interact_size.y != want {
        ctx.all_styles_mut(|s| {
            s.spacing.interact_size.y = want;
            s.spacing.button_padding.y = if on { 10.0 } else { egui::Spacing::default().button_padding.y };
        });
    }
}
