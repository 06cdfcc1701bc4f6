//! Draws the sweep view: its controls, a status line, the map with contours and the
//! current scenario marked, the colour bar and the contour legend.

use egui::{Color32, Ui};
use egui_plot::{Heatmap, Line, MarkerShape, Plot, PlotPoint, PlotPoints, Points};

use super::colour::{CONTOUR_STYLES, colour_bar, contour_legend_ui, contour_name, viridis};
use super::controls::{controls_ui, sweep_error_text, unit_of};
use super::state::{Grid, SweepState};
use crate::analysis::sweep::{AxisScale, SweepAxis, SweepParam, SweepResult};
use crate::app::i18n::{fill, t};
use crate::app::messages::{Arg, Message};
use crate::app::settings::PlotKey;
use crate::app::style;
use crate::app::views::{Action, Changes, ViewCtx};

/// Draws the view; a click on a grid point asks to load that scenario.
pub fn ui(ui: &mut Ui, cx: &ViewCtx<'_>, state: &SweepState, out: &mut Changes) {
    if cx.layout.single && !cx.embed() {
        egui::CollapsingHeader::new(t("Sweep settings")).default_open(false).show(ui, |ui| {
            controls_ui(ui, &mut out.settings.sweep, &cx.settings.scenario);
        });
        status_ui(ui, state, out);
    } else if !cx.embed() {
        controls_ui(ui, &mut out.settings.sweep, &cx.settings.scenario);
        status_ui(ui, state, out);
    }
    ui.weak(t("Each grid point is the exact end-of-tracking value (no Monte Carlo). Click a grid point to load that scenario; the ring marks the current one."));
    let (Some(result), Some(grid)) = (state.result(), state.grid()) else {
        ui.label(t("No sweep yet."));
        return;
    };
    let fit = style::Fit::of(state.results_received(), cx.reset);
    let bar_w = 130.0;
    let avail = ui.available_size();
    let size = [(avail.x - bar_w - 12.0).max(200.0), (avail.y - 8.0).max(200.0)];
    ui.horizontal(|ui| {
        if let Some((ix, iy)) = map_plot(ui, cx, result, state, fit, size) {
            let s = result.spec.scenario_at(result.xs[ix], result.ys[iy]);
            let (x, y) = (result.spec.x.param, result.spec.y.param);
            let m = Message::new(
                "Loaded from the sweep: {x} = {x_value}, {y} = {y_value}",
                vec![
                    ("x", Arg::Key(x.label())),
                    ("x_value", Arg::Plain(style::format_value(x.get(&s)))),
                    ("y", Arg::Key(y.label())),
                    ("y_value", Arg::Plain(style::format_value(y.get(&s)))),
                ],
            )
            .about(&s);
            out.push(Action::UseScenario(Box::new(s), m));
        }
        ui.vertical(|ui| {
            ui.set_max_width(bar_w);
            let contours = state.contours();
            let legend_h = if contours.is_empty() { 0.0 } else { 22.0 * (contours.len() + 2) as f32 };
            let metric = result.spec.metric;
            colour_bar(ui, metric, grid, contours, [bar_w, size[1] - legend_h]);
            contour_legend_ui(ui, metric, unit_of(metric), contours, ui.visuals().dark_mode);
        });
    });
}

/// Progress and Cancel while computing; what the map shown is of; why cells are blank.
fn status_ui(ui: &mut Ui, state: &SweepState, out: &mut Changes) {
    ui.horizontal_wrapped(|ui| {
        if let Some((nx, ny)) = state.preview_of() {
            let r = state.result().map_or((0, 0), |r| (r.xs.len(), r.ys.len()));
            ui.colored_label(
                ui.visuals().warn_fg_color,
                fill(
                    "Preview: {cx} × {cy} grid points while you drag; the full {nx} × {ny} follows when you let go",
                    &[("cx", &r.0), ("cy", &r.1), ("nx", &nx), ("ny", &ny)],
                ),
            );
        }
        if state.is_preview_running() {
            // A preview takes a fraction of a second: no progress bar flickering.
        } else if state.is_running() {
            let (done, total) = state.progress();
            ui.label(t("Computing:"));
            ui.add(egui::ProgressBar::new(done as f32 / total.max(1) as f32).desired_width(200.0).show_percentage());
            ui.label(fill("{done} / {total} grid points", &[("done", &done), ("total", &total)]));
            if ui.button(t("Cancel")).clicked() {
                out.push(Action::CancelSweep);
            }
            if state.result().is_some() {
                ui.colored_label(ui.visuals().warn_fg_color, t("updating…: the map shown is of the previous sweep"));
            }
        } else if state.cancelled && state.result().is_some() {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                t("Sweep cancelled: the map shown is of the previous sweep settings"),
            );
        } else if let Some(r) = state.result() {
            let ms = format!("{:.0}", state.compute_ms);
            ui.label(fill(
                "{nx} × {ny} grid points in {ms} ms",
                &[("nx", &r.xs.len()), ("ny", &r.ys.len()), ("ms", &ms)],
            ));
        }
        if let Some(e) = &state.error {
            let text = fill("⚠ Not computed: {error}", &[("error", &sweep_error_text(e))]);
            ui.colored_label(ui.visuals().error_fg_color, text);
        }
        if let Some(e) = &state.notice {
            let text = fill("⚠ blank grid points: {reason}", &[("reason", &sweep_error_text(e))]);
            ui.colored_label(ui.visuals().warn_fg_color, text);
        }
    });
}

/// An axis title, saying when it is logarithmic, and which source a `Tn` or `σ_am` axis
/// moves when the scenario has several (the first: the scenario's own fields).
pub(crate) fn axis_title(a: &SweepAxis, s: &crate::model::Scenario) -> String {
    let label = t(a.param.label()).to_owned();
    let label = match a.param {
        SweepParam::Tn | SweepParam::SigmaAm if s.n_sources() > 1 => {
            fill("{label} of source 1 “{name}”", &[("label", &label), ("name", &s.first_source().name)])
        }
        _ => label,
    };
    if a.scale == AxisScale::Log { fill("{label} — log scale", &[("label", &label)]) } else { label }
}

/// The map: heatmap, contour lines, the current scenario's ring; returns the grid point
/// clicked.
fn map_plot(
    ui: &mut Ui,
    cx: &ViewCtx<'_>,
    r: &SweepResult,
    state: &SweepState,
    fit: style::Fit,
    size: [f32; 2],
) -> Option<(usize, usize)> {
    let grid = state.grid()?;
    let (x_axis, y_axis) = (r.spec.x, r.spec.y);
    let metric = r.spec.metric;
    let unit = unit_of(metric);
    let hover = |h: &egui_plot::HoverPosition<'_>| {
        let (name, p) = style::hovered(h);
        let (ix, iy) = grid.cell_at(p.x, p.y)?;
        let head = if name.is_empty() { String::new() } else { format!("{name}\n") };
        Some(format!(
            "{head}{} = {}\n{} = {}\n{} = {} {unit}",
            t(x_axis.param.label()),
            style::format_value(r.xs[ix]),
            t(y_axis.param.label()),
            style::format_value(r.ys[iy]),
            t(metric.name()),
            style::format_value(r.get(ix, iy)),
        ))
    };
    let plot = Plot::new("sweep-map")
        .width(size[0])
        .height(size[1])
        .x_axis_label(axis_title(&x_axis, &r.spec.base))
        .y_axis_label(axis_title(&y_axis, &r.spec.base))
        .x_axis_formatter(axis_format(x_axis))
        .y_axis_formatter(axis_format(y_axis))
        .label_formatter(hover)
        .allow_double_click_reset(true);
    let plot = match x_axis.scale {
        AxisScale::Log => plot.x_grid_spacer(style::log_grid),
        AxisScale::Linear => plot.x_grid_spacer(style::nice_grid(62.0)),
    };
    let plot = match y_axis.scale {
        AxisScale::Log => plot.y_grid_spacer(style::log_grid),
        AxisScale::Linear => plot.y_grid_spacer(style::nice_grid(22.0)),
    };
    let sc = &cx.settings.scenario;
    let marker = [x_axis.coord(x_axis.param.get(sc)), y_axis.coord(y_axis.param.get(sc))];
    let resp = fit.apply(ui, "sweep-map", plot).show(ui, |pu| {
        pu.add(heatmap(grid));
        for (i, c) in state.contours().iter().enumerate() {
            let name = contour_name(metric, c.level, unit);
            for line in &c.lines {
                pu.add(
                    Line::new(name.clone(), PlotPoints::from(line.clone()))
                        .color(Color32::WHITE)
                        .width(2.5)
                        .style(CONTOUR_STYLES[i % CONTOUR_STYLES.len()]),
                );
            }
        }
        if marker.iter().all(|v| v.is_finite()) {
            pu.add(
                Points::new(t("current scenario"), vec![marker])
                    .shape(MarkerShape::Circle)
                    .filled(false)
                    .radius(8.0)
                    .color(Color32::from_rgb(0xff, 0x30, 0x30)),
            );
        }
        pu.pointer_coordinate()
    });
    style::remember_bounds(ui, PlotKey::Sweep, &resp);
    if resp.response.clicked() { resp.inner.and_then(|p| grid.cell_at(p.x, p.y)) } else { None }
}

/// The map's cells coloured by viridis over the grid's colour range (grey where undefined).
fn heatmap(grid: &Grid) -> Heatmap {
    let (lo, hi) = (grid.lo, grid.hi);
    let map = move |c: f64| if c.is_finite() { viridis((c - lo) / (hi - lo)) } else { Color32::from_gray(110) };
    let (x0, y0) = (grid.cx.first().copied().unwrap_or(0.0), grid.cy.first().copied().unwrap_or(0.0));
    let [dx, dy] = grid.cell;
    Heatmap::new(grid.coords.clone(), grid.cx.len())
        .at(PlotPoint::new(x0 - dx / 2.0, y0 - dy / 2.0))
        .tile_size(dx as f32, dy as f32)
        .show_labels(false)
        .formatter(Box::new(|_| String::new()))
        .custom_mapping(Box::new(map))
}

/// Tick labels of an axis: powers of ten on a log axis.
fn axis_format(a: SweepAxis) -> impl Fn(egui_plot::GridMark, &std::ops::RangeInclusive<f64>) -> String {
    move |m, _| match a.scale {
        AxisScale::Log => style::format_pow10(m.value),
        AxisScale::Linear => style::format_value(m.value),
    }
}
