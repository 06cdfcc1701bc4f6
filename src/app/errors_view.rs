//! The error-components view: SVME, noise and total over tracking time, with the paper's
//! continuous curve, the exact discrete curves, Monte Carlo and NEES.

use egui::{Id, Ui};
use egui_plot::{Corner, FilledArea, Legend, Line, LineStyle, Plot, PlotPoints, Points};

use super::i18n::{fill, t};
use super::series::{Components, ErrorSeries, Scale};
use super::settings::Settings;
use super::style;
use super::tour::{self, Target};

/// Which of the four quantities a plot shows.
#[derive(Clone, Copy)]
enum Quantity {
    Pos0,
    PosN,
    Vel,
    Cross,
}

/// Title and unit of a plot, in English (drawn through `t`).
fn titles(q: Quantity, sc: Scale) -> (&'static str, &'static str) {
    match (q, sc.normalised) {
        (Quantity::Pos0, false) => ("Position error at epoch 0, RMS", "u"),
        (Quantity::PosN, false) => ("Position error now, RMS", "u"),
        (Quantity::Vel, false) => ("Velocity error, RMS", "u/s"),
        (Quantity::Cross, false) => ("Cross term ψ0₁₂ (position at 0 × velocity)", "u²/s"),
        (Quantity::Pos0, true) => ("Position error at epoch 0 (SVME: ΔU0/ΔUmax; noise, total: RMS/σ_am)", "per unit"),
        (Quantity::PosN, true) => ("Current position error (Fig. 3 curve 2: ΔÛn/ΔUmax)", "per unit"),
        (Quantity::Vel, true) => ("Velocity error (Fig. 3 curve 1: ΔU̇0·Tn/ΔUmax)", "per unit"),
        (Quantity::Cross, true) => ("Mixed moment (Fig. 3 curve 3: 10·ψ0₁₂·Tn/σ_am²)", "per unit"),
    }
}

fn pick(es: &super::series::EstimatorSeries, q: Quantity) -> &Components {
    match q {
        Quantity::Pos0 => &es.pos0,
        Quantity::PosN => &es.posn,
        Quantity::Vel => &es.vel,
        Quantity::Cross => &es.cross,
    }
}

/// Draws the view.
pub fn errors_ui(ui: &mut Ui, settings: &mut Settings, series: &ErrorSeries, sc: Scale, reset_view: bool) {
    ui.horizontal(|ui| {
        ui.checkbox(&mut settings.show_svme, t("SVME part"))
            .on_hover_text(t("Dashed: the error caused by the slowly varying error"));
        ui.checkbox(&mut settings.show_noise, t("Noise part"))
            .on_hover_text(t("Dotted: the error caused by the white noise"));
        ui.checkbox(&mut settings.show_total, t("Total")).on_hover_text(t("Solid: SVME and noise together"));
        ui.checkbox(&mut settings.show_paper, t("Paper (continuous)"))
            .on_hover_text(t("Black: the paper's continuous fixed-sample formula (corrected), SVME part"));
        ui.checkbox(&mut settings.normalised, t("Normalised (Fig. 3)"))
            .on_hover_text(t("Divide by σ_am, σ_am/Tn; time as t/Tn; the SVME part signed per unit ΔUmax"));
    });
    ui.weak(t("Solid: total · dashed: SVME part · dotted: noise part · dots and band: Monte Carlo RMS with 95 % limits · white/black: the paper's continuous formula. Click a legend entry to hide an estimator."));
    let x_label = if sc.normalised { t("t / Tn") } else { t("tracking time t (s)") };
    let avail = ui.available_size();
    let plot_h = ((avail.y - 40.0) / 3.0).max(120.0);
    let plot_w = (avail.x / 2.0 - 8.0).max(200.0);
    let link = Id::unique("error-time-axis");
    let dark = ui.visuals().dark_mode;
    let quantities = [[Quantity::PosN, Quantity::Vel], [Quantity::Pos0, Quantity::Cross]];
    for row in quantities {
        ui.horizontal(|ui| {
            for q in row {
                ui.vertical(|ui| {
                    let (title, unit) = titles(q, sc);
                    let (title, unit) = (t(title), t(unit));
                    ui.label(egui::RichText::new(title).strong());
                    let [lo, hi] = y_range(series, settings, q);
                    let mut plot = Plot::new(("errors", q as u8))
                        .width(plot_w)
                        .height(plot_h)
                        .legend(legend())
                        .default_y_bounds(lo, hi)
                        .link_axis(link, [true, false])
                        .link_cursor(link, [true, false])
                        .x_axis_label(x_label)
                        .y_axis_label(unit)
                        .label_formatter(move |h| hover(h, x_label, unit));
                    if reset_view {
                        plot = plot.reset();
                    }
                    let shown = plot.show(ui, |pu| {
                        for es in &series.estimators {
                            let Some(kind) = es.kind else { continue };
                            let c = pick(es, q);
                            let col = style::colour(kind);
                            // One legend entry per estimator: the line style tells the component.
                            let name = t(style::short(kind));
                            if settings.show_total {
                                pu.line(Line::new(name, PlotPoints::Borrowed(&c.total)).color(col).width(2.0));
                            }
                            if settings.show_svme {
                                pu.line(
                                    Line::new(name, PlotPoints::Borrowed(&c.svme))
                                        .color(col)
                                        .width(1.5)
                                        .style(LineStyle::dashed_loose()),
                                );
                            }
                            if settings.show_noise {
                                pu.line(
                                    Line::new(name, PlotPoints::Borrowed(&c.noise))
                                        .color(col)
                                        .width(1.5)
                                        .style(LineStyle::dotted_dense()),
                                );
                            }
                        }
                        if settings.show_paper {
                            let paper = match q {
                                Quantity::Pos0 => &series.paper[0],
                                Quantity::PosN => &series.paper[1],
                                Quantity::Vel => &series.paper[2],
                                Quantity::Cross => &series.paper[3],
                            };
                            if !paper.is_empty() {
                                pu.line(
                                    Line::new(t("paper (continuous, SVME)"), PlotPoints::Borrowed(paper))
                                        .color(style::ink(dark))
                                        .width(1.5),
                                );
                            }
                        }
                        if matches!(q, Quantity::PosN | Quantity::Vel) {
                            for m in &series.mc {
                                let Some(kind) = m.kind else { continue };
                                let col = style::colour(kind);
                                let (pts, lo, hi) = match q {
                                    Quantity::PosN => (&m.pos, &m.pos_lo, &m.pos_hi),
                                    _ => (&m.vel, &m.vel_lo, &m.vel_hi),
                                };
                                let name = t(style::short(kind));
                                pu.add(FilledArea::new(name, &m.t, lo, hi).fill_color(col.gamma_multiply(0.18)));
                                pu.add(Points::new(name, PlotPoints::Borrowed(pts)).color(col).radius(2.5));
                            }
                        }
                    });
                    let target = match q {
                        Quantity::PosN => Some(Target::PositionNow),
                        Quantity::Vel => Some(Target::Velocity),
                        Quantity::Pos0 | Quantity::Cross => None,
                    };
                    if let Some(target) = target {
                        tour::outline(ui, target, shown.response.rect);
                    }
                });
            }
        });
    }
    ui.label(egui::RichText::new(t("Mean NEES of [U, U̇] against each estimator's own covariance (Monte Carlo), with the 95 % χ² band of a consistent estimator")).strong());
    let mut plot = Plot::new("nees")
        .height(plot_h - 10.0)
        .legend(legend())
        .y_axis_formatter(|mark, _| style::format_pow10(mark.value))
        .link_axis(link, [true, false])
        .x_axis_label(x_label)
        .y_axis_label(t("mean NEES (log scale)"))
        .label_formatter(move |h| nees_hover(h, x_label));
    if reset_view {
        plot = plot.reset();
    }
    let shown = plot.show(ui, |pu| {
        for m in &series.mc {
            let Some(kind) = m.kind else { continue };
            let col = style::colour(kind);
            pu.add(
                FilledArea::new(t("χ² 95 % band"), &m.t, &m.nees_lo, &m.nees_hi)
                    .fill_color(egui::Color32::from_gray(128).gamma_multiply(0.25)),
            );
            pu.line(Line::new(t(style::short(kind)), PlotPoints::Borrowed(&m.nees)).color(col).width(2.0));
        }
    });
    tour::outline(ui, Target::Nees, shown.response.rect);
    if series.mc.is_empty() {
        ui.weak(t("Set Monte Carlo runs above 0 for the Monte Carlo points and NEES."));
    }
}

fn hover(h: &egui_plot::HoverPosition<'_>, x_label: &str, unit: &str) -> Option<String> {
    let (name, p) = style::hovered(h);
    Some(fill(
        "{name}\n{x} = {x_value}\n{y} {unit}",
        &[
            ("name", &name),
            ("x", &x_label),
            ("x_value", &format!("{:.4}", p.x)),
            ("y", &format!("{:.5}", p.y)),
            ("unit", &unit),
        ],
    ))
}

fn legend() -> Legend {
    style::legend(Corner::RightTop)
}

/// The y range of a plot from the visible curves, with a margin.
fn y_range(series: &ErrorSeries, settings: &Settings, q: Quantity) -> [f64; 2] {
    let mut r = [f64::INFINITY, f64::NEG_INFINITY];
    let mut take = |x: [f64; 2]| {
        r = [r[0].min(x[0]), r[1].max(x[1])];
    };
    for es in &series.estimators {
        let c = pick(es, q);
        for (on, range) in [settings.show_svme, settings.show_noise, settings.show_total].into_iter().zip(c.range) {
            if on {
                take(range);
            }
        }
    }
    if settings.show_paper {
        let i = match q {
            Quantity::Pos0 => 0,
            Quantity::PosN => 1,
            Quantity::Vel => 2,
            Quantity::Cross => 3,
        };
        let t_end = series.paper[i].last().map_or(0.0, |p| p.x);
        take(super::series::range_after(&series.paper[i], 0.04 * t_end));
    }
    if !(r[0].is_finite() && r[1].is_finite()) {
        return [0.0, 1.0];
    }
    let lo = r[0].min(0.0);
    let span = (r[1] - lo).max(1e-12);
    [lo - 0.05 * span, r[1] + 0.08 * span]
}

fn nees_hover(h: &egui_plot::HoverPosition<'_>, x_label: &str) -> Option<String> {
    let (name, p) = style::hovered(h);
    Some(fill(
        "{name}\n{x} = {x_value}\nmean NEES = {nees}",
        &[("name", &name), ("x", &x_label), ("x_value", &format!("{:.4}", p.x)), ("nees", &style::format_pow10(p.y))],
    ))
}
