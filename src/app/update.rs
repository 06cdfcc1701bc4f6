//! The update step, before any drawing: results of the scenario, the Monte Carlo, every
//! view's state, the playing cursor; and, after the drawing, the user's changes applied.

use super::messages::{Arg, Message};
use super::results::{self, McShown, McStatus, capped_runs, compute, live_scenario, sync_monte_carlo};
use super::settings::{Settings, View};
use super::views::{Action, Changes};
use super::{SvmeApp, i18n, mc};
use crate::analysis::monte_carlo::McJob;

impl SvmeApp {
    /// The update step: everything the drawing reads is brought up to date here.
    pub(super) fn update(&mut self, ctx: &egui::Context, dt_s: f64) {
        i18n::set_lang(self.settings.lang);
        self.poll_monte_carlo(ctx);
        self.drain_inbox();
        let now_s = ctx.input(|i| i.time);
        if let Some(wait_s) = self.messages.age(now_s, &self.settings.scenario) {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait_s.max(0.05)));
        }
        #[cfg(not(target_arch = "wasm32"))]
        self.open_dropped_files(ctx);
        self.recompute_if_needed();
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
        }
    }

    /// Recomputes when a setting that the results depend on changed.
    pub(super) fn recompute_if_needed(&mut self) {
        let key = compute_key(&self.settings);
        if self.computed_for.as_ref() == Some(&key) {
            return;
        }
        let (live, _) = live_scenario(&self.settings);
        if let Err(e) = live.validate().and_then(|()| results::check_live(&live)) {
            // Keep the last good results; say what is wrong.
            self.invalid = Some(e);
            return;
        }
        self.invalid = None;
        self.results = compute(&self.settings);
        self.results_generation += 1;
        self.runner.cancel();
        self.restart_monte_carlo(&live);
        self.computed_for = Some(key);
    }

    /// The Monte Carlo of new settings: in the frame when it is small, else in the
    /// background, the last complete result staying on screen (marked stale) meanwhile.
    fn restart_monte_carlo(&mut self, live: &crate::model::Scenario) {
        self.mc_generation += 1;
        if let Some(result) = sync_monte_carlo(live, &self.settings) {
            self.mc = McShown { result: Some(result), computed_for: Some(live.clone()), status: McStatus::Current };
            return;
        }
        let runs = capped_runs(live, &self.settings);
        let every = (live.n_samples() / 400).max(1);
        let jobs: Vec<McJob> = if self.settings.mc_runs == 0 {
            Vec::new()
        } else {
            self.settings.enabled.iter().filter_map(|k| McJob::new(live, k, runs, every).ok()).collect()
        };
        if jobs.is_empty() {
            self.mc = McShown::default();
        } else {
            self.runner.start(mc::McBatch::new(jobs), self.results_generation);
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
                }
            }
            Action::ResetDefaults => self.rebuild_settings(|s| *s = Settings::default()),
            Action::Tour(step) => {
                match step {
                    Some(i) => self.tour.go(i, &mut self.settings),
                    None => self.tour.step = None,
                }
                self.reset_view = true;
            }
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
