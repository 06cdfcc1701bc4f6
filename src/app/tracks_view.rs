//! The tracks view: truth, measurements, the SVME, the estimates as they evolve, faded
//! Monte Carlo tracks, a time cursor; under it the errors of the highlighted run with
//! ±1σ and ±2σ bands from the exact covariance.

use egui::{Id, Ui};
use egui_plot::{FilledArea, Legend, Line, LineStyle, Plot, PlotPoints, Points, VLine};

use super::i18n::{fill, t};
use super::results::Results;
use super::series::TrackSeries;
use super::settings::Settings;
use super::style;
use super::tour::{self, Target};
use crate::estimate::EstimatorKind;

/// Cursor state that is not saved.
#[derive(Default)]
pub struct Playback {
    /// Playing the cursor forward.
    pub playing: bool,
}

/// Draws the view (the app moves a playing cursor before drawing).
pub fn tracks_ui(
    ui: &mut Ui,
    st: &mut Settings,
    res: &Results,
    ser: &TrackSeries,
    play: &mut Playback,
    fit: style::Fit,
) {
    let s = &res.scenario;
    let n = res.track.t_s.len();
    let t_end = res.track.t_s.last().copied().unwrap_or(0.0);
    ui.horizontal(|ui| {
        let label = if play.playing { t("■ Pause") } else { t("▶ Play") };
        if ui
            .button(label)
            .on_hover_text(t("Watch the filters track, sample by sample (whole track in 12 s)"))
            .clicked()
        {
            if !play.playing && st.cursor_s >= t_end {
                st.cursor_s = 0.0;
            }
            play.playing = !play.playing;
        }
        ui.add(egui::Slider::new(&mut st.cursor_s, 0.0..=t_end.max(1e-9)).text(t("Time cursor (s)")))
            .on_hover_text(t("Drag to move through the track"));
    });
    // Sample at or before the cursor (estimates exist from sample 1); the cursor itself is
    // kept as set (a cursor past a shortened track reads at its end).
    let cursor_s = st.cursor_s.clamp(0.0, t_end);
    let k = ((cursor_s * s.rate_hz + 1e-9).floor() as usize).clamp(1, n.saturating_sub(1).max(1));
    let t_k = s.t_s(k);

    readout_ui(ui, res, k);

    let avail = ui.available_size();
    let h_top = (avail.y * 0.55).max(150.0);
    let link = Id::unique("track-time-axis");
    let mut top = style::linear_grids(Plot::new("tracks"))
        .height(h_top)
        .legend(legend())
        .link_axis(link, [true, false])
        .x_axis_label(t("time t (s)"))
        .y_axis_label(t("coordinate U (u)"))
        .label_formatter(hover);
    top = fit.apply(ui, "tracks", top);
    let dark = ui.visuals().dark_mode;
    top.show(ui, |pu| {
        for faded in &res.faded {
            for est in faded {
                let col = style::colour(est.kind).gamma_multiply(0.15);
                let pts = positions(&res.track.t_s, &est.values, n);
                pu.line(
                    Line::new(t("other Monte Carlo runs"), PlotPoints::from(pts))
                        .color(col)
                        .width(1.0)
                        .allow_hover(false),
                );
            }
        }
        pu.add(
            Points::new(t("measurements z"), PlotPoints::Borrowed(&ser.measurements))
                .color(style::MEASUREMENT)
                .radius(1.2),
        );
        pu.line(Line::new(t("truth U(t)"), PlotPoints::Borrowed(&ser.truth)).color(style::ink(dark)).width(1.5));
        pu.line(
            Line::new(t("truth + SVME"), PlotPoints::Borrowed(&ser.biased))
                .color(style::SVME)
                .width(2.0)
                .style(LineStyle::dashed_loose()),
        );
        for est in &res.estimates {
            let col = style::colour(est.kind);
            if est.kind == EstimatorKind::FixedSample {
                // The line fitted over [0, t_k].
                if let Some(&[u, v]) = est.values.get(k - 1) {
                    let line = vec![[0.0, u - v * t_k], [t_k, u]];
                    pu.line(Line::new(t(style::short(est.kind)), PlotPoints::from(line)).color(col).width(2.5));
                }
            } else {
                let pts = positions(&res.track.t_s, &est.values, k + 1);
                pu.line(Line::new(t(style::short(est.kind)), PlotPoints::from(pts)).color(col).width(2.0));
            }
        }
        pu.add(VLine::new("", t_k).color(style::ink(dark).gamma_multiply(0.5)));
    });

    ui.label(
        egui::RichText::new(t(
            "Position error of this run (estimate − truth), with ±1σ and ±2σ bands of the exact total covariance",
        ))
        .strong(),
    );
    ui.weak(t("The fixed-sample line is fitted over [0, t cursor]; the recursive estimates are drawn up to the cursor. Click a legend entry to hide an estimator."));
    let mut bottom = style::linear_grids(Plot::new("track-errors"))
        .legend(legend())
        .link_axis(link, [true, false])
        .x_axis_label(t("time t (s)"))
        .y_axis_label(t("position error (u)"))
        .label_formatter(hover);
    bottom = fit.apply(ui, "track-errors", bottom);
    let shown = bottom.show(ui, |pu| {
        pu.line(
            Line::new(t("SVME ΔU(t)"), PlotPoints::Borrowed(&ser.svme))
                .color(style::SVME)
                .style(LineStyle::dashed_loose()),
        );
        for (est, curves) in res.estimates.iter().zip(&res.curves) {
            let col = style::colour(est.kind);
            let step = (curves.points.len() / 1500).max(1);
            let (mut times, mut s1, mut s1n, mut s2, mut s2n) = (vec![], vec![], vec![], vec![], vec![]);
            for p in curves.points.iter().step_by(step) {
                let sd = p.total_psin().p11.max(0.0).sqrt();
                times.push(p.t_s);
                s1.push(sd);
                s1n.push(-sd);
                s2.push(2.0 * sd);
                s2n.push(-2.0 * sd);
            }
            let name = t(style::short(est.kind));
            let errs: Vec<[f64; 2]> = est
                .values
                .iter()
                .enumerate()
                .step_by(step)
                .filter_map(|(j, v)| Some([*res.track.t_s.get(j + 1)?, v[0] - res.track.truth.get(j + 1)?]))
                .collect();
            pu.line(Line::new(name, PlotPoints::from(errs)).color(col).width(1.5));
            // Every item of an estimator shares its name, so one legend entry toggles them all
            // (the line first: the legend takes its colour from the first item).
            pu.add(FilledArea::new(name, &times, &s2n, &s2).fill_color(col.gamma_multiply(0.06)));
            pu.add(FilledArea::new(name, &times, &s1n, &s1).fill_color(col.gamma_multiply(0.12)));
        }
        pu.add(VLine::new("", t_k).color(style::ink(dark).gamma_multiply(0.5)));
    });
    tour::outline(ui, Target::TrackErrors, shown.response.rect);
}

/// `[t, Û]` of the estimates up to sample `upto` (exclusive), decimated.
fn positions(t_s: &[f64], values: &[[f64; 2]], upto: usize) -> Vec<[f64; 2]> {
    let m = upto.saturating_sub(1).min(values.len());
    let step = (m / 1500).max(1);
    values[..m].iter().enumerate().step_by(step).filter_map(|(j, v)| Some([*t_s.get(j + 1)?, v[0]])).collect()
}

fn readout_ui(ui: &mut Ui, res: &Results, k: usize) {
    let s = &res.scenario;
    let truth = res.track.truth.get(k).copied().unwrap_or(0.0);
    egui::Grid::new("readout").striped(true).show(ui, |ui| {
        ui.strong(fill("at t = {t} s", &[("t", &format!("{:.3}", s.t_s(k)))]));
        ui.strong(t("Û (u)"));
        ui.strong(t("error (u)"));
        ui.strong(t("±1σ exact (u)"));
        ui.strong(t("U̇̂ (u/s)"));
        ui.strong(t("error (u/s)"));
        ui.end_row();
        ui.label(t("truth"));
        ui.label(format!("{truth:.4}"));
        ui.label("");
        ui.label("");
        ui.label(format!("{:.4}", s.u_dot));
        ui.end_row();
        for (est, curves) in res.estimates.iter().zip(&res.curves) {
            let Some(&[u, v]) = est.values.get(k - 1) else { continue };
            let sd = curves.points.get(k - 1).map_or(0.0, |p| p.total_psin().p11.max(0.0).sqrt());
            ui.colored_label(style::colour(est.kind), t(style::short(est.kind)));
            ui.label(format!("{u:.4}"));
            ui.label(format!("{:+.4}", u - truth));
            ui.label(format!("{sd:.4}"));
            ui.label(format!("{v:.5}"));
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

/// The legend of both plots.
fn legend() -> Legend {
    style::legend(egui_plot::Corner::LeftTop)
}
