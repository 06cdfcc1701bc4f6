//! Draws the plan view: its controls, the buttons that open a channel in the error view,
//! the ellipse summary, the overview plot in km and the zoom around the cursor in m.

use egui::Ui;
use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoints, Points};

use super::controls::controls_ui;
use super::state::{ELLIPSES, Part, PlanSeries, PlanState, sd};
use crate::app::i18n::{fill, t};
use crate::app::layout;
use crate::app::messages::Message;
use crate::app::settings::{PlotKey, View};
use crate::app::style;
use crate::app::views::legend::{self, Entry, Sample};
use crate::app::views::{Action, Changes, ViewCtx, plot_selector};
use crate::estimate::EstimatorKind;
use crate::radar::Which;
use crate::radar::plan::Plan;

/// Draws the view; a channel button asks to open that channel as the scenario in the error view.
pub fn ui(ui: &mut Ui, cx: &ViewCtx<'_>, state: &PlanState, out: &mut Changes) {
    let kind = cx.settings.radar.estimator;
    let above = |ui: &mut Ui, out: &mut Changes| {
        controls_ui(ui, &mut out.settings.radar);
        buttons_ui(ui, cx, state, out);
        if let Some(p) = state.plan() {
            summary_ui(ui, p, state, kind);
            ui.weak(t("Ellipses: linearised exact covariance around the noise-free estimate (solid: total; dashed: SVME; grey dotted: noise; 1σ and 2σ each); dots: Monte Carlo estimates at the cursor."));
        }
    };
    if cx.layout.single && !cx.embed() {
        // One plot at a time: it gets the room, the settings are one click away.
        egui::CollapsingHeader::new(t("Radar settings and the spreads at the cursor"))
            .default_open(false)
            .show(ui, |ui| above(ui, out));
    } else if !cx.embed() {
        above(ui, out);
    }
    if state.plan().is_none() {
        ui.label(t("No plan yet."));
        return;
    }
    legend_ui(ui, kind, &mut out.settings.hidden);
    let fit = style::Fit::of(state.generation(), cx.reset);
    if cx.layout.single {
        let shown = plot_selector(ui, cx, out);
        let avail = ui.available_size();
        let size = [avail.x, (avail.y - 8.0).max(160.0)];
        if shown == PlotKey::PlanZoom {
            zoom_plot(ui, &state.series, kind, fit, size);
        } else {
            overview_plot(ui, &state.series, kind, fit, size);
        }
        return;
    }
    let avail = ui.available_size();
    if layout::columns(avail.x) == 2 {
        let size = [avail.x / 2.0 - 8.0, (avail.y - 8.0).max(240.0)];
        ui.horizontal(|ui| {
            overview_plot(ui, &state.series, kind, fit, size);
            zoom_plot(ui, &state.series, kind, fit, size);
        });
    } else {
        let size = [avail.x - 4.0, (avail.y * 0.8).max(240.0)];
        egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| {
            overview_plot(ui, &state.series, kind, fit, size);
            zoom_plot(ui, &state.series, kind, fit, size);
        });
    }
}

/// The channel buttons, and why the plan is not computed or its scatter capped.
fn buttons_ui(ui: &mut Ui, cx: &ViewCtx<'_>, state: &PlanState, out: &mut Changes) {
    ui.horizontal_wrapped(|ui| {
        let radar = &cx.settings.radar.scenario;
        for (which, name, hint) in [
            (Which::Range, "Range channel in Error components", "The range channel as the paper's coordinate U (m)"),
            (
                Which::Azimuth,
                "Azimuth channel in Error components",
                "The azimuth channel as the paper's coordinate U (mrad)",
            ),
        ] {
            if ui.button(t(name)).on_hover_text(t(hint)).clicked() {
                let s = radar.channel_scenario(which);
                let m =
                    Message::new("Opened a radar channel as the scenario (its unit u: m or mrad)", vec![]).about(&s);
                out.settings.view = View::Errors;
                out.push(Action::UseScenario(Box::new(s), m));
            }
        }
        if let Some(e) = &state.error {
            ui.colored_label(ui.visuals().error_fg_color, fill("⚠ Not computed: {error}", &[("error", &e.text())]));
        }
        if let Some((runs, n)) = state.capped {
            let text = fill("⚠ scatter capped at {runs} runs ({n} revisits each)", &[("runs", &runs), ("n", &n)]);
            ui.colored_label(ui.visuals().warn_fg_color, text);
        }
    });
}

/// The exact and Monte Carlo spreads at the cursor, and the dynamic error.
fn summary_ui(ui: &mut Ui, p: &Plan, state: &PlanState, kind: EstimatorKind) {
    let e = &p.ellipse;
    let one = |v: f64| format!("{v:.1}");
    ui.horizontal_wrapped(|ui| {
        let (sx, sy, rho) = sd(&e.total);
        ui.label(fill(
            "At t = {t} s, {estimator}: exact total σx {sx} m, σy {sy} m, ρ {rho}",
            &[
                ("t", &one(e.t_s)),
                ("estimator", &t(style::short(kind))),
                ("sx", &one(sx)),
                ("sy", &one(sy)),
                ("rho", &format!("{rho:.2}")),
            ],
        ));
        if let Some((m, c)) = &state.scatter_stats {
            let (mx, my, mr) = sd(c);
            ui.separator();
            ui.label(fill(
                "Monte Carlo ({n} runs): σx {sx} m, σy {sy} m, ρ {rho}",
                &[("n", &p.scatter.len()), ("sx", &one(mx)), ("sy", &one(my)), ("rho", &format!("{mr:.2}"))],
            ));
            ui.separator();
            ui.label(fill(
                "mean − centre ({dx}, {dy}) m",
                &[("dx", &one(m[0] - e.centre[0])), ("dy", &one(m[1] - e.centre[1]))],
            ));
        }
        ui.separator();
        ui.label(fill(
            "dynamic error (centre − truth) ({dx}, {dy}) m",
            &[("dx", &one(e.centre[0] - e.truth[0])), ("dy", &one(e.centre[1] - e.truth[1]))],
        ));
    });
}

/// The whole picture in km: radar, true track, plots, estimated and Monte Carlo tracks.
fn overview_plot(ui: &mut Ui, ser: &PlanSeries, kind: EstimatorKind, fit: style::Fit, size: [f32; 2]) {
    let [x0, x1, y0, y1] = ser.overview_bounds;
    let plot = style::linear_grids(Plot::new("plan-overview"))
        .width(size[0])
        .height(size[1])
        .data_aspect(1.0)
        .default_x_bounds(x0, x1)
        .default_y_bounds(y0, y1)
        .x_axis_label(t("east (km)"))
        .y_axis_label(t("north (km)"))
        .label_formatter(|h| {
            let (name, p) = style::hovered(h);
            Some(fill(
                "{name}\neast {x} km\nnorth {y} km",
                &[("name", &name), ("x", &format!("{:.3}", p.x)), ("y", &format!("{:.3}", p.y))],
            ))
        });
    let ink = style::ink(ui.visuals().dark_mode);
    let col = style::colour(kind);
    let shown = fit.apply(ui, "plan-overview", plot).show(ui, |pu| {
        pu.add(Points::new(t("radar"), vec![[0.0, 0.0]]).shape(MarkerShape::Diamond).radius(7.0).color(ink));
        pu.add(Line::new(t("true track"), PlotPoints::Borrowed(&ser.truth)).color(ink).width(1.5));
        pu.add(
            Points::new(t("measured plots"), PlotPoints::Borrowed(&ser.plots)).color(style::MEASUREMENT).radius(1.5),
        );
        for track in &ser.faded {
            pu.add(Line::new(t("Monte Carlo tracks"), PlotPoints::Borrowed(track)).color(col.gamma_multiply(0.25)));
        }
        for (k, track) in &ser.tracks {
            pu.add(Line::new(t(style::short(*k)), PlotPoints::Borrowed(track)).color(style::colour(*k)).width(2.0));
        }
        pu.add(
            Points::new(t("cursor (truth)"), PlotPoints::Borrowed(&ser.cursor))
                .shape(MarkerShape::Cross)
                .radius(6.0)
                .color(ink),
        );
    });
    style::remember_bounds(ui, PlotKey::Plan, &shown);
}

/// The neighbourhood of the cursor in m from the ellipses' centre: the 1σ and 2σ
/// ellipses of each part, the Monte Carlo scatter, the truth.
fn zoom_plot(ui: &mut Ui, ser: &PlanSeries, kind: EstimatorKind, fit: style::Fit, size: [f32; 2]) {
    let half = ser.zoom_half;
    let plot = style::linear_grids(Plot::new("plan-zoom"))
        .width(size[0])
        .height(size[1])
        .data_aspect(1.0)
        .x_axis_label(t("east − centre (m)"))
        .y_axis_label(t("north − centre (m)"))
        .default_x_bounds(-half, half)
        .default_y_bounds(-half, half)
        .label_formatter(|h| {
            let (name, p) = style::hovered(h);
            Some(fill(
                "{name}\neast − centre {x} m\nnorth − centre {y} m",
                &[("name", &name), ("x", &format!("{:.2}", p.x)), ("y", &format!("{:.2}", p.y))],
            ))
        });
    let ui_dark = ui.visuals().dark_mode;
    let ink = style::ink(ui_dark);
    let col = style::colour(kind);
    let shown = fit.apply(ui, "plan-zoom", plot).show(ui, |pu| {
        pu.add(
            Points::new(t("Monte Carlo estimates"), PlotPoints::Borrowed(&ser.scatter))
                .color(col.gamma_multiply(0.6))
                .radius(1.8),
        );
        for ((name, part, k), pts) in ELLIPSES.iter().zip(&ser.ellipses) {
            let (c, ls) = match part {
                Part::Total => (col, LineStyle::Solid),
                Part::Svme => (style::svme_colour(ui_dark), LineStyle::dashed_loose()),
                Part::Noise => (style::MEASUREMENT, LineStyle::dotted_loose()),
            };
            // The 2σ ellipses fainter than the 1σ ones.
            let c = if *k > 1.0 { c.gamma_multiply(if *part == Part::Total { 0.7 } else { 0.6 }) } else { c };
            pu.add(Line::new(t(name), PlotPoints::Borrowed(pts)).color(c).style(ls).width(2.0));
        }
        pu.add(Points::new(t("noise-free estimate (centre)"), vec![[0.0, 0.0]]).radius(4.0).color(col));
        pu.add(
            Points::new(t("truth"), PlotPoints::Borrowed(&ser.truth_from_centre))
                .shape(MarkerShape::Cross)
                .radius(6.0)
                .color(ink),
        );
    });
    style::remember_bounds(ui, PlotKey::PlanZoom, &shown);
}

/// The legend of both plots, above them (it never covers data or the truth's cross).
fn legend_ui(ui: &mut Ui, kind: EstimatorKind, hidden: &mut Vec<EstimatorKind>) {
    let dark = ui.visuals().dark_mode;
    let (ink, col) = (style::ink(dark), style::colour(kind));
    let mut entries = vec![
        Entry::key("radar", ink, Sample::Marker(MarkerShape::Diamond)),
        Entry::key("true track", ink, Sample::Line(LineStyle::Solid, None)),
        Entry::key("measured plots", style::MEASUREMENT, Sample::Marker(MarkerShape::Circle)),
        Entry::key("truth", ink, Sample::Marker(MarkerShape::Cross)),
    ];
    // The plan always draws both estimated tracks: their entries do not toggle.
    entries.extend(
        [EstimatorKind::FixedSample, EstimatorKind::Recursive].map(|k| Entry { toggles: None, ..Entry::estimator(k) }),
    );
    entries.extend([
        Entry::key("Monte Carlo tracks", col.gamma_multiply(0.4), Sample::Line(LineStyle::Solid, None)),
        Entry::key("Monte Carlo estimates", col, Sample::Marker(MarkerShape::Circle)),
        Entry::key("total 1σ, 2σ", col, Sample::Line(LineStyle::Solid, None)),
        Entry::key("SVME 1σ, 2σ", style::svme_colour(dark), Sample::Line(LineStyle::dashed_loose(), None)),
        Entry::key("noise 1σ, 2σ", style::MEASUREMENT, Sample::Line(LineStyle::dotted_loose(), None)),
        Entry::key("noise-free estimate (centre)", col, Sample::Marker(MarkerShape::Circle)),
    ]);
    legend::strip(ui, &entries, hidden);
}
