//! The error view's legend strip above its plots (a click hides or shows an estimator),
//! the key of line patterns and markers, and the caption of the stretches rounding decides.

use egui::Ui;
use egui_plot::LineStyle;

use super::state::ErrorSeries;
use crate::app::i18n::{fill, t};
use crate::app::settings::{PaperPage, View};
use crate::app::style;
use crate::app::views::Changes;
use crate::estimate::EstimatorKind;

/// The legend of every plot of the view, above them: each estimator (a click hides or
/// shows it; coinciding ones are named together), then what each line pattern means.
pub(super) fn legend_ui(ui: &mut Ui, series: &ErrorSeries, hidden: &mut Vec<EstimatorKind>) {
    ui.horizontal_wrapped(|ui| {
        for es in &series.estimators {
            let Some(kind) = es.kind else { continue };
            let shown = !hidden.contains(&kind);
            let name = match es.same_as {
                Some(other) => {
                    fill("{a} = {b} (rings)", &[("a", &t(style::short(kind))), ("b", &t(style::short(other)))])
                }
                None => t(style::short(kind)).to_owned(),
            };
            let col = if shown { style::colour(kind) } else { style::colour(kind).gamma_multiply(0.3) };
            let (rect, _) = ui.allocate_exact_size(egui::vec2(22.0, 14.0), egui::Sense::hover());
            ui.painter().line_segment(
                [egui::pos2(rect.left(), rect.center().y), egui::pos2(rect.right(), rect.center().y)],
                egui::Stroke::new(3.0, col),
            );
            style::paint_marker(ui.painter(), rect.center(), style::marker(kind), 4.5, col);
            let text = if shown { egui::RichText::new(name) } else { egui::RichText::new(name).strikethrough().weak() };
            if ui
                .selectable_label(false, text)
                .on_hover_text(t("Click to hide or show this estimator's curves in every plot"))
                .clicked()
            {
                if shown {
                    hidden.push(kind);
                } else {
                    hidden.retain(|k| *k != kind);
                }
            }
        }
    });
    let ink = ui.visuals().text_color();
    ui.horizontal_wrapped(|ui| {
        for (pattern, name) in [
            (LineStyle::Solid, "total"),
            (LineStyle::dashed_loose(), "SVME part"),
            (LineStyle::dotted_dense(), "noise part"),
        ] {
            style::pattern_sample(ui, pattern, ink);
            ui.small(t(name));
        }
        let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
        style::paint_marker(ui.painter(), rect.center(), egui_plot::MarkerShape::Diamond, 4.0, ink);
        ui.small(t("Monte Carlo RMS with its 95 % band"));
        style::pattern_sample(ui, LineStyle::Solid, style::ink(ui.visuals().dark_mode));
        ui.small(t("the paper's continuous formula (SVME part)"));
    });
}

/// Says which estimators' curves rounding decides (the shaded stretches), and where to
/// read why.
pub(super) fn unreliable_ui(ui: &mut Ui, series: &ErrorSeries, out: &mut Changes) {
    let hidden = out.settings.hidden.clone();
    for u in series.unreliable.iter().filter(|u| !hidden.contains(&u.kind)) {
        ui.horizontal_wrapped(|ui| {
            let text = fill(
                "⚠ rounding decides the shaded part of the {name} curve (σ_am/σ_n = {ratio}): a change of 1e-11 in an input moves it visibly",
                &[("name", &t(style::short(u.kind))), ("ratio", &u.ratio)],
            );
            ui.colored_label(ui.visuals().warn_fg_color, text);
            if ui.link(t("Why? (Paper view)")).clicked() {
                out.settings.view = View::Paper;
                out.settings.paper_page = PaperPage::Stability;
            }
        });
    }
}
