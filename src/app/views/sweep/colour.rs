//! The sweep map's colours: viridis, the colour bar and the contour levels' legend.

use egui::{Color32, Ui};
use egui_plot::{HLine, Heatmap, LineStyle, Plot, PlotPoint};

use super::controls::unit_of;
use super::state::{Contour, Grid, colour_coord};
use crate::analysis::sweep::Metric;
use crate::app::i18n::{fill, t};
use crate::app::style;

/// Viridis, sampled at 9 points (matplotlib's table).
const VIRIDIS: [[u8; 3]; 9] = [
    [68, 1, 84],
    [71, 44, 122],
    [59, 81, 139],
    [44, 113, 142],
    [33, 144, 141],
    [39, 173, 129],
    [92, 200, 99],
    [170, 220, 50],
    [253, 231, 37],
];

/// The colour of a fraction `f` in `[0, 1]` of the colour scale.
pub(crate) fn viridis(f: f64) -> Color32 {
    let f = f.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let i = (f.floor() as usize).min(VIRIDIS.len() - 2);
    let t = f - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * t).round() as u8;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    Color32::from_rgb(mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2]))
}

/// The line styles of the contour levels, in order.
pub(crate) const CONTOUR_STYLES: [LineStyle; 3] =
    [LineStyle::Solid, LineStyle::Dashed { length: 10.0 }, LineStyle::Dotted { spacing: 8.0 }];

/// A contour level's name: the metric's label, the level and its unit.
pub(crate) fn contour_name(metric: Metric, level: f64, unit: &str) -> String {
    format!("{} = {} {unit}", t(metric.label()), style::format_value(level)).trim_end().to_owned()
}

/// The contour levels' legend, outside the map: each level's line style and name (and
/// whether the map reaches it).
pub(super) fn contour_legend_ui(ui: &mut Ui, metric: Metric, unit: &str, contours: &[Contour], dark: bool) {
    if contours.is_empty() {
        return;
    }
    let ink = if dark { Color32::WHITE } else { Color32::BLACK };
    // The metric's name once (wrapped to the bar's width), then each level's pattern and value.
    ui.add(egui::Label::new(egui::RichText::new(fill("{name}:", &[("name", &t(metric.label()))])).small()).wrap());
    for (i, c) in contours.iter().enumerate() {
        ui.horizontal(|ui| {
            style::pattern_sample(ui, CONTOUR_STYLES[i % CONTOUR_STYLES.len()], ink);
            let value = format!("{} {unit}", style::format_value(c.level)).trim_end().to_owned();
            let value = if c.lines.is_empty() { fill("{name} (not reached)", &[("name", &value)]) } else { value };
            ui.add(egui::Label::new(egui::RichText::new(value).small()).wrap());
        });
    }
}

/// The colour bar beside the map: the map's colour range (refit every frame), with the
/// contour levels marked.
pub(super) fn colour_bar(ui: &mut Ui, metric: Metric, grid: &Grid, contours: &[Contour], size: [f32; 2]) {
    let (log, lo, hi) = (grid.log, grid.lo, grid.hi);
    let [w, h] = size;
    const STEPS: usize = 128;
    let values: Vec<f64> = (0..STEPS).map(|i| lo + (hi - lo) * (i as f64 + 0.5) / STEPS as f64).collect();
    let fmt = move |m: egui_plot::GridMark, _: &std::ops::RangeInclusive<f64>| {
        if log { style::format_pow10(m.value) } else { style::format_value(m.value) }
    };
    let title = if log {
        fill("{label} — log scale", &[("label", &t(metric.label()))])
    } else {
        t(metric.label()).to_owned()
    };
    let unit = unit_of(metric);
    // The bar cannot be zoomed: refit it every frame, so it always spans the map's range.
    let mut bar = Plot::new("sweep-colour-bar").reset();
    bar = if log { bar.y_grid_spacer(style::log_grid) } else { bar.y_grid_spacer(style::nice_grid(22.0)) };
    bar.width(w)
        .height(h)
        .show_x(false)
        .show_axes([false, true])
        .show_grid(false)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .default_x_bounds(0.0, 1.0)
        .default_y_bounds(lo, hi)
        .y_axis_formatter(fmt)
        .y_axis_label(title)
        .label_formatter(move |hp| {
            let (_, p) = style::hovered(hp);
            let v = if log { 10f64.powf(p.y) } else { p.y };
            Some(format!("{} {unit}", style::format_value(v)))
        })
        .show(ui, |pu| {
            let map = move |c: f64| viridis((c - lo) / (hi - lo));
            pu.add(
                Heatmap::new(values, 1)
                    .at(PlotPoint::new(0.0, lo))
                    .tile_size(1.0, ((hi - lo) / STEPS as f64) as f32)
                    .show_labels(false)
                    .formatter(Box::new(|_| String::new()))
                    .custom_mapping(Box::new(map)),
            );
            for c in contours {
                let y = colour_coord(c.level, log);
                if y.is_finite() {
                    pu.add(HLine::new("", y).color(Color32::WHITE).width(2.0));
                }
            }
        });
}
