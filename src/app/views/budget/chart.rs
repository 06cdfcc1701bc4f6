//! The budget's bar charts: a horizontal bar per source (and the noise) and estimator,
//! sorted largest first, the axis in % of the total error variance. A click on a source's
//! row highlights it.

use egui::{Stroke, Ui};
use egui_plot::{Bar, BarChart, GridMark, Plot};

use super::state::Chart;
use crate::analysis::budget::RowKind;
use crate::app::i18n::{fill, t};
use crate::app::style;

/// Where and how a chart is drawn.
pub(super) struct Frame {
    /// Width, points.
    pub w: f32,
    /// Height, points.
    pub h: f32,
    /// When the chart refits.
    pub fit: style::Fit,
}

/// A row's name as shown: the source's own name, or the noise's in the current language.
pub(crate) fn row_label(name: &str, kind: &RowKind) -> String {
    match kind {
        RowKind::Noise => t("white noise").to_owned(),
        RowKind::Total => t("total").to_owned(),
        RowKind::Source(_) => name.to_owned(),
    }
}

/// The plot's id name (see [`style::plot_id_of`]).
pub(super) fn plot_name(velocity: bool) -> &'static str {
    if velocity { "budget-velocity" } else { "budget-position" }
}

/// Draws one chart (`velocity` or position); returns the source clicked, if any.
pub(super) fn chart_ui(
    ui: &mut Ui,
    chart: &Chart,
    velocity: bool,
    highlight: Option<&str>,
    frame: &Frame,
) -> Option<String> {
    let n = chart.rows.len();
    let labels: Vec<String> = chart.rows.iter().map(|(name, kind)| row_label(name, kind)).collect();
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(4);
    // Rows top first: rank r at y = n − 1 − r.
    let rank_of = move |y: f64| -> Option<usize> {
        let r = y.round();
        (r >= 0.0 && r < n as f64).then(|| n - 1 - r as usize)
    };
    let x_label = if velocity {
        t("share of the velocity error variance (%)")
    } else {
        t("share of the position error variance (%)")
    };
    let plot = Plot::new(plot_name(velocity))
        .width(frame.w)
        .height(frame.h)
        .allow_zoom(false)
        .allow_drag(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .include_x(0.0)
        .include_x(100.0)
        .include_y(-0.5)
        .include_y(n as f64 - 0.5)
        .x_grid_spacer(style::nice_grid(62.0))
        .x_axis_formatter(|m, _| style::tick_label(m))
        .x_axis_label(x_label)
        .show_grid([true, false])
        .y_grid_spacer(move |_| (0..n).map(|i| GridMark { value: i as f64, step_size: 1.0 }).collect())
        .y_axis_min_width((7.0 * longest as f32).clamp(40.0, 240.0))
        .y_axis_formatter(|mark, _| {
            let on_row = (mark.value - mark.value.round()).abs() < 1e-6;
            match rank_of(mark.value) {
                Some(r) if on_row => labels.get(r).cloned().unwrap_or_default(),
                _ => String::new(),
            }
        })
        .label_formatter(|_| None);
    let plot = frame.fit.apply(ui, plot_name(velocity), plot);
    let k = chart.bars.len().max(1) as f64;
    let width = 0.8 / k;
    let ink = style::ink(ui.visuals().dark_mode);
    let shown = plot.show(ui, |pu| {
        for (j, (kind, values)) in chart.bars.iter().enumerate() {
            let offset = ((k - 1.0) / 2.0 - j as f64) * width;
            let colour = style::colour(*kind);
            let bars = values
                .iter()
                .enumerate()
                .map(|(r, &v)| {
                    let lit = chart.rows.get(r).is_some_and(|(name, kind)| {
                        matches!(kind, RowKind::Source(_)) && highlight == Some(name.as_str())
                    });
                    let stroke = if lit { Stroke::new(2.5, ink) } else { Stroke::new(1.0, colour) };
                    let label = labels.get(r).cloned().unwrap_or_default();
                    Bar::new((n - 1 - r) as f64 + offset, v).width(width * 0.92).name(label).fill(colour).stroke(stroke)
                })
                .collect();
            let name = t(style::short(*kind)).to_owned();
            let chart = BarChart::new(name.clone(), bars).horizontal().color(colour).element_formatter(Box::new(
                move |bar, _| {
                    fill(
                        "{row} · {estimator}: {share} %",
                        &[("row", &bar.name), ("estimator", &name), ("share", &format!("{:.1}", bar.value))],
                    )
                },
            ));
            pu.bar_chart(chart);
        }
        pu.pointer_coordinate()
    });
    if !shown.response.clicked() {
        return None;
    }
    let rank = shown.inner.and_then(|p| rank_of(p.y))?;
    match chart.rows.get(rank) {
        Some((name, RowKind::Source(_))) => Some(name.clone()),
        _ => None,
    }
}
