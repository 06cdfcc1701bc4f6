//! Draws the error view: the component switches, the legend (see `legend.rs`), the four
//! error plots (one function each, through [`quantity_plot`]) and the NEES plot.

use egui::{Id, Ui};
use egui_plot::{FilledArea, Line, LineStyle, MarkerShape, Plot, PlotPoints, PlotUi, Points};

use super::by_source_ui;
use super::legend::{key_ui, legend_ui, unreliable_ui};
use super::state::{ErrorSeries, ErrorsState, EstimatorSeries, Quantity, Scale};
use crate::app::highlight::{self, Target};
use crate::app::i18n::{fill, t};
use crate::app::layout;
use crate::app::settings::PlotKey;
use crate::app::settings::Settings;
use crate::app::style;
use crate::app::views::{Changes, ViewCtx, plot_selector};
use crate::estimate::EstimatorKind;

/// How the plots of one frame are laid out and labelled.
struct Layout<'a> {
    state: &'a ErrorsState,
    settings: &'a Settings,
    sc: Scale,
    fit: style::Fit,
    link: Id,
    x_label: &'a str,
    w: f32,
    h: f32,
    highlight: Option<Target>,
}

/// Draws the view.
pub fn ui(ui: &mut Ui, cx: &ViewCtx<'_>, state: &ErrorsState, out: &mut Changes) {
    let Some(sc) = state.scale else { return };
    // A phone: the plot menu and the curve switches share one row.
    let mut selected = None;
    if cx.layout.compact {
        ui.horizontal_wrapped(|ui| {
            selected = Some(plot_selector(ui, cx, out));
            ui.menu_button(t("Curves ▾"), |ui| {
                toggles_ui(ui, &mut out.settings);
                ui.separator();
                key_ui(ui, cx.settings.by_source, &mut out.settings.hidden);
            })
            .response
            .on_hover_text(t("Which parts are drawn (SVME, noise, total, the paper's curve) and the normalised units"));
        });
    } else if !cx.embed() {
        toggles_ui(ui, &mut out.settings);
    }
    // The legend sits above the plots, so it never covers a curve.
    legend_ui(ui, &state.series, cx.settings.by_source, &mut out.settings.hidden, !cx.layout.compact);
    if cx.settings.by_source {
        by_source_ui::sources_legend_ui(ui, &state.by_source, cx.settings.budget.highlight.as_deref());
    }
    unreliable_ui(ui, &state.series, out);
    let x_label = if sc.normalised { t("t / Tn") } else { t("tracking time t (s)") };
    let mut lay = Layout {
        state,
        settings: cx.settings,
        sc,
        fit: style::Fit::of(state.generation(), cx.reset),
        link: Id::unique("error-time-axis"),
        x_label,
        w: 0.0,
        h: 0.0,
        highlight: cx.highlight,
    };
    if cx.layout.single {
        let shown = selected.unwrap_or_else(|| plot_selector(ui, cx, out));
        let avail = ui.available_size();
        // Room for the plot's title above it and the Monte Carlo note under it.
        (lay.w, lay.h) = (avail.x, (avail.y - 40.0).max(160.0));
        match shown {
            PlotKey::Velocity => quantity_plot(ui, &lay, Quantity::Vel),
            PlotKey::Position0 => quantity_plot(ui, &lay, Quantity::Pos0),
            PlotKey::Cross => quantity_plot(ui, &lay, Quantity::Cross),
            // No Monte Carlo, no NEES: the note below says how to get one, no empty axes.
            PlotKey::Nees if !state.series.mc.is_empty() => nees_plot(ui, &lay),
            PlotKey::Nees => {}
            _ => quantity_plot(ui, &lay, Quantity::PosN),
        }
    } else {
        let avail = ui.available_size();
        let two = layout::columns(avail.x) == 2;
        (lay.w, lay.h) = if two {
            (avail.x / 2.0 - 8.0, ((avail.y - 60.0) / 3.0).max(150.0))
        } else {
            (avail.x - 4.0, (avail.y / 2.5).max(180.0))
        };
        // Plots keep a readable size; what does not fit scrolls, nothing is cut off.
        egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| all_plots(ui, &lay, two));
    }
    let series = &state.series;
    if series.mc.is_empty() {
        ui.weak(t("Set Monte Carlo runs above 0 for the Monte Carlo points and NEES."));
    } else if series.mc_stale {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            t("Monte Carlo: faded points and NEES are of earlier settings (see the status bar)"),
        );
    }
}

/// Every plot: two per row when they fit, else one column.
fn all_plots(ui: &mut Ui, lay: &Layout<'_>, two: bool) {
    let rows = [[Quantity::PosN, Quantity::Vel], [Quantity::Pos0, Quantity::Cross]];
    if two {
        for row in rows {
            ui.horizontal(|ui| {
                for q in row {
                    ui.vertical(|ui| quantity_plot(ui, lay, q));
                }
            });
        }
    } else {
        for q in rows.into_iter().flatten() {
            quantity_plot(ui, lay, q);
        }
    }
    if !lay.state.series.mc.is_empty() {
        nees_plot(ui, lay);
    }
}

/// Which components are drawn, and the normalised units.
fn toggles_ui(ui: &mut Ui, st: &mut Settings) {
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut st.show_svme, t("SVME part"))
            .on_hover_text(t("Dashed: the error caused by the slowly varying error"));
        ui.checkbox(&mut st.show_noise, t("Noise part"))
            .on_hover_text(t("Dotted: the error caused by the white noise"));
        ui.checkbox(&mut st.show_total, t("Total")).on_hover_text(t("Solid: SVME and noise together"));
        ui.checkbox(&mut st.show_paper, t("Paper (continuous)"))
            .on_hover_text(t("Black: the paper's continuous fixed-sample formula (corrected), SVME part"));
        ui.checkbox(&mut st.normalised, t("Normalised (Fig. 3)"))
            .on_hover_text(t("Divide by σ_am, σ_am/Tn; time as t/Tn; the SVME part signed per unit ΔUmax"));
        // One source is its SVME part: the switch appears with a second source (or when on).
        if st.scenario.n_sources() > 1 || st.by_source {
            ui.checkbox(&mut st.by_source, t("By source"))
                .on_hover_text(t("A curve per error source (with the noise and the total) instead of the SVME part"));
        }
    });
}

/// One error plot: its title, the curves of every shown estimator, the paper's curve and
/// (position now, velocity) the Monte Carlo.
fn quantity_plot(ui: &mut Ui, lay: &Layout<'_>, q: Quantity) {
    let (title, unit) = titles(q, lay.sc);
    let (title, unit) = (t(title), t(unit));
    ui.label(egui::RichText::new(title).strong());
    let series = &lay.state.series;
    let [lo, hi] = lay.state.y_range[q as usize];
    let x_label = lay.x_label;
    let plot = style::linear_grids(Plot::new(("errors", q as u8)))
        .width(lay.w)
        .height(lay.h)
        .default_y_bounds(lo, hi)
        .link_axis(lay.link, [true, false])
        .link_cursor(lay.link, [true, false])
        .x_axis_label(x_label)
        .y_axis_label(unit)
        .label_formatter(move |h| hover(h, series, q, x_label, unit));
    let plot = lay.fit.apply(ui, plot_name(q), plot);
    let st = lay.settings;
    let dark = ui.visuals().dark_mode;
    let shown = plot.show(ui, |pu| {
        for es in &series.estimators {
            if es.kind.is_none_or(|k| st.hidden.contains(&k)) {
                continue;
            }
            if st.by_source {
                by_source_ui::source_lines(pu, es, &lay.state.by_source, q, st);
            } else {
                estimator_lines(pu, es, q, st);
            }
        }
        shade_unreliable(pu, series, &st.hidden);
        let paper = &series.paper[q as usize];
        if st.show_paper && !paper.is_empty() {
            pu.line(
                Line::new(t("paper (continuous, SVME)"), PlotPoints::Borrowed(paper))
                    .color(style::ink(dark))
                    .width(1.5),
            );
        }
        if matches!(q, Quantity::PosN | Quantity::Vel) {
            mc_points(pu, series, q, &st.hidden);
        }
    });
    style::remember_bounds(ui, plot_key(q), &shown);
    let target = match q {
        Quantity::PosN => Some(Target::PositionNow),
        Quantity::Vel => Some(Target::Velocity),
        Quantity::Pos0 | Quantity::Cross => None,
    };
    if let Some(target) = target {
        highlight::outline(ui, lay.highlight, target, shown.response.rect);
    }
}

/// An estimator's components of one quantity: total solid, SVME dashed, noise dotted;
/// rings when its curves lie on an earlier estimator's.
fn estimator_lines<'a>(pu: &mut PlotUi<'a>, es: &'a EstimatorSeries, q: Quantity, st: &Settings) {
    let Some(kind) = es.kind else { return };
    let c = es.of(q);
    let col = style::colour(kind);
    let name = t(style::short(kind));
    if es.same_as.is_some() {
        let every = (c.total.len() / 24).max(1);
        let on = if st.show_total { &c.total } else { &c.svme };
        let rings: Vec<[f64; 2]> = on.iter().step_by(every).map(|p| [p.x, p.y]).collect();
        pu.add(Points::new(name, rings).color(col).shape(MarkerShape::Circle).filled(false).radius(4.5));
    }
    // One legend entry per estimator: the line style tells the component.
    if st.show_total {
        pu.line(Line::new(name, PlotPoints::Borrowed(&c.total)).color(col).width(2.0));
    }
    if st.show_svme {
        pu.line(Line::new(name, PlotPoints::Borrowed(&c.svme)).color(col).width(1.5).style(LineStyle::dashed_loose()));
    }
    if st.show_noise {
        pu.line(Line::new(name, PlotPoints::Borrowed(&c.noise)).color(col).width(1.5).style(LineStyle::dotted_dense()));
    }
    // Its own marker along the first component shown: grey-scale prints tell estimators apart.
    let marks = PlotPoints::Borrowed(&c.markers);
    pu.add(Points::new(name, marks).color(col).shape(style::marker(kind)).filled(true).radius(4.0));
}

/// The Monte Carlo RMS (diamonds: never mistaken for the dotted noise part) with its 95 % band.
fn mc_points<'a>(pu: &mut PlotUi<'a>, series: &'a ErrorSeries, q: Quantity, hidden: &[EstimatorKind]) {
    for m in &series.mc {
        let Some(kind) = m.kind.filter(|k| !hidden.contains(k)) else { continue };
        let col = mc_colour(kind, series.mc_stale);
        let (pts, lo, hi) = match q {
            Quantity::PosN => (&m.pos, &m.pos_lo, &m.pos_hi),
            _ => (&m.vel, &m.vel_lo, &m.vel_hi),
        };
        let name = t(style::short(kind));
        pu.add(FilledArea::new(name, &m.t, lo, hi).fill_color(col.gamma_multiply(0.18)));
        pu.add(
            Points::new(name, PlotPoints::Borrowed(pts))
                .color(col)
                .shape(MarkerShape::Diamond)
                .filled(true)
                .radius(3.0),
        );
    }
}

/// The NEES plot's title (the exported figure's too).
pub const NEES_TITLE: &str = "Mean NEES of [U, U̇] against each estimator's own covariance (Monte Carlo), with the 95 % χ² band of a consistent estimator";

/// The mean NEES of every Monte Carlo with its χ² band.
fn nees_plot(ui: &mut Ui, lay: &Layout<'_>) {
    ui.label(egui::RichText::new(t(NEES_TITLE)).strong());
    let x_label = lay.x_label;
    let plot = Plot::new("nees")
        .x_grid_spacer(style::nice_grid(62.0))
        .x_axis_formatter(|m, _| style::tick_label(m))
        .y_grid_spacer(style::log_grid)
        .height(lay.h - 10.0)
        .y_axis_formatter(|mark, _| style::format_pow10(mark.value))
        .link_axis(lay.link, [true, false])
        .x_axis_label(x_label)
        .y_axis_label(t("mean NEES (log)"))
        .label_formatter(move |h| nees_hover(h, x_label));
    let plot = lay.fit.apply(ui, "nees", plot);
    let series = &lay.state.series;
    let hidden = &lay.settings.hidden;
    let shown = plot.show(ui, |pu| {
        for m in &series.mc {
            let Some(kind) = m.kind.filter(|k| !hidden.contains(k)) else { continue };
            let col = mc_colour(kind, series.mc_stale);
            pu.add(
                FilledArea::new(t("χ² 95 % band"), &m.t, &m.nees_lo, &m.nees_hi)
                    .fill_color(egui::Color32::from_gray(128).gamma_multiply(0.25)),
            );
            pu.line(Line::new(t(style::short(kind)), PlotPoints::Borrowed(&m.nees)).color(col).width(2.0));
        }
    });
    style::remember_bounds(ui, PlotKey::Nees, &shown);
    highlight::outline(ui, lay.highlight, Target::Nees, shown.response.rect);
}

/// Title and unit of a plot, in English (drawn through `t`; the exported figure's too).
pub fn titles(q: Quantity, sc: Scale) -> (&'static str, &'static str) {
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

/// The plot's key (its code in links and figure file names).
fn plot_key(q: Quantity) -> PlotKey {
    match q {
        Quantity::Pos0 => PlotKey::Position0,
        Quantity::PosN => PlotKey::Position,
        Quantity::Vel => PlotKey::Velocity,
        Quantity::Cross => PlotKey::Cross,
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

/// Shades the stretches where rounding decides a shown estimator's curve.
fn shade_unreliable(pu: &mut egui_plot::PlotUi<'_>, series: &ErrorSeries, hidden: &[EstimatorKind]) {
    for u in series.unreliable.iter().filter(|u| !hidden.contains(&u.kind)) {
        let col = style::colour(u.kind);
        for &[a, b] in &u.spans {
            pu.add(
                // No name: a label per stretch would pile up; the caption above says it.
                egui_plot::Span::new("", a..=b).fill(col.gamma_multiply(0.12)).border_color(col.gamma_multiply(0.5)),
            );
        }
    }
}

/// An estimator's Monte Carlo colour: faded while the result is of earlier settings.
fn mc_colour(kind: EstimatorKind, stale: bool) -> egui::Color32 {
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
        let c = es.of(q);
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

fn nees_hover(h: &egui_plot::HoverPosition<'_>, x_label: &str) -> Option<String> {
    let (name, p) = style::hovered(h);
    Some(fill(
        "{name}\n{x} = {x_value}\nmean NEES = {nees}",
        &[("name", &name), ("x", &x_label), ("x_value", &format!("{:.4}", p.x)), ("nees", &style::format_pow10(p.y))],
    ))
}
