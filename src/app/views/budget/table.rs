//! The budget's table: per estimator, a row per source, the noise and the total, with the
//! RMS errors, the shares of the variance and the total without each part. A click on a
//! source's name highlights it.

use egui::Ui;

use super::chart::row_label;
use super::state::BudgetState;
use crate::analysis::budget::RowKind;
use crate::app::i18n::t;
use crate::app::style;
use crate::estimate::EstimatorKind;

/// The columns' headings, in English (drawn through `t`).
const HEADINGS: [&str; 7] = [
    "Source",
    "Position RMS (u)",
    "Position share",
    "Velocity RMS (u/s)",
    "Velocity share",
    "Total without it: position (u)",
    "Total without it: velocity (u/s)",
];

/// A value in short form, or a dash where it does not exist.
fn value_text(v: f64) -> String {
    if v.is_finite() { style::format_value(v) } else { "—".to_owned() }
}

/// A share in %, or a dash where it does not exist (a zero total).
fn share_text(v: f64) -> String {
    if v.is_finite() { format!("{:.1} %", 100.0 * v) } else { "—".to_owned() }
}

/// Draws the table of `kind`; returns the source clicked, if any.
pub(super) fn table_ui(
    ui: &mut Ui,
    state: &BudgetState,
    kind: EstimatorKind,
    highlight: Option<&str>,
) -> Option<String> {
    let mut clicked = None;
    egui::Grid::new(("budget-table", kind.name())).striped(true).num_columns(HEADINGS.len()).show(ui, |ui| {
        for h in HEADINGS {
            ui.strong(t(h));
        }
        ui.end_row();
        for row in state.rows_of(kind) {
            match row.kind {
                RowKind::Source(_) => {
                    let lit = highlight == Some(row.name.as_str());
                    let r = ui
                        .selectable_label(lit, &row.name)
                        .on_hover_text(t("Click to highlight this source's curves in the Error components view"));
                    if r.clicked() {
                        clicked = Some(row.name.clone());
                    }
                }
                RowKind::Noise => {
                    ui.label(row_label(&row.name, &row.kind));
                }
                RowKind::Total => {
                    ui.strong(row_label(&row.name, &row.kind));
                }
            }
            for text in [
                value_text(row.pos_rms),
                share_text(row.pos_share),
                value_text(row.vel_rms),
                share_text(row.vel_share),
                value_text(row.pos_rms_without),
                value_text(row.vel_rms_without),
            ] {
                ui.label(text);
            }
            ui.end_row();
        }
    });
    clicked
}
