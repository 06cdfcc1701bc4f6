//! The plan view: a radar at the origin, the target's true track, the measured plots, the
//! fixed-sample and recursive estimated tracks, faded Monte Carlo tracks, and at the time
//! cursor the 1σ/2σ error ellipses (SVME, noise, total) with the Monte Carlo scatter.
//! Left: the whole picture in km; right: the neighbourhood of the cursor in m.

use egui::{ComboBox, DragValue, Slider, Ui};
use egui_plot::{Corner, Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points};

use super::controls::model_label;
use super::i18n::{fill, scenario_error, t};
use super::settings::{RadarSettings, Settings, View};
use super::style;
use crate::estimate::EstimatorKind;
use crate::estimate::filter::Sym2;
use crate::model::{Scenario, ScenarioError, SvmeModel};
use crate::radar::plan::{Plan, ellipse, plan};
use crate::radar::{Channel, Which};

/// Most Monte Carlo run × revisit steps of the scatter computed in one frame.
const MAX_PLAN_STEPS: usize = 2_000_000;
/// Faded Monte Carlo tracks drawn.
const FADED: usize = 8;
/// Most revisits the plan view computes (the CLI computes any size).
const MAX_PLAN_REVISITS: usize = 20_000;

/// Why the plan was not computed (put into words when drawn, in the current language).
enum PlanError {
    /// A radar parameter is out of range.
    Invalid(ScenarioError),
    /// More revisits than the view computes.
    TooManyRevisits(usize),
}

/// The plan computed for the current radar settings.
#[derive(Default)]
pub struct PlanState {
    computed_for: Option<RadarSettings>,
    plan: Option<Plan>,
    /// Mean and sample covariance of the plan's Monte Carlo scatter, m and m².
    scatter_stats: Option<([f64; 2], Sym2)>,
    error: Option<PlanError>,
    /// The scatter was capped: the runs computed and the revisits of each.
    capped: Option<(usize, usize)>,
    /// The plan's plot points.
    series: PlanSeries,
    /// Counts new plans: the plots refit when it changes.
    generation: u64,
}

/// The ellipses of the zoom, in drawing order: (legend name, which covariance, k σ).
const ELLIPSES: [(&str, Part, f64); 6] = [
    ("total 1σ", Part::Total, 1.0),
    ("total 2σ", Part::Total, 2.0),
    ("SVME 1σ", Part::Svme, 1.0),
    ("SVME 2σ", Part::Svme, 2.0),
    ("noise 1σ", Part::Noise, 1.0),
    ("noise 2σ", Part::Noise, 2.0),
];

/// Which part of the error an ellipse shows.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Part {
    Total,
    Svme,
    Noise,
}

/// The plan's plot points, built once per plan: km for the overview, m from the
/// ellipses' centre for the zoom.
#[derive(Default)]
struct PlanSeries {
    truth: Vec<PlotPoint>,
    plots: Vec<PlotPoint>,
    faded: Vec<Vec<PlotPoint>>,
    tracks: Vec<(EstimatorKind, Vec<PlotPoint>)>,
    cursor: Vec<PlotPoint>,
    scatter: Vec<PlotPoint>,
    truth_from_centre: Vec<PlotPoint>,
    /// In [`ELLIPSES`] order.
    ellipses: Vec<Vec<PlotPoint>>,
}

impl PlanSeries {
    fn of(p: &Plan) -> Self {
        let km = |q: &[[f64; 2]]| q.iter().map(|q| PlotPoint::new(q[0] / 1e3, q[1] / 1e3)).collect::<Vec<_>>();
        let e = &p.ellipse;
        let rel = |q: &[f64; 2]| PlotPoint::new(q[0] - e.centre[0], q[1] - e.centre[1]);
        let ellipses = ELLIPSES
            .iter()
            .map(|&(_, part, k)| {
                let cov = match part {
                    Part::Total => &e.total,
                    Part::Svme => &e.svme,
                    Part::Noise => &e.noise,
                };
                ellipse([0.0, 0.0], cov, k, 96).into_iter().map(|q| PlotPoint::new(q[0], q[1])).collect()
            })
            .collect();
        Self {
            truth: km(&p.truth),
            plots: km(&p.plots),
            faded: p.faded.iter().map(|f| km(f)).collect(),
            tracks: p.tracks.iter().map(|(k, tr)| (*k, km(tr))).collect(),
            cursor: km(&[e.truth]),
            scatter: p.scatter.iter().map(rel).collect(),
            truth_from_centre: vec![rel(&e.truth)],
            ellipses,
        }
    }
}

impl PlanState {
    /// Counts the plans computed (the plots refit when it changes).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Recomputes when the radar settings changed; an invalid scenario keeps the last plan.
    pub fn update(&mut self, rs: &RadarSettings) {
        if self.computed_for.as_ref() == Some(rs) {
            return;
        }
        self.computed_for = Some(rs.clone());
        if let Err(e) = rs.scenario.validate() {
            self.error = Some(PlanError::Invalid(e));
            return;
        }
        let n = rs.scenario.n_samples();
        if n > MAX_PLAN_REVISITS {
            self.error = Some(PlanError::TooManyRevisits(n));
            return;
        }
        self.error = None;
        let runs = rs.runs.min(MAX_PLAN_STEPS / n.max(1));
        self.capped = (runs < rs.runs).then_some((runs, n));
        let kinds = [EstimatorKind::FixedSample, EstimatorKind::Recursive];
        let p = plan(&rs.scenario, &kinds, rs.ellipse_kind, rs.cursor_s, FADED, runs);
        self.scatter_stats = sample_cov(&p.scatter);
        self.series = PlanSeries::of(&p);
        self.generation += 1;
        self.plan = Some(p);
    }

    /// The last plan computed.
    pub fn plan(&self) -> Option<&Plan> {
        self.plan.as_ref()
    }
}

impl PlanError {
    fn text(&self) -> String {
        match self {
            Self::Invalid(e) => scenario_error(e),
            Self::TooManyRevisits(n) => fill(
                "rate_hz × t_max_s = {n} revisits: the plan view computes at most {max} (svme-lab plan computes any size)",
                &[("n", n), ("max", &MAX_PLAN_REVISITS)],
            ),
        }
    }
}

/// A channel's controls; `name` and `unit` are English (shown through the table).
fn channel_ui(ui: &mut Ui, name: &str, unit: &str, c: &mut Channel) {
    let unit = t(unit);
    ui.horizontal_wrapped(|ui| {
        ui.strong(t(name));
        let m = ui.label(t("SVME"));
        ComboBox::from_id_salt(("plan-model", name))
            .selected_text(t(model_label(c.svme)))
            .show_ui(ui, |ui| {
                for s in SvmeModel::ALL {
                    ui.selectable_value(&mut c.svme, s, t(model_label(s)));
                }
            })
            .response
            .labelled_by(m.id);
        let tn = ui.label(t("Tn (s)"));
        ui.add(DragValue::new(&mut c.tn_s).range(1.0..=36_000.0).speed(1.0)).labelled_by(tn.id);
        let am = ui.label(fill("σ_am ({unit})", &[("unit", &unit)]));
        ui.add(DragValue::new(&mut c.sigma_am).range(0.0..=1e5).speed(0.1)).labelled_by(am.id);
        let n = ui.label(fill("σ_n ({unit})", &[("unit", &unit)]));
        ui.add(DragValue::new(&mut c.sigma_n).range(0.0..=1e5).speed(0.1)).labelled_by(n.id);
    });
}

fn controls_ui(ui: &mut Ui, r: &mut RadarSettings) {
    let s = &mut r.scenario;
    ui.horizontal_wrapped(|ui| {
        ui.strong(t("Target"));
        let mut km = [s.x0_m / 1e3, s.y0_m / 1e3];
        let x = ui.label(t("start east (km)"));
        if ui.add(DragValue::new(&mut km[0]).range(-1e4..=1e4).speed(0.1)).labelled_by(x.id).changed() {
            s.x0_m = km[0] * 1e3;
        }
        let y = ui.label(t("north (km)"));
        if ui.add(DragValue::new(&mut km[1]).range(-1e4..=1e4).speed(0.1)).labelled_by(y.id).changed() {
            s.y0_m = km[1] * 1e3;
        }
        let h = ui.label(t("heading (° from north)"));
        ui.add(DragValue::new(&mut s.heading_deg).range(-360.0..=360.0).speed(1.0)).labelled_by(h.id);
        let v = ui.label(t("speed (m/s)"));
        ui.add(DragValue::new(&mut s.speed_mps).range(0.0..=1e4).speed(1.0)).labelled_by(v.id);
        let rate = ui.label(t("revisit rate (Hz)"));
        ui.add(DragValue::new(&mut s.rate_hz).range(0.01..=100.0).speed(0.01)).labelled_by(rate.id);
        let t = ui.label(t("tracking time (s)"));
        ui.add(DragValue::new(&mut s.t_max_s).range(1.0..=3600.0).speed(1.0)).labelled_by(t.id);
    });
    channel_ui(ui, "Range", "m", &mut s.range);
    channel_ui(ui, "Azimuth", "mrad", &mut s.azimuth);
    ui.horizontal_wrapped(|ui| {
        let e = ui.label(t("Ellipses of"));
        ComboBox::from_id_salt("plan-estimator")
            .selected_text(t(style::short(r.ellipse_kind)))
            .show_ui(ui, |ui| {
                for k in [
                    EstimatorKind::FixedSample,
                    EstimatorKind::Recursive,
                    EstimatorKind::Augmented,
                    EstimatorKind::Consider,
                ] {
                    ui.selectable_value(&mut r.ellipse_kind, k, t(k.label()));
                }
            })
            .response
            .labelled_by(e.id);
        let t_max = r.scenario.t_max_s.max(1.0);
        ui.add(Slider::new(&mut r.cursor_s, 0.0..=t_max).text(t("cursor (s)")));
        let runs = ui.label(t("Monte Carlo runs"));
        ui.add(DragValue::new(&mut r.runs).range(0..=5000)).labelled_by(runs.id);
    });
}

fn sd(p: &Sym2) -> (f64, f64, f64) {
    let (sx, sy) = (p.p11.max(0.0).sqrt(), p.p22.max(0.0).sqrt());
    (sx, sy, if sx > 0.0 && sy > 0.0 { p.p12 / (sx * sy) } else { 0.0 })
}

fn sample_cov(pts: &[[f64; 2]]) -> Option<([f64; 2], Sym2)> {
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let m = [pts.iter().map(|p| p[0]).sum::<f64>() / n, pts.iter().map(|p| p[1]).sum::<f64>() / n];
    let mut c = Sym2::default();
    for p in pts {
        let (dx, dy) = (p[0] - m[0], p[1] - m[1]);
        c.p11 += dx * dx / (n - 1.0);
        c.p12 += dx * dy / (n - 1.0);
        c.p22 += dy * dy / (n - 1.0);
    }
    Some((m, c))
}

/// Draws the view; returns a scenario to open in the error view (a channel's).
pub fn plan_ui(ui: &mut Ui, settings: &mut Settings, state: &mut PlanState, fit: style::Fit) -> Option<Scenario> {
    controls_ui(ui, &mut settings.radar);
    let mut open = None;
    ui.horizontal_wrapped(|ui| {
        if ui
            .button(t("Range channel in Error components"))
            .on_hover_text(t("The range channel as the paper's coordinate U (m)"))
            .clicked()
        {
            open = Some(settings.radar.scenario.channel_scenario(Which::Range));
        }
        if ui
            .button(t("Azimuth channel in Error components"))
            .on_hover_text(t("The azimuth channel as the paper's coordinate U (mrad)"))
            .clicked()
        {
            open = Some(settings.radar.scenario.channel_scenario(Which::Azimuth));
        }
        if let Some(e) = &state.error {
            ui.colored_label(ui.visuals().error_fg_color, fill("⚠ Not computed: {error}", &[("error", &e.text())]));
        }
        if let Some((runs, n)) = state.capped {
            let text = fill("⚠ scatter capped at {runs} runs ({n} revisits each)", &[("runs", &runs), ("n", &n)]);
            ui.colored_label(ui.visuals().warn_fg_color, text);
        }
    });
    if open.is_some() {
        settings.view = View::Errors;
        return open;
    }
    let Some(p) = state.plan.as_ref() else {
        ui.label(t("No plan yet."));
        return None;
    };
    let ser = &state.series;
    let e = &p.ellipse;
    let kind = settings.radar.ellipse_kind;
    let col = style::colour(kind);
    ui.horizontal_wrapped(|ui| {
        let (sx, sy, rho) = sd(&e.total);
        ui.label(fill(
            "At t = {t} s, {estimator}: exact total σx {sx} m, σy {sy} m, ρ {rho}",
            &[
                ("t", &format!("{:.1}", e.t_s)),
                ("estimator", &t(style::short(kind))),
                ("sx", &format!("{sx:.1}")),
                ("sy", &format!("{sy:.1}")),
                ("rho", &format!("{rho:.2}")),
            ],
        ));
        if let Some((m, c)) = &state.scatter_stats {
            let (mx, my, mr) = sd(c);
            ui.separator();
            ui.label(fill(
                "Monte Carlo ({n} runs): σx {sx} m, σy {sy} m, ρ {rho}",
                &[
                    ("n", &p.scatter.len()),
                    ("sx", &format!("{mx:.1}")),
                    ("sy", &format!("{my:.1}")),
                    ("rho", &format!("{mr:.2}")),
                ],
            ));
            ui.separator();
            ui.label(fill(
                "mean − centre ({dx}, {dy}) m",
                &[("dx", &format!("{:.1}", m[0] - e.centre[0])), ("dy", &format!("{:.1}", m[1] - e.centre[1]))],
            ));
        }
        ui.separator();
        ui.label(fill(
            "dynamic error (centre − truth) ({dx}, {dy}) m",
            &[("dx", &format!("{:.1}", e.centre[0] - e.truth[0])), ("dy", &format!("{:.1}", e.centre[1] - e.truth[1]))],
        ));
    });
    ui.weak(t("Ellipses: linearised exact covariance around the noise-free estimate (solid: total; pink dashed: SVME; grey dotted: noise; 1σ and 2σ each); dots: Monte Carlo estimates at the cursor."));
    let avail = ui.available_size();
    let w = (avail.x / 2.0 - 8.0).max(240.0);
    let h = (avail.y - 8.0).max(240.0);
    let dark = ui.visuals().dark_mode;
    ui.horizontal(|ui| {
        // The track, not the empty space between it and a distant radar.
        let [x0, x1, y0, y1] =
            bounds_of(ser.truth.iter().chain(&ser.plots).chain(ser.tracks.iter().flat_map(|(_, t)| t)));
        let mut overview = style::linear_grids(Plot::new("plan-overview"))
            .width(w)
            .height(h)
            .data_aspect(1.0)
            .default_x_bounds(x0, x1)
            .default_y_bounds(y0, y1)
            .legend(style::legend(Corner::LeftTop))
            .x_axis_label(t("east (km)"))
            .y_axis_label(t("north (km)"))
            .label_formatter(|h| {
                let (name, p) = style::hovered(h);
                Some(fill(
                    "{name}\neast {x} km\nnorth {y} km",
                    &[("name", &name), ("x", &format!("{:.3}", p.x)), ("y", &format!("{:.3}", p.y))],
                ))
            });
        overview = fit.apply(ui, "plan-overview", overview);
        overview.show(ui, |pu| {
            pu.add(
                Points::new(t("radar"), vec![[0.0, 0.0]])
                    .shape(MarkerShape::Diamond)
                    .radius(7.0)
                    .color(style::ink(dark)),
            );
            pu.add(Line::new(t("true track"), PlotPoints::Borrowed(&ser.truth)).color(style::ink(dark)).width(1.5));
            pu.add(
                Points::new(t("measured plots"), PlotPoints::Borrowed(&ser.plots))
                    .color(style::MEASUREMENT)
                    .radius(1.5),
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
                    .color(style::ink(dark)),
            );
        });
        let (sx, sy, _) = sd(&e.total);
        // Around the ellipses, and wide enough that the truth (off the centre by the
        // dynamic error) is always inside.
        let truth_off = ser.truth_from_centre.first().map_or(0.0, |p| p.x.abs().max(p.y.abs()));
        let half = (3.0 * sx.max(sy)).max(1.15 * truth_off).max(1e-3);
        let mut zoom = style::linear_grids(Plot::new("plan-zoom"))
            .width(w)
            .height(h)
            .data_aspect(1.0)
            .legend(style::legend(Corner::LeftTop))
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
        zoom = fit.apply(ui, "plan-zoom", zoom);
        zoom.show(ui, |pu| {
            pu.add(
                Points::new(t("Monte Carlo estimates"), PlotPoints::Borrowed(&ser.scatter))
                    .color(col.gamma_multiply(0.6))
                    .radius(1.8),
            );
            for ((name, part, k), pts) in ELLIPSES.iter().zip(&ser.ellipses) {
                let (c, ls) = match part {
                    Part::Total => (col, LineStyle::Solid),
                    Part::Svme => (style::SVME, LineStyle::dashed_loose()),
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
                    .color(style::ink(dark)),
            );
        });
    });
    None
}

/// `[x_min, x_max, y_min, y_max]` of the points with an 8 % margin (a unit square if none).
fn bounds_of<'a>(points: impl Iterator<Item = &'a PlotPoint>) -> [f64; 4] {
    let mut b = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
    for p in points.filter(|p| p.x.is_finite() && p.y.is_finite()) {
        b = [b[0].min(p.x), b[1].max(p.x), b[2].min(p.y), b[3].max(p.y)];
    }
    if !b.iter().all(|v| v.is_finite()) {
        return [-1.0, 1.0, -1.0, 1.0];
    }
    let m = 0.08 * (b[1] - b[0]).max(b[3] - b[2]).max(1e-3);
    [b[0] - m, b[1] + m, b[2] - m, b[3] + m]
}
