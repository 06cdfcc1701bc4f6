//! The error-components view: SVME, noise and total over tracking time, with the paper's
//! continuous curve, the exact discrete curves, Monte Carlo and NEES.

use egui::{Id, Ui};
use egui_plot::{FilledArea, Line, LineStyle, MarkerShape, Plot, PlotPoints, Points};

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

/// The plot's id name (see [`style::plot_id_of`]).
fn plot_name(q: Quantity) -> &'static str {
    match q {
        Quantity::Pos0 => "errors-pos0",
        Quantity::PosN => "errors-posn",
        Quantity::Vel => "errors-vel",
        Quantity::Cross => "errors-cross",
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
pub fn errors_ui(ui: &mut Ui, settings: &mut Settings, series: &ErrorSeries, sc: Scale, fit: style::Fit) {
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
    // The legend sits above the plots, so it never covers a curve.
    legend_ui(ui, series, &mut settings.hidden);
    unreliable_ui(ui, series, settings);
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
                    let mut plot = style::linear_grids(Plot::new(("errors", q as u8)))
                        .width(plot_w)
                        .height(plot_h)
                        .default_y_bounds(lo, hi)
                        .link_axis(link, [true, false])
                        .link_cursor(link, [true, false])
                        .x_axis_label(x_label)
                        .y_axis_label(unit)
                        .label_formatter(move |h| hover(h, series, q, x_label, unit));
                    plot = fit.apply(ui, plot_name(q), plot);
                    let shown = plot.show(ui, |pu| {
                        for es in &series.estimators {
                            let Some(kind) = es.kind else { continue };
                            if settings.hidden.contains(&kind) {
                                continue;
                            }
                            let c = pick(es, q);
                            let col = style::colour(kind);
                            if es.same_as.is_some() {
                                // It lies on an earlier estimator's curves: rings show it is there.
                                let every = (c.total.len() / 24).max(1);
                                let pick_total = if settings.show_total { &c.total } else { &c.svme };
                                let rings: Vec<[f64; 2]> =
                                    pick_total.iter().step_by(every).map(|p| [p.x, p.y]).collect();
                                pu.add(
                                    Points::new(t(style::short(kind)), rings)
                                        .color(col)
                                        .shape(MarkerShape::Circle)
                                        .filled(false)
                                        .radius(4.5),
                                );
                            }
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
                        shade_unreliable(pu, series, settings);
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
                                let Some(kind) = m.kind.filter(|k| !settings.hidden.contains(k)) else { continue };
                                let col = mc_colour(kind, series.mc_stale);
                                let (pts, lo, hi) = match q {
                                    Quantity::PosN => (&m.pos, &m.pos_lo, &m.pos_hi),
                                    _ => (&m.vel, &m.vel_lo, &m.vel_hi),
                                };
                                let name = t(style::short(kind));
                                pu.add(FilledArea::new(name, &m.t, lo, hi).fill_color(col.gamma_multiply(0.18)));
                                // Diamonds: never mistaken for the dotted noise part.
                                pu.add(
                                    Points::new(name, PlotPoints::Borrowed(pts))
                                        .color(col)
                                        .shape(MarkerShape::Diamond)
                                        .filled(true)
                                        .radius(3.0),
                                );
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
        .x_grid_spacer(style::nice_grid(62.0))
        .x_axis_formatter(|m, _| style::tick_label(m))
        .y_grid_spacer(style::log_grid)
        .height(plot_h - 10.0)
        .y_axis_formatter(|mark, _| style::format_pow10(mark.value))
        .link_axis(link, [true, false])
        .x_axis_label(x_label)
        .y_axis_label(t("mean NEES (log scale)"))
        .label_formatter(move |h| nees_hover(h, x_label));
    plot = fit.apply(ui, "nees", plot);
    let shown = plot.show(ui, |pu| {
        for m in &series.mc {
            let Some(kind) = m.kind.filter(|k| !settings.hidden.contains(k)) else { continue };
            let col = mc_colour(kind, series.mc_stale);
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
    } else if series.mc_stale {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            t("Monte Carlo: faded points and NEES are of earlier settings (see the status bar)"),
        );
    }
}

/// Shades the stretches where rounding decides a shown estimator's curve.
fn shade_unreliable(pu: &mut egui_plot::PlotUi<'_>, series: &ErrorSeries, settings: &Settings) {
    for u in series.unreliable.iter().filter(|u| !settings.hidden.contains(&u.kind)) {
        let col = style::colour(u.kind);
        for &[a, b] in &u.spans {
            pu.add(
                // No name: a label per stretch would pile up; the caption above says it.
                egui_plot::Span::new("", a..=b).fill(col.gamma_multiply(0.12)).border_color(col.gamma_multiply(0.5)),
            );
        }
    }
}

/// Says which estimators' curves rounding decides (the shaded stretches), and where to
/// read why.
fn unreliable_ui(ui: &mut Ui, series: &ErrorSeries, settings: &mut Settings) {
    for u in series.unreliable.iter().filter(|u| !settings.hidden.contains(&u.kind)) {
        ui.horizontal_wrapped(|ui| {
            let text = fill(
                "⚠ rounding decides the shaded part of the {name} curve (σ_am/σ_n = {ratio}): a change of 1e-11 in an input moves it visibly",
                &[("name", &t(style::short(u.kind))), ("ratio", &u.ratio)],
            );
            ui.colored_label(ui.visuals().warn_fg_color, text);
            if ui.link(t("Why? (Paper view)")).clicked() {
                settings.view = super::settings::View::Paper;
                settings.paper_page = super::paper_view::PaperPage::Stability;
            }
        });
    }
}

/// An estimator's Monte Carlo colour: faded while the result is of earlier settings.
fn mc_colour(kind: crate::estimate::EstimatorKind, stale: bool) -> egui::Color32 {
    let col = style::colour(kind);
    if stale { col.gamma_multiply(0.35) } else { col }
}

/// Which component of the hovered estimator a plotted point belongs to (English, for `t`).
fn component_of(series: &ErrorSeries, q: Quantity, name: &str, p: egui_plot::PlotPoint) -> Option<&'static str> {
    let same = |pts: &[egui_plot::PlotPoint]| pts.iter().any(|a| a.x == p.x && a.y == p.y);
    for es in &series.estimators {
        let Some(kind) = es.kind else { continue };
        if t(style::short(kind)) != name {
            continue;
        }
        let c = pick(es, q);
        if same(&c.total) {
            return Some("total");
        } else if same(&c.svme) {
            return Some("SVME part");
        } else if same(&c.noise) {
            return Some("noise part");
        }
    }
    let mc = series.mc.iter().filter(|m| m.kind.is_some_and(|k| t(style::short(k)) == name));
    for m in mc {
        if same(&m.pos) || same(&m.vel) {
            return Some("Monte Carlo RMS");
        }
    }
    None
}

fn hover(
    h: &egui_plot::HoverPosition<'_>,
    series: &ErrorSeries,
    q: Quantity,
    x_label: &str,
    unit: &str,
) -> Option<String> {
    let (name, p) = style::hovered(h);
    let name = match component_of(series, q, &name, p) {
        Some(component) => format!("{name} · {}", t(component)),
        None => name,
    };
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

/// The legend of every plot of the view, above them: each estimator (a click hides or
/// shows it; coinciding ones are named together), then what each line pattern means.
fn legend_ui(ui: &mut Ui, series: &ErrorSeries, hidden: &mut Vec<crate::estimate::EstimatorKind>) {
    ui.horizontal_wrapped(|ui| {
        for es in &series.estimators {
            let Some(kind) = es.kind else { continue };
            let shown = !hidden.contains(&kind);
            let name = match es.same_as {
                Some(other) => {
                    fill("{a} = {b} (rings)", &[("a", &t(style::short(kind))), ("b", &t(style::short(other)))])
                }
                None => t(style::short(kind)).to_owned(),
            };
            let col = if shown { style::colour(kind) } else { style::colour(kind).gamma_multiply(0.3) };
            let (rect, _) = ui.allocate_exact_size(egui::vec2(22.0, 14.0), egui::Sense::hover());
            ui.painter().line_segment(
                [egui::pos2(rect.left(), rect.center().y), egui::pos2(rect.right(), rect.center().y)],
                egui::Stroke::new(3.0, col),
            );
            let text = if shown { egui::RichText::new(name) } else { egui::RichText::new(name).strikethrough().weak() };
            if ui
                .selectable_label(false, text)
                .on_hover_text(t("Click to hide or show this estimator's curves in every plot"))
                .clicked()
            {
                if shown {
                    hidden.push(kind);
                } else {
                    hidden.retain(|k| *k != kind);
                }
            }
        }
    });
    let ink = ui.visuals().text_color();
    ui.horizontal_wrapped(|ui| {
        for (pattern, name) in [
            (LineStyle::Solid, "total"),
            (LineStyle::dashed_loose(), "SVME part"),
            (LineStyle::dotted_dense(), "noise part"),
        ] {
            style::pattern_sample(ui, pattern, ink);
            ui.small(t(name));
        }
        let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
        let c = rect.center();
        let d = 4.0;
        ui.painter().add(egui::Shape::convex_polygon(
            vec![
                egui::pos2(c.x, c.y - d),
                egui::pos2(c.x + d, c.y),
                egui::pos2(c.x, c.y + d),
                egui::pos2(c.x - d, c.y),
            ],
            ink,
            egui::Stroke::NONE,
        ));
        ui.small(t("Monte Carlo RMS with its 95 % band"));
        style::pattern_sample(ui, LineStyle::Solid, style::ink(ui.visuals().dark_mode));
        ui.small(t("the paper's continuous formula (SVME part)"));
    });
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
