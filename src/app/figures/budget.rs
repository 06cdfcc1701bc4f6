//! The budget's bar charts as figures: a horizontal bar per error source (and the noise)
//! and estimator, largest first, in % of the total error variance.

use super::{Sources, rgb};
use crate::app::i18n::{fill, t};
use crate::app::style;
use crate::app::views::budget::row_label;
use crate::figure::{Figure, Series, Tick};

/// The position (`velocity` false) or velocity chart.
pub(super) fn chart(src: &Sources<'_>, velocity: bool) -> Option<Figure> {
    let state = src.budget;
    let t_s = state.budget.as_ref()?.t_s;
    let chart = if velocity { &state.velocity } else { &state.position };
    let n = chart.rows.len();
    if n == 0 || chart.bars.is_empty() {
        return None;
    }
    let (title, x_label) = if velocity {
        ("Error budget: velocity", t("share of the velocity error variance (%)"))
    } else {
        ("Error budget: position", t("share of the position error variance (%)"))
    };
    let mut fig = Figure::new(t(title), x_label, t("error source"));
    // Rows top first: rank r at y = n − 1 − r; the estimators' bars share a row's height.
    let m = chart.bars.len() as f64;
    let height = 0.8 / m;
    for (j, (kind, shares)) in chart.bars.iter().enumerate() {
        let name = t(style::short(*kind));
        for (r, &share) in shares.iter().enumerate() {
            let centre = (n - 1 - r) as f64;
            let top = centre + 0.4 - height * j as f64;
            let bar = Series::cells(
                name,
                vec![0.0, share.max(0.0)],
                vec![top - height, top],
                vec![rgb(style::colour(*kind))],
            );
            fig.series.push(bar.shown_in_legend());
        }
    }
    fig.y_ticks = Some(
        chart
            .rows
            .iter()
            .enumerate()
            .map(|(r, (name, kind))| Tick {
                value: (n - 1 - r) as f64,
                label: Some(row_label(name, kind)),
                major: true,
            })
            .collect(),
    );
    let at = fill("at t = {t} s", &[("t", &format!("{t_s:.3}"))]);
    fig.title = format!("{}, {at}", fig.title);
    Some(fig.with_bounds([0.0, 100.0, -0.5, n as f64 - 0.5]))
}
