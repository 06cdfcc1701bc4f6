//! The tracks view's plots as figures: the highlighted run's truth, measurements, truth +
//! SVME and estimates up to the cursor; and its position errors with the exact bands.

use egui::Color32;

use super::{Sources, faded, marks, pts, rgb, v_line};
use crate::app::i18n::{fill, t};
use crate::app::style;
use crate::app::views::tracks::cursor_sample;
use crate::estimate::EstimatorKind;
use crate::figure::{Figure, Pattern, Series};

/// The truth's ink on white.
const INK: Color32 = Color32::from_gray(20);

/// Where the cursor is: its sample and time.
fn cursor(src: &Sources<'_>) -> (usize, f64) {
    let k = cursor_sample(src.results, src.settings.cursor_s);
    (k, src.results.scenario.t_s(k))
}

/// Truth, measurements, truth + SVME, the estimates up to the cursor, faded Monte Carlo runs.
pub(super) fn tracks(src: &Sources<'_>) -> Option<Figure> {
    let (res, ser, hidden) = (src.results, &src.tracks.series, &src.settings.hidden);
    if ser.truth.is_empty() {
        return None;
    }
    let (k, t_k) = cursor(src);
    let title = fill("The highlighted run, with the estimates up to t = {t} s", &[("t", &format!("{t_k:.3}"))]);
    let mut fig = Figure::new(title, t("time t (s)"), t("coordinate U (u)"));
    for (kind, line) in ser.faded.iter().filter(|(k, _)| !hidden.contains(k)) {
        let s = Series::line(
            t("other Monte Carlo runs"),
            faded(style::colour(*kind), 0.25),
            1.0,
            Pattern::Solid,
            pts(line),
        );
        fig.series.push(s);
    }
    let grey = rgb(style::MEASUREMENT);
    let z =
        Series::markers(t("measurements z"), grey, crate::figure::Marker::Circle, 1.2, true, pts(&ser.measurements));
    fig.series.push(z);
    fig.series.push(Series::line(t("truth U(t)"), rgb(INK), 1.5, Pattern::Solid, pts(&ser.truth)));
    let svme = rgb(style::svme_colour(false));
    fig.series.push(Series::line(t("truth + SVME"), svme, 2.0, Pattern::Dashed, pts(&ser.biased)));
    for (est, e) in res.estimates.iter().zip(&ser.estimates).filter(|(est, _)| !hidden.contains(&est.kind)) {
        let Some([u, v]) = est.at_sample(k) else { continue };
        let (kind, col) = (est.kind, style::colour(est.kind));
        let name = t(style::short(kind));
        if kind == EstimatorKind::FixedSample {
            fig.series.push(Series::line(name, rgb(col), 2.5, Pattern::Solid, vec![[0.0, u - v * t_k], [t_k, u]]));
            fig.series.push(marks(name, col, style::marker(kind), 4.0, &[egui_plot::PlotPoint::new(t_k, u)]));
        } else {
            let upto = e.samples.partition_point(|&j| j <= k);
            let mut line = pts(&e.positions[..upto]);
            if e.samples.get(upto.wrapping_sub(1)) != Some(&k) {
                line.push([t_k, u]);
            }
            fig.series.push(Series::line(name, rgb(col), 2.0, Pattern::Solid, line));
            let upto = e.position_markers.partition_point(|p| p.x <= t_k);
            fig.series.push(marks(name, col, style::marker(kind), 4.0, &e.position_markers[..upto]));
        }
    }
    let line = v_line(&fig, t("time cursor"), t_k, faded(INK, 0.5));
    fig.series.push(line.hidden_from_legend());
    Some(fig)
}

/// The highlighted run's position errors with the exact ±1σ, ±2σ bands.
pub(super) fn errors(src: &Sources<'_>) -> Option<Figure> {
    let (ser, hidden) = (&src.tracks.series, &src.settings.hidden);
    if ser.svme.is_empty() {
        return None;
    }
    let (_, t_k) = cursor(src);
    let title =
        t("Position error of this run (estimate − truth), with ±1σ and ±2σ bands of the exact total covariance");
    let mut fig = Figure::new(title, t("time t (s)"), t("position error (u)"));
    let svme = rgb(style::svme_colour(false));
    fig.series.push(Series::line(t("SVME ΔU(t)"), svme, 1.5, Pattern::Dashed, pts(&ser.svme)));
    for e in &ser.estimates {
        let Some(kind) = e.kind.filter(|k| !hidden.contains(k)) else { continue };
        let (col, name) = (style::colour(kind), t(style::short(kind)));
        fig.series.push(Series::line(name, rgb(col), 1.5, Pattern::Solid, pts(&e.errors)));
        fig.series.push(marks(name, col, style::marker(kind), 4.0, &e.error_markers));
        for (sd, alpha) in [(&e.sd2, 0.06), (&e.sd1, 0.12)] {
            let lower: Vec<[f64; 2]> = e.band_t.iter().zip(&sd[0]).map(|(&t, &y)| [t, y]).collect();
            fig.series.push(Series::band(name, rgb(col), alpha, lower, sd[1].clone()).hidden_from_legend());
        }
    }
    let key =
        Series::band(t("±1σ, ±2σ of the exact total covariance"), rgb(style::MEASUREMENT), 0.3, Vec::new(), Vec::new());
    fig.series.push(key);
    let line = v_line(&fig, t("time cursor"), t_k, faded(INK, 0.5));
    fig.series.push(line.hidden_from_legend());
    Some(fig)
}
