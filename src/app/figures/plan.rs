//! The plan view's plots as figures: the overview in km and the zoom around the cursor in
//! m, both with equal scales on both axes.

use egui::Color32;
use egui_plot::{LineStyle, MarkerShape, PlotPoint};

use super::{Sources, faded, marks, pts, rgb};
use crate::app::i18n::t;
use crate::app::style;
use crate::app::views::plan::{ELLIPSES, Part};
use crate::estimate::EstimatorKind;
use crate::figure::{Figure, Pattern, Series};

/// Ink on white.
const INK: Color32 = Color32::from_gray(20);

/// The overview: radar, true track, plots, the estimated and Monte Carlo tracks, the cursor.
pub(super) fn overview(src: &Sources<'_>) -> Option<Figure> {
    src.plan.plan()?;
    let ser = &src.plan.series;
    let kind = src.settings.radar.estimator;
    let mut fig = Figure::new(t("Radar plan: the tracks in the horizontal plane"), t("east (km)"), t("north (km)"));
    fig.equal_aspect = true;
    fig.series.push(marks(t("radar"), INK, MarkerShape::Diamond, 7.0, &[PlotPoint::new(0.0, 0.0)]).shown_in_legend());
    fig.series.push(Series::line(t("true track"), rgb(INK), 1.5, Pattern::Solid, pts(&ser.truth)));
    fig.series
        .push(marks(t("measured plots"), style::MEASUREMENT, MarkerShape::Circle, 1.5, &ser.plots).shown_in_legend());
    for track in &ser.faded {
        let line =
            Series::line(t("Monte Carlo tracks"), faded(style::colour(kind), 0.25), 1.0, Pattern::Solid, pts(track));
        fig.series.push(line);
    }
    for (k, track) in &ser.tracks {
        fig.series.push(Series::line(t(style::short(*k)), rgb(style::colour(*k)), 2.0, Pattern::Solid, pts(track)));
    }
    fig.series.push(marks(t("cursor (truth)"), INK, MarkerShape::Cross, 6.0, &ser.cursor).shown_in_legend());
    let [x0, x1, y0, y1] = ser.overview_bounds;
    Some(fig.with_bounds([x0, x1, y0, y1]))
}

/// The zoom: the 1σ and 2σ ellipses of each part, the Monte Carlo scatter, the truth.
pub(super) fn zoom(src: &Sources<'_>) -> Option<Figure> {
    src.plan.plan()?;
    let ser = &src.plan.series;
    let kind: EstimatorKind = src.settings.radar.estimator;
    let col = style::colour(kind);
    let title = t("The errors at the cursor: ellipses of the exact covariance and the Monte Carlo estimates");
    let mut fig = Figure::new(title, t("east − centre (m)"), t("north − centre (m)"));
    fig.equal_aspect = true;
    let scatter = marks(t("Monte Carlo estimates"), col.gamma_multiply(0.6), MarkerShape::Circle, 1.8, &ser.scatter);
    fig.series.push(scatter.shown_in_legend());
    for ((name, part, k), points) in ELLIPSES.iter().zip(&ser.ellipses) {
        let (c, ls) = match part {
            Part::Total => (col, LineStyle::Solid),
            Part::Svme => (style::svme_colour(false), LineStyle::dashed_loose()),
            Part::Noise => (style::MEASUREMENT, LineStyle::dotted_loose()),
        };
        let alpha = if *k > 1.0 { if *part == Part::Total { 0.7 } else { 0.6 } } else { 1.0 };
        fig.series.push(Series::line(t(name), faded(c, alpha), 2.0, super::pattern(ls), pts(points)));
    }
    let centre = marks(t("noise-free estimate (centre)"), col, MarkerShape::Circle, 4.0, &[PlotPoint::new(0.0, 0.0)]);
    fig.series.push(centre.shown_in_legend());
    fig.series.push(marks(t("truth"), INK, MarkerShape::Cross, 6.0, &ser.truth_from_centre).shown_in_legend());
    let h = ser.zoom_half;
    Some(fig.with_bounds([-h, h, -h, h]))
}
