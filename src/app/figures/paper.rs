//! The Paper view's Fig. 3 as a figure: the discrete curves at the actual samples and the
//! paper's continuous formulas (corrected) over them.

use egui::Color32;

use super::{Sources, pts, rgb};
use crate::app::i18n::{fill, t};
use crate::app::style;
use crate::app::views::paper::CURVE_NAMES;
use crate::estimate::EstimatorKind;
use crate::figure::{Figure, Pattern, Series};

/// Fig. 3 at the side panel's `Tn` and rate.
pub(super) fn fig3(src: &Sources<'_>) -> Option<Figure> {
    let fig3 = src.paper.fig3();
    let s = fig3.scenario.as_ref()?;
    let title = fill(
        "Fig. 3: sine SVME, fixed sample, per unit ΔUmax (Tn = {tn} s, {rate} Hz)",
        &[("tn", &style::format_value(s.tn_s)), ("rate", &style::format_value(s.rate_hz))],
    );
    let mut fig = Figure::new(title, t("t / Tn"), t("per unit ΔUmax"));
    let colours =
        [style::colour(EstimatorKind::FixedSample), style::colour(EstimatorKind::Recursive), style::svme_colour(false)];
    for ((name, col), (discrete, continuous)) in
        CURVE_NAMES.iter().zip(colours).zip(fig3.discrete.iter().zip(&fig3.continuous))
    {
        fig.series.push(Series::line(t(name), rgb(col), 2.5, Pattern::Solid, pts(discrete)));
        let paper = t("paper's formulas (continuous, corrected)");
        fig.series.push(Series::line(paper, rgb(Color32::from_gray(20)), 1.2, Pattern::Dashed, pts(continuous)));
    }
    Some(fig)
}
