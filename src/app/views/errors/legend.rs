//! The error view's legend strip above its plots (a click hides or shows an estimator),
//! the key of line patterns and markers, and the caption of the stretches rounding decides.

use egui::Ui;
use egui_plot::LineStyle;

use super::state::ErrorSeries;
use crate::app::i18n::{fill, t};
use crate::app::settings::{PaperPage, View};
use crate::app::style;
use crate::app::views::Changes;
use crate::app::views::legend::{self, Entry, Sample};
use crate::estimate::EstimatorKind;

/// The legend of every plot of the view, above them: each estimator (a click hides or
/// shows it; coinciding ones are named together), then (`with_key`) what each line
/// pattern means.
pub(super) fn legend_ui(
    ui: &mut Ui,
    series: &ErrorSeries,
    by_source: bool,
    hidden: &mut Vec<EstimatorKind>,
    with_key: bool,
) {
    let entries: Vec<Entry> = series
        .estimators
        .iter()
        .filter_map(|es| {
            let kind = es.kind?;
            let entry = Entry::estimator(kind);
            Some(match es.same_as {
                Some(other) => Entry {
                    name: fill("{a} = {b} (rings)", &[("a", &entry.name), ("b", &t(style::short(other)))]),
                    ..entry
                },
                None => entry,
            })
        })
        .collect();
    legend::strip(ui, &entries, hidden);
    if with_key {
        key_ui(ui, by_source, hidden);
    }
}

/// What each line pattern and mark means (on a phone, in the "Curves" menu).
pub(super) fn key_ui(ui: &mut Ui, by_source: bool, hidden: &mut Vec<EstimatorKind>) {
    let ink = ui.visuals().text_color();
    let svme = if by_source {
        Entry::key("each source alone (its colour)", style::source_colour(0), Sample::Line(LineStyle::Solid, None))
    } else {
        Entry::key("SVME part", ink, Sample::Line(LineStyle::dashed_loose(), None))
    };
    let key = [
        Entry::key("total", ink, Sample::Line(LineStyle::Solid, None)),
        svme,
        Entry::key("noise part", ink, Sample::Line(LineStyle::dotted_dense(), None)),
        Entry::key("Monte Carlo RMS with its 95 % band", ink, Sample::Marker(egui_plot::MarkerShape::Diamond)),
        Entry::key(
            "the paper's continuous formula (SVME part)",
            style::ink(ui.visuals().dark_mode),
            Sample::Line(LineStyle::Solid, None),
        ),
    ];
    legend::strip(ui, &key, hidden);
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
