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

/// Below this fraction of the total RMS a part is rounding, not a number to read: its
/// variance is under 1e-14 of the total's, where the covariances' sums cancel.
const ROUNDING_RMS: f64 = 1e-7;

/// A value in short form, "≈ 0" where it is rounding beside `total`, or a dash where it
/// does not exist.
fn value_text(v: f64, total: f64) -> String {
    if !v.is_finite() {
        "—".to_owned()
    } else if v != 0.0 && v.abs() < ROUNDING_RMS * total.abs() {
        "≈ 0".to_owned()
    } else {
        style::format_value(v)
    }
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
    let total = state.rows_of(kind).find(|r| r.kind == RowKind::Total);
    let (pos_total, vel_total) = total.map_or((0.0, 0.0), |r| (r.pos_rms, r.vel_rms));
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
                value_text(row.pos_rms, pos_total),
                share_text(row.pos_share),
                value_text(row.vel_rms, vel_total),
                share_text(row.vel_share),
                value_text(row.pos_rms_without, pos_total),
                value_text(row.vel_rms_without, vel_total),
            ] {
                if text == "≈ 0" {
                    ui.label(text).on_hover_text(t("Rounding: below 1e-7 of the total RMS"));
                } else {
                    ui.label(text);
                }
            }
            ui.end_row();
        }
    });
    clicked
}
