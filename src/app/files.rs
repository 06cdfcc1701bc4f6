//! The side panel's Files section (desktop): exports, the window's picture, the scenario
//! file; and the file work itself, done when the app applies the actions.

use super::i18n::t;
use super::views::Changes;
// Only the desktop's file work (not in the browser build).
#[cfg(not(target_arch = "wasm32"))]
use super::{
    SvmeApp, i18n,
    messages::{Arg, Message},
    views::Action,
};

/// The Files section: its buttons ask for actions; the folder and file fields edit the
/// settings.
pub(super) fn files_ui(ui: &mut egui::Ui, out: &mut Changes) {
    ui.heading(t("Files"));
    #[cfg(not(target_arch = "wasm32"))]
    {
        ui.horizontal(|ui| {
            let label = ui.label(t("Export folder"));
            ui.text_edit_singleline(&mut out.settings.export_dir).labelled_by(label.id);
        });
        ui.horizontal_wrapped(|ui| {
            if ui.button(t("Export curves CSV")).on_hover_text(t("One file per estimator, the CLI's columns")).clicked()
            {
                out.push(Action::ExportCurves);
            }
            if ui.button(t("Save PNG")).on_hover_text(t("A picture of the window")).clicked() {
                out.push(Action::SavePng);
            }
        });
        ui.horizontal(|ui| {
            let label = ui.label(t("Scenario file"));
            ui.text_edit_singleline(&mut out.settings.scenario_file).labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            if ui
                .button(t("Save scenario"))
                .on_hover_text(t("The scenario and every view's settings (estimators, Monte Carlo, radar plan, sweep), as the CLI's --scenario and the Python package read it"))
                .clicked()
            {
                out.push(Action::SaveScenario);
            }
            if ui.button(t("Open scenario")).on_hover_text(t("Or drop a JSON file on the window")).clicked() {
                out.push(Action::OpenScenario);
            }
        });
    }
    #[cfg(target_arch = "wasm32")]
    ui.weak(t("Curves, scenarios and window pictures are saved in the desktop app; figures download here."));
    super::figure_export::figure_ui(ui, out);
}

#[cfg(not(target_arch = "wasm32"))]
impl SvmeApp {
    /// Writes the exact curves (and a current Monte Carlo) to the export folder.
    pub(super) fn export_curves(&mut self) {
        let dir = std::path::PathBuf::from(&self.settings.export_dir);
        let mc = if self.mc.is_stale() { None } else { self.mc.result.as_deref() };
        let msg = match super::export::write_curves(&dir, &self.results, mc) {
            Ok(files) => Message::new(
                "Wrote {n} CSV files to {dir}",
                vec![("n", Arg::Plain(files.len().to_string())), ("dir", Arg::Plain(dir.display().to_string()))],
            ),
            Err(e) => Message::error("Export failed: {e}", vec![("e", Arg::Plain(e.to_string()))]),
        };
        self.messages.push(msg);
    }

    /// Asks eframe for a picture of the window; it is written when it arrives.
    pub(super) fn save_png(&mut self, ctx: &egui::Context) {
        let path = std::path::PathBuf::from(&self.settings.export_dir).join("svme-lab.png");
        let inbox = self.inbox.clone();
        let repaint = ctx.clone();
        // The callback runs outside the frame: translate now.
        let saved = t("Saved {path}").to_owned();
        let failed = t("PNG failed: {e}").to_owned();
        let callback = egui::ScreenshotCallback::new(move |image| {
            let msg = match super::export::write_png(&path, &image) {
                Ok(()) => saved.replace("{path}", &path.display().to_string()),
                Err(e) => failed.replace("{e}", &e.to_string()),
            };
            if let Ok(mut m) = inbox.lock() {
                m.push(msg);
            }
            repaint.request_repaint();
        });
        ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(callback));
    }

    /// Saves the settings as a study file.
    pub(super) fn save_scenario(&mut self) {
        let path = std::path::PathBuf::from(&self.settings.scenario_file);
        let msg = match super::export::write_study(&path, &self.settings.to_study()) {
            Ok(()) => Message::new("Saved {path}", vec![("path", Arg::Plain(path.display().to_string()))]),
            Err(e) => Message::error("Save failed: {e}", vec![("e", Arg::Plain(e.to_string()))]),
        };
        self.messages.push(msg);
    }

    /// Loads a study or a plain scenario file; a bad one changes nothing and says which
    /// field is wrong.
    pub fn open_scenario(&mut self, path: &std::path::Path) {
        let loaded = super::export::read_study(path)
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

    /// Opens files dropped on the window.
    pub(super) fn open_dropped_files(&mut self, ctx: &egui::Context) {
        let dropped: Vec<std::path::PathBuf> = ctx.input(|i| {
            i.raw.dropped_files.iter().map(|f| f.path().to_path_buf()).filter(|p| !p.as_os_str().is_empty()).collect()
        });
        for path in dropped {
            self.open_scenario(&path);
        }
    }
}
