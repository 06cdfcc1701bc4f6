//! Draws the tracks view: the cursor controls and readout, the tracks plot and the error
//! plot of the highlighted run (one function each).

use egui::{Id, Ui};
use egui_plot::{FilledArea, Line, LineStyle, Plot, PlotPoints, PlotUi, Points, VLine};

use super::state::{EstimateSeries, TrackSeries, TracksState, cursor_sample};
use crate::app::highlight::{self, Target};
use crate::app::i18n::{fill, t};
use crate::app::results::Results;
use crate::app::settings::PlotKey;
use crate::app::style;
use crate::app::views::legend::{self, Entry, Sample};
use crate::app::views::{Action, Changes, ViewCtx, plot_selector};
use crate::estimate::EstimatorKind;

/// Draws the view (the app moves a playing cursor in its update step, before drawing).
pub fn ui(ui: &mut Ui, cx: &ViewCtx<'_>, state: &TracksState, out: &mut Changes) {
    let res = cx.results;
    let t_end = res.track.t_s.last().copied().unwrap_or(0.0);
    if !cx.embed() {
        cursor_ui(ui, state.playing, t_end, out);
    }
    // The cursor itself is kept as set; the readout is of the sample at or before it.
    let k = cursor_sample(res, cx.settings.cursor_s);
    // Too low for both plots (a zoomed or small window): one at a time.
    let single = cx.layout.single || ui.available_height() < 420.0;
    if single && !cx.embed() {
        // The plot gets the room; the values are one click away.
        egui::CollapsingHeader::new(t("Values at the cursor"))
            .default_open(false)
            .show(ui, |ui| readout_ui(ui, res, k, true));
    } else if !cx.embed() && ui.available_height() < 760.0 {
        // Not enough height for the table and both plots: the table folds, open on a click.
        egui::CollapsingHeader::new(t("Values at the cursor"))
            .default_open(false)
            .show(ui, |ui| readout_ui(ui, res, k, false));
    } else if !cx.embed() {
        readout_ui(ui, res, k, false);
    }
    legend_ui(ui, cx, out);
    let at = AtCursor {
        res,
        hidden: &cx.settings.hidden,
        ser: &state.series,
        k,
        t_k: res.scenario.t_s(k),
        fit: style::Fit::of(state.generation(), cx.reset),
        link: Id::unique("track-time-axis"),
    };
    if single {
        let shown = plot_selector(ui, cx, out);
        let h = (ui.available_height() - 8.0).max(120.0);
        if shown == PlotKey::TrackErrors {
            let rect = errors_plot(ui, &at, Some(h));
            highlight::outline(ui, cx.highlight, Target::TrackErrors, rect);
        } else {
            tracks_plot(ui, &at, h);
        }
        return;
    }
    let h_top = (ui.available_height() * 0.55).max(150.0);
    tracks_plot(ui, &at, h_top);
    error_caption_ui(ui);
    let rect = errors_plot(ui, &at, None);
    highlight::outline(ui, cx.highlight, Target::TrackErrors, rect);
}

/// The title of the error plot and how to read it.
fn error_caption_ui(ui: &mut Ui) {
    ui.label(
        egui::RichText::new(t(
            "Position error of this run (estimate − truth), with ±1σ and ±2σ bands of the exact total covariance",
        ))
        .strong(),
    );
    ui.weak(t("The fixed-sample line is fitted over [0, t cursor]; the recursive estimates are drawn up to the cursor. Click an estimator above the plots to hide it."));
}

/// What both plots draw: the results and series, the cursor's sample `k` at `t_k` s, how
/// the plots fit, and the time axis they share.
struct AtCursor<'a> {
    res: &'a Results,
    hidden: &'a [EstimatorKind],
    ser: &'a TrackSeries,
    k: usize,
    t_k: f64,
    fit: style::Fit,
    link: Id,
}

/// Play / Pause and the time cursor.
fn cursor_ui(ui: &mut Ui, playing: bool, t_end: f64, out: &mut Changes) {
    ui.horizontal_wrapped(|ui| {
        let label = if playing { t("■ Pause") } else { t("▶ Play") };
        if ui
            .button(label)
            .on_hover_text(t("Watch the filters track, sample by sample (whole track in 12 s)"))
            .clicked()
        {
            if !playing && out.settings.cursor_s >= t_end {
                out.settings.cursor_s = 0.0;
            }
            out.push(Action::TogglePlayback);
        }
        ui.add(egui::Slider::new(&mut out.settings.cursor_s, 0.0..=t_end.max(1e-9)).text(t("Time cursor (s)")))
            .on_hover_text(t("Drag to move through the track"));
    });
}

/// Truth, measurements, truth + SVME, the estimates up to the cursor.
fn tracks_plot(ui: &mut Ui, at: &AtCursor<'_>, h: f32) {
    let AtCursor { res, hidden, ser, k, t_k, fit, link } = *at;
    let plot = style::linear_grids(Plot::new("tracks"))
        .height(h)
        .link_axis(link, [true, false])
        .x_axis_label(t("time t (s)"))
        .y_axis_label(t("coordinate U (u)"))
        .label_formatter(hover);
    let plot = fit.apply(ui, "tracks", plot);
    let dark = ui.visuals().dark_mode;
    let shown = plot.show(ui, |pu| {
        for (kind, pts) in ser.faded.iter().filter(|(k, _)| !hidden.contains(k)) {
            let col = style::colour(*kind).gamma_multiply(0.15);
            pu.line(
                Line::new(t("other Monte Carlo runs"), PlotPoints::Borrowed(pts))
                    .color(col)
                    .width(1.0)
                    .allow_hover(false),
            );
        }
        pu.add(
            Points::new(t("measurements z"), PlotPoints::Borrowed(&ser.measurements))
                .color(style::MEASUREMENT)
                .radius(1.2),
        );
        pu.line(Line::new(t("truth U(t)"), PlotPoints::Borrowed(&ser.truth)).color(style::ink(dark)).width(1.5));
        pu.line(
            Line::new(t("truth + SVME"), PlotPoints::Borrowed(&ser.biased))
                .color(style::svme_colour(dark))
                .width(2.0)
                .style(LineStyle::dashed_loose()),
        );
        for (est, e) in res.estimates.iter().zip(&ser.estimates).filter(|(est, _)| !hidden.contains(&est.kind)) {
            estimate_line(pu, est.kind, est.at_sample(k), e, k, t_k);
        }
        pu.add(VLine::new("", t_k).color(style::ink(dark).gamma_multiply(0.5)));
    });
    style::remember_bounds(ui, PlotKey::Tracks, &shown);
}

/// One estimator in the tracks plot: the fixed sample as its line fitted over `[0, t_k]`,
/// a recursive one as its estimates up to sample `k`.
fn estimate_line<'a>(
    pu: &mut PlotUi<'a>,
    kind: EstimatorKind,
    at_k: Option<[f64; 2]>,
    e: &'a EstimateSeries,
    k: usize,
    t_k: f64,
) {
    let col = style::colour(kind);
    let name = t(style::short(kind));
    let Some([u, v]) = at_k else { return };
    let shape = style::marker(kind);
    if kind == EstimatorKind::FixedSample {
        pu.line(Line::new(name, PlotPoints::from(vec![[0.0, u - v * t_k], [t_k, u]])).color(col).width(2.5));
        pu.add(Points::new(name, vec![[t_k, u]]).color(col).shape(shape).filled(true).radius(4.0));
    } else {
        let upto = e.samples.partition_point(|&j| j <= k);
        let drawn = &e.positions[..upto];
        pu.line(Line::new(name, PlotPoints::Borrowed(drawn)).color(col).width(2.0));
        // The decimated line ends exactly at the cursor.
        if let Some(last) = drawn.last().filter(|_| e.samples.get(upto - 1) != Some(&k)) {
            pu.line(Line::new(name, PlotPoints::from(vec![[last.x, last.y], [t_k, u]])).color(col).width(2.0));
        }
        let marks = &e.position_markers[..e.position_markers.partition_point(|p| p.x <= t_k)];
        pu.add(Points::new(name, PlotPoints::Borrowed(marks)).color(col).shape(shape).filled(true).radius(4.0));
    }
}

/// The highlighted run's position errors with the exact ±1σ, ±2σ bands; returns the
/// plot's rect (for the tour's outline).
fn errors_plot(ui: &mut Ui, at: &AtCursor<'_>, h: Option<f32>) -> egui::Rect {
    let AtCursor { hidden, ser, t_k, fit, link, .. } = *at;
    let mut plot = style::linear_grids(Plot::new("track-errors"));
    if let Some(h) = h {
        plot = plot.height(h);
    }
    let plot = plot
        .link_axis(link, [true, false])
        .x_axis_label(t("time t (s)"))
        .y_axis_label(t("position error (u)"))
        .label_formatter(hover);
    let plot = fit.apply(ui, "track-errors", plot);
    let dark = ui.visuals().dark_mode;
    let shown = plot.show(ui, |pu| {
        pu.line(
            Line::new(t("SVME ΔU(t)"), PlotPoints::Borrowed(&ser.svme))
                .color(style::svme_colour(dark))
                .style(LineStyle::dashed_loose()),
        );
        for e in &ser.estimates {
            let Some(kind) = e.kind.filter(|k| !hidden.contains(k)) else { continue };
            let col = style::colour(kind);
            let name = t(style::short(kind));
            pu.line(Line::new(name, PlotPoints::Borrowed(&e.errors)).color(col).width(1.5));
            let marks = PlotPoints::Borrowed(&e.error_markers);
            pu.add(Points::new(name, marks).color(col).shape(style::marker(kind)).filled(true).radius(4.0));
            // Every item of an estimator shares its name, so one legend entry toggles them all
            // (the line first: the legend takes its colour from the first item).
            pu.add(FilledArea::new(name, &e.band_t, &e.sd2[0], &e.sd2[1]).fill_color(col.gamma_multiply(0.06)));
            pu.add(FilledArea::new(name, &e.band_t, &e.sd1[0], &e.sd1[1]).fill_color(col.gamma_multiply(0.12)));
        }
        pu.add(VLine::new("", t_k).color(style::ink(dark).gamma_multiply(0.5)));
    });
    style::remember_bounds(ui, PlotKey::TrackErrors, &shown);
    shown.response.rect
}

/// The values of every estimator at sample `k`; `compact` (a narrow window) shows the
/// errors alone, not the estimates.
fn readout_ui(ui: &mut Ui, res: &Results, k: usize, compact: bool) {
    let s = &res.scenario;
    let truth = res.track.truth.get(k).copied().unwrap_or(0.0);
    let full = !compact;
    egui::Grid::new("readout").striped(true).show(ui, |ui| {
        ui.strong(fill("at t = {t} s", &[("t", &format!("{:.3}", s.t_s(k)))]));
        if full {
            ui.strong(t("Û (u)"));
        }
        ui.strong(t("error (u)"));
        ui.strong(t("±1σ exact (u)"));
        if full {
            ui.strong(t("U̇̂ (u/s)"));
        }
        ui.strong(t("error (u/s)"));
        ui.end_row();
        if full {
            ui.label(t("truth"));
            ui.label(format!("{truth:.4}"));
            ui.label("");
            ui.label("");
            ui.label(format!("{:.4}", s.u_dot));
            ui.end_row();
        }
        for (est, curves) in res.estimates.iter().zip(&res.curves) {
            let Some([u, v]) = est.at_sample(k) else { continue };
            let sd = curves.points.get(k - 1).map_or(0.0, |p| p.total_psin().p11.max(0.0).sqrt());
            ui.colored_label(style::colour(est.kind), t(style::short(est.kind)));
            if full {
                ui.label(format!("{u:.4}"));
            }
            ui.label(format!("{:+.4}", u - truth));
            ui.label(format!("{sd:.4}"));
            if full {
                ui.label(format!("{v:.5}"));
            }
            ui.label(format!("{:+.5}", v - s.u_dot));
            ui.end_row();
        }
    });
}

/// The hover readout of both plots (both in u against time).
fn hover(h: &egui_plot::HoverPosition<'_>) -> Option<String> {
    let (name, p) = style::hovered(h);
    Some(fill(
        "{name}\nt = {t} s\n{y} u",
        &[("name", &name), ("t", &format!("{:.3}", p.x)), ("y", &format!("{:.4}", p.y))],
    ))
}

/// The legend of both plots, above them (it never covers data): a click on an estimator
/// hides or shows it.
fn legend_ui(ui: &mut Ui, cx: &ViewCtx<'_>, out: &mut Changes) {
    let dark = ui.visuals().dark_mode;
    let svme = style::svme_colour(dark);
    let mut entries = vec![
        Entry::key("truth U(t)", style::ink(dark), Sample::Line(LineStyle::Solid, None)),
        Entry::key("truth + SVME", svme, Sample::Line(LineStyle::dashed_loose(), None)),
        Entry::key("measurements z", style::MEASUREMENT, Sample::Marker(egui_plot::MarkerShape::Circle)),
    ];
    entries.extend(cx.results.estimates.iter().map(|e| Entry::estimator(e.kind)));
    entries.push(Entry::key(
        "other Monte Carlo runs",
        style::MEASUREMENT.gamma_multiply(0.5),
        Sample::Line(LineStyle::Solid, None),
    ));
    entries.push(Entry::key("±1σ, ±2σ of the exact total covariance", style::MEASUREMENT, Sample::Band));
    legend::strip(ui, &entries, &mut out.settings.hidden);
}
