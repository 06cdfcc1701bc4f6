//! Draws the budget view: its choices, the two sorted bar charts (position, velocity) and
//! the table of each estimator (scrolling both ways: a wide table is never cut off). A click on a source (a bar's row or the table) highlights
//! it here and in the error view's "by source" mode.

use egui::Ui;

use super::chart::{Frame, chart_ui};
use super::state::{BudgetState, cursor_time};
use super::table::table_ui;
use crate::app::i18n::{fill, scenario_error, t};
use crate::app::layout::{self, Mode};
use crate::app::settings::{PlotKey, Settings, View};
use crate::app::style;
use crate::app::views::{Changes, ViewCtx, plot_selector};
use crate::estimate::EstimatorKind;

/// Draws the view.
pub fn ui(ui: &mut Ui, cx: &ViewCtx<'_>, state: &BudgetState, out: &mut Changes) {
    if !cx.embed() {
        choices_ui(ui, cx, &mut out.settings);
    }
    if let Some(e) = &state.error {
        ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {}", scenario_error(e)));
        return;
    }
    if state.is_updating() {
        ui.weak(if state.budget.is_some() {
            t("Updating…: the budget shown is of before the last change")
        } else {
            t("Computing the budget…")
        });
    }
    let Some(budget) = &state.budget else { return };
    if state.position.bars.is_empty() {
        ui.weak(t("Choose at least one estimator for the budget."));
        return;
    }
    ui.label(fill(
        "At t = {t} s: each part's share of the estimate's error variance. Independent sources add in variance, so the shares add up to 100 %.",
        &[("t", &style::format_value(budget.t_s))],
    ));
    let highlight = cx.settings.budget.highlight.as_deref();
    let fit = style::Fit::of(state.generation(), cx.reset);
    let mut clicked = None;
    if cx.layout.single {
        let shown = plot_selector(ui, cx, out);
        let velocity = shown == PlotKey::BudgetVelocity;
        let avail = ui.available_size();
        // A phone keeps room for the table under the chart; a projector and an embed show the chart.
        let h = match cx.layout.mode {
            Mode::Embed => avail.y - 30.0,
            Mode::Presentation => avail.y - 50.0,
            Mode::Normal => avail.y * 0.6,
        };
        let frame = Frame { w: avail.x, h: h.max(160.0), fit };
        let chart = if velocity { &state.velocity } else { &state.position };
        clicked = chart_ui(ui, chart, velocity, highlight, &frame);
        if !cx.embed() {
            egui::ScrollArea::both().auto_shrink([false, false]).show(ui, |ui| {
                tables_ui(ui, state, cx.settings, &mut clicked);
            });
        }
    } else {
        let avail = ui.available_size();
        let two = layout::columns(avail.x) == 2;
        let rows = state.position.rows.len() as f32;
        let bars = state.position.bars.len() as f32;
        let h = (rows * (12.0 * bars + 14.0) + 70.0).clamp(180.0, (avail.y * 0.55).max(180.0));
        let w = if two { avail.x / 2.0 - 8.0 } else { avail.x - 4.0 };
        let frame = Frame { w, h, fit };
        egui::ScrollArea::both().auto_shrink([false, false]).show(ui, |ui| {
            let mut charts = |ui: &mut Ui| {
                for (velocity, chart) in [(false, &state.position), (true, &state.velocity)] {
                    ui.vertical(|ui| {
                        ui.strong(t(if velocity { "Velocity error variance" } else { "Position error variance" }));
                        clicked = chart_ui(ui, chart, velocity, highlight, &frame).or(clicked.take());
                    });
                }
            };
            if two {
                ui.horizontal(|ui| charts(ui))
            } else {
                ui.vertical(|ui| charts(ui))
            };
            tables_ui(ui, state, cx.settings, &mut clicked);
        });
    }
    if let Some(name) = clicked {
        out.settings.budget.toggle_highlight(&name);
        out.settings.by_source = true;
    }
}

/// The estimators, the time, and the highlighted source with the way to its curves.
fn choices_ui(ui: &mut Ui, cx: &ViewCtx<'_>, st: &mut Settings) {
    ui.horizontal_wrapped(|ui| {
        ui.label(t("Estimators:"));
        for kind in EstimatorKind::ALL {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
            ui.painter().rect_filled(rect, 2.0, style::colour(kind));
            let mut on = st.budget.estimators.contains(kind);
            if ui.checkbox(&mut on, t(style::short(kind))).changed() {
                st.budget.estimators.set(kind, on);
            }
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(t("At:"));
        ui.radio_value(&mut st.budget.at_cursor, false, t("the end of tracking"));
        let t_cursor = cursor_time(&cx.results.scenario, cx.settings.cursor_s);
        ui.radio_value(
            &mut st.budget.at_cursor,
            true,
            fill("the tracks view's cursor (t = {t} s)", &[("t", &style::format_value(t_cursor))]),
        );
        if let Some(name) = st.budget.highlight.clone() {
            ui.separator();
            ui.label(fill("Highlighted: {name}", &[("name", &name)]));
            if ui.button(t("Show its curves (Error components, by source)")).clicked() {
                st.view = View::Errors;
                st.by_source = true;
            }
            if ui.small_button(t("Clear")).clicked() {
                st.budget.highlight = None;
            }
        }
    });
}

/// A table per estimator, under its name.
fn tables_ui(ui: &mut Ui, state: &BudgetState, settings: &Settings, clicked: &mut Option<String>) {
    let highlight = settings.budget.highlight.as_deref();
    for kind in settings.budget.estimators.iter() {
        ui.add_space(6.0);
        ui.colored_label(style::colour(kind), egui::RichText::new(t(kind.label())).strong());
        if let Some(name) = table_ui(ui, state, kind, highlight) {
            *clicked = Some(name);
        }
    }
}
