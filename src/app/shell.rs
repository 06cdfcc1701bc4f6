//! The frame around the views: the top bar, the side panel, the status bar, and the
//! central view chosen. Everything here reads the app and writes to [`Changes`].

use super::controls;
use super::i18n::{self, fill, t};
use super::layout::Mode;
use super::results::{self, McStatus};
use super::settings::{Theme, View};
use super::views::{self, Action, Changes, ViewCtx};
use super::{SvmeApp, files, style};

impl SvmeApp {
    /// The drawing: panels and the current view, as the layout has them.
    pub(super) fn draw(&self, ui: &mut egui::Ui, cx: &ViewCtx<'_>, out: &mut Changes) {
        let layout = cx.layout;
        if layout.mode == Mode::Embed {
            egui::CentralPanel::default().show(ui, |ui| {
                egui::Panel::bottom("embed-link").show_separator_line(false).show(ui, embed_link_ui);
                self.view_ui(ui, cx, out);
            });
            return;
        }
        self.tour.window_ui(ui.ctx(), out);
        match layout.mode {
            Mode::Presentation => {
                egui::Panel::left("strip")
                    .exact_size(46.0)
                    .resizable(false)
                    .show(ui, |ui| strip_ui(ui, cx, self.drawer_open, out));
            }
            _ => {
                egui::Panel::top("top").show(ui, |ui| top_bar_ui(ui, layout, self.drawer_open, out));
            }
        }
        egui::Panel::bottom("status").show(ui, |ui| self.status_ui(ui, layout.compact, out));
        super::param::set_stacked(ui.ctx(), layout.compact);
        let controls = |ui: &mut egui::Ui, out: &mut Changes| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                controls::controls_ui(ui, out);
                ui.separator();
                files::files_ui(ui, out);
            });
        };
        if !layout.drawer {
            egui::Panel::left("controls").resizable(true).default_size(330.0).show(ui, |ui| controls(ui, out));
        }
        egui::CentralPanel::default().show(ui, |ui| {
            if layout.drawer && self.drawer_open {
                // The drawer takes the view's place: a phone has no room for both.
                if ui.button(t("× Close the controls")).clicked() {
                    out.push(Action::ToggleDrawer);
                }
                controls(ui, out);
            } else {
                self.view_ui(ui, cx, out);
            }
        });
    }

    /// The central view.
    fn view_ui(&self, ui: &mut egui::Ui, cx: &ViewCtx<'_>, out: &mut Changes) {
        match cx.settings.view {
            View::Tracks => views::tracks::ui(ui, cx, &self.tracks, out),
            View::Errors => views::errors::ui(ui, cx, &self.errors, out),
            View::Sweep => views::sweep::ui(ui, cx, &self.sweep, out),
            View::Plan => views::plan::ui(ui, cx, &self.plan, out),
            View::Paper => views::paper::ui(ui, cx, &self.paper, out),
            View::Budget => views::budget::ui(ui, cx, &self.budget, out),
        }
    }

    /// The status bar; `compact` (a phone) leaves out the timings and the sample count.
    fn status_ui(&self, ui: &mut egui::Ui, compact: bool, out: &mut Changes) {
        ui.horizontal_wrapped(|ui| {
            ui.strong(t("error = estimate − truth")).on_hover_text(t(
                "Sign convention of every error, curve and CSV column; u is the unit of the coordinate (m, mrad, …)",
            ));
            if !compact {
                ui.separator();
                ui.label(fill(
                    "computed in {compute} ms · frame {frame} ms",
                    &[
                        ("compute", &format!("{:.2}", self.results.compute_ms)),
                        ("frame", &format!("{:.1}", self.frame_ms)),
                    ],
                ));
                let s = &self.results.scenario;
                ui.separator();
                ui.label(fill(
                    "{n} samples at {rate} Hz",
                    &[("n", &s.n_samples()), ("rate", &format!("{:.4}", s.rate_hz))],
                ));
            }
            if let Some(age) = self.results_age() {
                // Shown on a phone too: the curves on screen are not of the settings.
                ui.separator();
                ui.spinner();
                ui.colored_label(ui.visuals().warn_fg_color, age);
            }
            if self.runner.is_running() {
                let (done, total) = self.runner.progress();
                ui.separator();
                ui.label(t("Monte Carlo:"));
                ui.add(
                    egui::ProgressBar::new(done as f32 / total.max(1) as f32).desired_width(160.0).show_percentage(),
                );
                if ui.button(t("Cancel")).clicked() {
                    out.push(Action::CancelMonteCarlo);
                }
            } else if let Some(mc) = self.mc.result.as_ref().filter(|_| !compact) {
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

    /// What the status bar says while a recompute is under way in the background: the
    /// results shown are of before the change of the fields it names.
    fn results_age(&self) -> Option<String> {
        if !self.is_recomputing() {
            return None;
        }
        let (live, _) = results::live_scenario(&self.settings);
        let changed: Vec<&str> = results::changed_fields(&self.results.scenario, &live).into_iter().map(t).collect();
        let what = if changed.is_empty() { t("earlier settings").to_owned() } else { changed.join(", ") };
        Some(fill("Updating…: the curves shown are of before the change of {what}", &[("what", &what)]))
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
}

/// The small "open in SVME Lab" line under an embedded plot.
fn embed_link_ui(ui: &mut egui::Ui) {
    ui.horizontal(|ui| {
        #[cfg(target_arch = "wasm32")]
        ui.hyperlink_to(t("open in SVME Lab ↗"), super::web::app_href());
        #[cfg(not(target_arch = "wasm32"))]
        ui.weak(t("SVME Lab"));
        ui.weak(t("error = estimate − truth"));
    });
}

/// The presentation's slim strip: controls (a drawer), previous/next, the UI scale, leave.
fn strip_ui(ui: &mut egui::Ui, cx: &ViewCtx<'_>, drawer_open: bool, out: &mut Changes) {
    // Short labels: they never wrap inside the slim strip.
    ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
    ui.vertical_centered(|ui| {
        if ui.selectable_label(drawer_open, "☰").on_hover_text(t("Controls")).clicked() {
            out.push(Action::ToggleDrawer);
        }
        ui.separator();
        let tabs = [View::Tracks, View::Errors, View::Sweep, View::Plan, View::Paper, View::Budget];
        for (view, icon) in tabs.into_iter().zip(["T", "E", "S", "R", "P", "B"]) {
            let name = t(super::update::view_name(view));
            ui.selectable_value(&mut out.settings.view, view, icon).on_hover_text(name);
        }
        ui.separator();
        let hint = t("Previous / next step of the tour (or preset): ← →");
        if ui.button("◀").on_hover_text(hint).clicked() {
            out.push(Action::StepBy(-1));
        }
        if ui.button("▶").on_hover_text(hint).clicked() {
            out.push(Action::StepBy(1));
        }
        ui.separator();
        let scale = cx.settings.present_scale;
        if ui.add_enabled(scale < 2.0, egui::Button::new("A+")).on_hover_text(t("Larger text and lines")).clicked() {
            out.push(Action::PresentScale(scale + 0.25));
        }
        ui.label(format!("{}×", style::format_value(f64::from(scale))));
        if ui.add_enabled(scale > 1.0, egui::Button::new("A−")).on_hover_text(t("Smaller text and lines")).clicked() {
            out.push(Action::PresentScale(scale - 0.25));
        }
        ui.separator();
        if ui.button("×").on_hover_text(t("Leave the presentation (Esc)")).clicked() {
            out.push(Action::Present(false));
        }
    });
}

/// The view tabs, Reset view, the tour, the presentation, the link (browser), the theme,
/// the language, the sign convention. A narrow window folds the tabs into a menu and
/// opens the controls from a button; a phone folds the buttons into a "⋯" menu too, so
/// the bar keeps to one row.
fn top_bar_ui(ui: &mut egui::Ui, layout: super::layout::Layout, drawer_open: bool, out: &mut Changes) {
    let drawer = layout.drawer;
    ui.horizontal_wrapped(|ui| {
        if drawer {
            if ui.selectable_label(drawer_open, t("☰ Controls")).clicked() {
                out.push(Action::ToggleDrawer);
            }
        } else {
            ui.heading("SVME Lab");
        }
        ui.separator();
        if drawer {
            let label = ui.label(t("View"));
            egui::ComboBox::from_id_salt("view-menu")
                .selected_text(t(super::update::view_name(out.settings.view)))
                .show_ui(ui, |ui| view_tabs(ui, out))
                .response
                .labelled_by(label.id);
        } else {
            view_tabs(ui, out);
        }
        ui.separator();
        if layout.compact {
            ui.menu_button("⋯", |ui| {
                bar_buttons(ui, out);
                ui.separator();
                preferences_ui(ui, out);
            })
            .response
            .on_hover_text(t("Reset view, guided tour, presentation, link, theme, language"));
        } else {
            bar_buttons(ui, out);
            ui.separator();
            preferences_ui(ui, out);
        }
    });
}

/// Reset view, the guided tour, the presentation, the link (browser).
fn bar_buttons(ui: &mut egui::Ui, out: &mut Changes) {
    if ui.button(t("⟲ Reset view")).on_hover_text(t("Fit every plot to its data (or double-click a plot)")).clicked()
    {
        out.push(Action::ResetView);
    }
    if ui
        .button(t("Guided tour"))
        .on_hover_text(t("Eight steps through the paper's points, each setting up a scenario"))
        .clicked()
    {
        out.push(Action::Tour(Some(0)));
    }
    if ui
        .button(t("▣ Present"))
        .on_hover_text(t("One plot fills the window, large text for the back row (F5 or P; Esc leaves)"))
        .clicked()
    {
        out.push(Action::Present(true));
    }
    #[cfg(target_arch = "wasm32")]
    if ui.button(t("Copy link")).on_hover_text(t("A link that opens exactly this scenario")).clicked() {
        ui.ctx().copy_text(super::web::href());
        out.push(Action::Notify(super::messages::Message::new("Link copied", vec![])));
    }
}

/// The theme and the interface language.
fn preferences_ui(ui: &mut egui::Ui, out: &mut Changes) {
    // The icon alone on the bar (the names are in the menu): room for the Ukrainian labels.
    let icon = t(out.settings.theme.label()).split(' ').next().unwrap_or_default().to_owned();
    egui::ComboBox::from_id_salt("theme")
        .selected_text(icon)
        .width(40.0)
        .show_ui(ui, |ui| {
            for theme in Theme::ALL {
                ui.selectable_value(&mut out.settings.theme, theme, t(theme.label()));
            }
        })
        .response
        .on_hover_text(t("Light for a lit room or print, dark for a dim one, or as the system says"));
    egui::ComboBox::from_id_salt("language")
        .selected_text(out.settings.lang.native_name())
        .show_ui(ui, |ui| {
            for lang in i18n::Lang::ALL {
                ui.selectable_value(&mut out.settings.lang, lang, lang.native_name());
            }
        })
        .response
        .on_hover_text(t("Interface language"));
}

/// The view tabs.
fn view_tabs(ui: &mut egui::Ui, out: &mut Changes) {
    let tabs = [
        (View::Tracks, "Tracks", "Truth, measurements and estimates over time"),
        (View::Errors, "Error components", "SVME, noise and total errors over tracking time"),
        (View::Sweep, "Sweep", "A metric at the end of tracking over two parameters: heatmap and contours"),
        (View::Plan, "Radar plan", "Range and azimuth channels of a radar: tracks and error ellipses in the plane"),
        (
            View::Paper,
            "Paper",
            "The paper's equations as printed and as corrected, its Fig. 3 and conclusion computed live",
        ),
        (View::Budget, "Budget", "Each error source's share of the error variance: which source to fix first"),
    ];
    for (view, name, hint) in tabs {
        ui.selectable_value(&mut out.settings.view, view, t(name)).on_hover_text(t(hint));
    }
}
