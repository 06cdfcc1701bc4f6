//! Draws the error view's "by source" mode: a line per error source in its colour (the
//! highlighted one bolder), the noise dotted and the total solid in the estimator's colour,
//! and the legend strip of the sources.

use egui::Ui;
use egui_plot::{Line, LineStyle, PlotPoints, PlotUi, Points};

use super::by_source::SourceSeries;
use super::state::{EstimatorSeries, Quantity};
use crate::app::i18n::{fill, t};
use crate::app::settings::Settings;
use crate::app::style;
use crate::app::views::legend::{self, Entry, Sample};
use crate::estimate::EstimatorKind;

/// One estimator's lines of one quantity in "by source" mode.
pub(super) fn source_lines<'a>(
    pu: &mut PlotUi<'a>,
    es: &'a EstimatorSeries,
    by_source: &'a [SourceSeries],
    q: Quantity,
    st: &Settings,
) {
    let Some(kind) = es.kind else { return };
    let col = style::colour(kind);
    let name = t(style::short(kind));
    let highlight = st.budget.highlight.as_deref();
    if st.show_svme {
        let Some(series) = by_source.iter().find(|s| s.kind == Some(kind)) else { return };
        for (j, src) in series.sources.iter().enumerate() {
            let lit = highlight == Some(src.name.as_str());
            let colour = style::source_colour(j);
            let (width, colour) = match highlight {
                Some(_) if lit => (4.0, colour),
                Some(_) => (1.2, colour.gamma_multiply(0.55)),
                None => (1.8, colour),
            };
            let label = fill("{source} · {estimator}", &[("source", &src.name), ("estimator", &name)]);
            pu.line(Line::new(label, PlotPoints::Borrowed(src.of(q))).color(colour).width(width));
        }
    }
    let c = es.of(q);
    if st.show_noise {
        let noise = fill("noise · {estimator}", &[("estimator", &name)]);
        pu.line(
            Line::new(noise, PlotPoints::Borrowed(&c.noise)).color(col).width(1.5).style(LineStyle::dotted_dense()),
        );
    }
    if st.show_total {
        let total = fill("total · {estimator}", &[("estimator", &name)]);
        pu.line(Line::new(total.clone(), PlotPoints::Borrowed(&c.total)).color(col).width(2.0));
        let marks = PlotPoints::Borrowed(&c.markers);
        pu.add(Points::new(total, marks).color(col).shape(style::marker(kind)).filled(true).radius(4.0));
    }
}

/// The legend strip of the sources (the highlighted one marked), above the plots.
pub(super) fn sources_legend_ui(ui: &mut Ui, by_source: &[SourceSeries], highlight: Option<&str>) {
    let Some(first) = by_source.first() else { return };
    let entries: Vec<Entry> = first
        .sources
        .iter()
        .enumerate()
        .map(|(j, src)| {
            let lit = highlight == Some(src.name.as_str());
            Entry {
                name: if lit { format!("★ {}", src.name) } else { src.name.clone() },
                colour: style::source_colour(j),
                sample: Sample::Line(LineStyle::Solid, None),
                toggles: None,
            }
        })
        .collect();
    ui.label(t("Error sources, each alone (click one in the Budget view to highlight it):"));
    let mut none: Vec<EstimatorKind> = Vec::new();
    legend::strip(ui, &entries, &mut none);
}
