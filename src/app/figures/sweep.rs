//! The sweep's map as a figure: the cells in the view's colours, the contour lines, the
//! current scenario's ring, and a key of colour swatches with their values.

use egui::Color32;

use super::{Sources, rgb};
use crate::analysis::sweep::AxisScale;
use crate::app::i18n::{fill, t};
use crate::app::style;
use crate::app::views::sweep::{CONTOUR_STYLES, axis_title, contour_name, unit_of, viridis};
use crate::figure::{Figure, Marker, Pattern, Series};

/// Swatches of the colour key.
const SWATCHES: usize = 5;

/// The map's plot bounds (log₁₀ on a log axis) as values.
pub(super) fn bounds_of(src: &Sources<'_>, b: [f64; 4]) -> [f64; 4] {
    match src.sweep.result() {
        Some(r) => [r.spec.x.value_at(b[0]), r.spec.x.value_at(b[1]), r.spec.y.value_at(b[2]), r.spec.y.value_at(b[3])],
        None => b,
    }
}

/// The map of the last complete sweep.
pub(super) fn map(src: &Sources<'_>) -> Option<Figure> {
    let (r, grid) = (src.sweep.result()?, src.sweep.grid()?);
    let (xa, ya) = (r.spec.x, r.spec.y);
    let metric = r.spec.metric;
    let unit = unit_of(metric);
    let title = fill(
        "{metric} of the {estimator} estimator at the end of tracking",
        &[("metric", &t(metric.label())), ("estimator", &t(style::short(r.spec.estimator)))],
    );
    let mut fig = Figure::new(title, axis_title(&xa, &r.spec.base), axis_title(&ya, &r.spec.base))
        .with_log_axes(xa.scale == AxisScale::Log, ya.scale == AxisScale::Log);
    let edges = |c: &[f64], step: f64, axis: &crate::analysis::sweep::SweepAxis| -> Vec<f64> {
        let first = c.first().copied().unwrap_or(0.0) - step / 2.0;
        (0..=c.len()).map(|i| axis.value_at(first + step * i as f64)).collect()
    };
    let (x_edges, y_edges) = (edges(&grid.cx, grid.cell[0], &xa), edges(&grid.cy, grid.cell[1], &ya));
    let (lo, hi) = (grid.lo, grid.hi);
    let colour = |c: f64| if c.is_finite() { viridis((c - lo) / (hi - lo)) } else { Color32::from_gray(110) };
    let colours = grid.coords.iter().map(|&c| rgb(colour(c))).collect();
    fig.series.push(Series::cells(t(metric.label()), x_edges, y_edges, colours));
    for (i, c) in src.sweep.contours().iter().enumerate() {
        let name = contour_name(metric, c.level, unit);
        let pattern = super::pattern(CONTOUR_STYLES[i % CONTOUR_STYLES.len()]);
        for line in &c.lines {
            let points: Vec<[f64; 2]> = line.iter().map(|p| [xa.value_at(p[0]), ya.value_at(p[1])]).collect();
            // A white halo under a dark line: readable on every colour of the map.
            fig.series.push(Series::line(&name, [0xff; 3], 4.5, Pattern::Solid, points.clone()).hidden_from_legend());
            fig.series.push(Series::line(&name, [0x11; 3], 2.0, pattern, points));
        }
    }
    let sc = &src.settings.scenario;
    let here = [xa.param.get(sc), ya.param.get(sc)];
    if here.iter().all(|v| v.is_finite()) {
        fig.series.push(Series::markers(
            t("current scenario"),
            [0xff, 0x30, 0x30],
            Marker::Circle,
            8.0,
            false,
            vec![here],
        ));
    }
    for i in 0..SWATCHES {
        let f = i as f64 / (SWATCHES - 1) as f64;
        let c = lo + f * (hi - lo);
        let value = if grid.log { 10f64.powf(c) } else { c };
        let name = format!("{} {unit}", style::format_value(value)).trim_end().to_owned();
        let swatch = Series::cells(name, Vec::new(), Vec::new(), vec![rgb(viridis(f))]);
        fig.series.push(swatch.shown_in_legend());
    }
    Some(fig)
}
