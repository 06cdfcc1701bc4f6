//! The sweep view: a metric at the end of tracking over two scenario parameters, as a
//! heatmap with a colour bar, contour lines at the user's levels, the current scenario
//! marked, a hover readout, and a click that loads a grid point into the other views.

use egui::{Color32, ComboBox, DragValue, Ui};
use egui_plot::{HLine, Heatmap, Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points};

use super::i18n::{fill, scenario_error, t};
use super::settings::{Settings, SweepSettings};
use super::style;
use super::sweep_runner::SweepRunner;
use crate::analysis::contour::contour_lines;
use crate::analysis::sweep::{
    AxisProblem, AxisScale, Metric, SweepAxis, SweepError, SweepJob, SweepParam, SweepResult, SweepSpec,
};
use crate::estimate::EstimatorKind;
use crate::model::Scenario;

/// Most contour levels drawn at once.
const MAX_LEVELS: usize = 8;

/// The sweep's state between frames: the running job, the last result, its contours.
/// Errors are kept as they came and put into words when drawn, in the current language.
#[derive(Default)]
pub struct SweepState {
    runner: SweepRunner,
    result: Option<SweepResult>,
    started_for: Option<SweepSpec>,
    generation: u64,
    /// Why the sweep could not start.
    error: Option<SweepError>,
    /// Why some grid points stay blank.
    notice: Option<SweepError>,
    contours: Option<(String, u64, Vec<Contour>)>,
    grid: Option<Grid>,
    result_generation: u64,
    compute_ms: f64,
    started_at: Option<web_time::Instant>,
    /// The last sweep started was cancelled: the map is of the one before.
    cancelled: bool,
}

/// The last result in plot and colour coordinates, rebuilt only for a new result or a
/// change of colour scale (not every frame).
struct Grid {
    generation: u64,
    log_wanted: bool,
    /// Plot coordinates of the grid columns and rows.
    cx: Vec<f64>,
    cy: Vec<f64>,
    /// Colour coordinate of every cell (the value, or its log10), `NaN` where undefined.
    coords: Vec<f64>,
    /// Colour-scale range.
    lo: f64,
    hi: f64,
    /// The log scale is in use (it needs positive values).
    log: bool,
}

impl Grid {
    fn of(r: &SweepResult, generation: u64, log_wanted: bool) -> Self {
        let cx = r.xs.iter().map(|&v| r.spec.x.coord(v)).collect();
        let cy = r.ys.iter().map(|&v| r.spec.y.coord(v)).collect();
        // The log scale needs positive values; fall back to linear otherwise.
        let log = log_wanted && r.values.iter().any(|&v| v > 0.0);
        let coords: Vec<f64> = r.values.iter().map(|&v| colour_coord(v, log)).collect();
        let finite = coords.iter().copied().filter(|v| v.is_finite());
        let (mut lo, mut hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        if !(lo.is_finite() && hi.is_finite()) {
            (lo, hi) = (0.0, 1.0);
        }
        if hi - lo < 1e-12 * hi.abs().max(1e-300) {
            (lo, hi) = (lo - 0.5, hi + 0.5);
        }
        Self { generation, log_wanted, cx, cy, coords, lo, hi, log }
    }
}

struct Contour {
    level: f64,
    lines: Vec<Vec<[f64; 2]>>,
}

/// The sweep of these settings. Sweeping `Tn` moves the tracking time with it when the
/// scenario tracks over exactly one `Tn` (the paper's setting).
pub fn spec_of(settings: &Settings) -> SweepSpec {
    let sc = &settings.scenario;
    let sw = &settings.sweep;
    SweepSpec {
        base: sc.clone(),
        x: sw.x,
        y: sw.y,
        metric: sw.metric,
        estimator: sw.estimator,
        t_max_follows_tn: (sc.t_max_s - sc.tn_s).abs() <= 1e-9 * sc.tn_s,
    }
}

/// The spec with the swept parameters of the base set to fixed values: two specs with the
/// same key give the same grid (clicking a grid point then does not recompute).
fn key_of(spec: &SweepSpec) -> SweepSpec {
    SweepSpec { base: spec.scenario_at(spec.x.lo, spec.y.lo), ..spec.clone() }
}

impl SweepState {
    /// Counts the results received (the map refits when it changes).
    pub fn results_received(&self) -> u64 {
        self.result_generation
    }

    /// Starts a sweep when its description changed, and collects finished results.
    pub fn update(&mut self, settings: &Settings, ctx: &egui::Context) {
        let key = key_of(&spec_of(settings));
        if self.started_for.as_ref() != Some(&key) {
            self.started_for = Some(key.clone());
            self.runner.cancel();
            match SweepJob::new(key.clone()) {
                Ok(job) => {
                    self.error = None;
                    // Grid points outside the scenario's ranges stay blank; say why.
                    self.notice = key.validate().err();
                    self.generation += 1;
                    self.started_at = Some(web_time::Instant::now());
                    self.cancelled = false;
                    self.runner.start(job, self.generation);
                }
                Err(e) => self.error = Some(e),
            }
        }
        if let Some((generation, result)) = self.runner.poll(8.0) {
            if generation == self.generation {
                self.compute_ms = self.started_at.map_or(0.0, |t| t.elapsed().as_secs_f64() * 1e3);
                self.result = Some(result);
                self.result_generation += 1;
            }
        }
        if self.runner.is_running() {
            ctx.request_repaint();
        }
    }

    /// The last finished sweep.
    pub fn result(&self) -> Option<&SweepResult> {
        self.result.as_ref()
    }

    /// Is a sweep being computed?
    pub fn is_running(&self) -> bool {
        self.runner.is_running()
    }

    fn refresh_grid(&mut self, log_wanted: bool) {
        let fresh =
            self.grid.as_ref().is_some_and(|g| g.generation == self.result_generation && g.log_wanted == log_wanted);
        if !fresh {
            self.grid = self.result.as_ref().map(|r| Grid::of(r, self.result_generation, log_wanted));
        }
    }

    fn contours(&mut self, levels: &str) -> (&[Contour], Vec<String>) {
        let (values, bad) = parse_levels(levels);
        let fresh = self.contours.as_ref().is_some_and(|(l, g, _)| l == levels && *g == self.result_generation);
        if !fresh {
            let lines = match &self.result {
                Some(r) => {
                    let cx: Vec<f64> = r.xs.iter().map(|&v| r.spec.x.coord(v)).collect();
                    let cy: Vec<f64> = r.ys.iter().map(|&v| r.spec.y.coord(v)).collect();
                    values
                        .iter()
                        .map(|&level| Contour { level, lines: contour_lines(&cx, &cy, &r.values, level) })
                        .collect()
                }
                None => Vec::new(),
            };
            self.contours = Some((levels.to_owned(), self.result_generation, lines));
        }
        let c = self.contours.as_ref().map_or(&[][..], |(_, _, c)| c.as_slice());
        (c, bad)
    }
}

/// Parses the contour levels: numbers separated by commas, semicolons or spaces. Returns
/// the valid levels (at most [`MAX_LEVELS`]) and a message for each bad entry.
pub fn parse_levels(text: &str) -> (Vec<f64>, Vec<String>) {
    let mut levels = Vec::new();
    let mut bad = Vec::new();
    for token in text.split([',', ';', ' ']).map(str::trim).filter(|t| !t.is_empty()) {
        match token.parse::<f64>() {
            Ok(v) if v.is_finite() && levels.len() < MAX_LEVELS => levels.push(v),
            Ok(v) if v.is_finite() => {
                bad.push(fill("'{token}': at most {max} levels", &[("token", &token), ("max", &MAX_LEVELS)]));
            }
            _ => bad.push(fill("'{token}' is not a number", &[("token", &token)])),
        }
    }
    (levels, bad)
}

/// Draws the view; returns a scenario when the user clicked a grid point.
pub fn sweep_ui(ui: &mut Ui, settings: &mut Settings, state: &mut SweepState, fit: style::Fit) -> Option<Scenario> {
    controls_ui(ui, &mut settings.sweep);
    let levels_bad = state.contours(&settings.sweep.levels).1;
    ui.horizontal_wrapped(|ui| {
        if state.runner.is_running() {
            let (done, total) = state.runner.progress();
            ui.label(t("Computing:"));
            ui.add(egui::ProgressBar::new(done as f32 / total.max(1) as f32).desired_width(200.0).show_percentage());
            ui.label(fill("{done} / {total} grid points", &[("done", &done), ("total", &total)]));
            if ui.button(t("Cancel")).clicked() {
                state.runner.cancel();
                state.cancelled = true;
            }
            if state.result.is_some() {
                ui.colored_label(ui.visuals().warn_fg_color, t("updating…: the map shown is of the previous sweep"));
            }
        } else if state.cancelled && state.result.is_some() {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                t("Sweep cancelled: the map shown is of the previous sweep settings"),
            );
        } else if let Some(r) = &state.result {
            let ms = format!("{:.0}", state.compute_ms);
            ui.label(fill(
                "{nx} × {ny} grid points in {ms} ms",
                &[("nx", &r.xs.len()), ("ny", &r.ys.len()), ("ms", &ms)],
            ));
        }
        if let Some(e) = &state.error {
            let text = fill("⚠ Not computed: {error}", &[("error", &sweep_error_text(e))]);
            ui.colored_label(ui.visuals().error_fg_color, text);
        }
        if let Some(e) = &state.notice {
            let text = fill("⚠ blank grid points: {reason}", &[("reason", &sweep_error_text(e))]);
            ui.colored_label(ui.visuals().warn_fg_color, text);
        }
        for b in &levels_bad {
            ui.colored_label(ui.visuals().error_fg_color, fill("⚠ Contour levels: {problem}", &[("problem", b)]));
        }
    });
    ui.weak(t("Each grid point is the exact end-of-tracking value (no Monte Carlo). Click a grid point to load that scenario; the ring marks the current one."));
    state.refresh_grid(settings.sweep.log_colour);
    let (Some(result), Some(grid)) = (state.result.as_ref(), state.grid.as_ref()) else {
        ui.label(t("No sweep yet."));
        return None;
    };
    let contours = state.contours.as_ref().map_or(&[][..], |(_, _, c)| c.as_slice());
    draw(ui, settings, result, grid, contours, fit)
}

fn axis_ui(ui: &mut Ui, name: &str, axis: &mut SweepAxis) {
    ui.horizontal(|ui| {
        let label = ui.label(format!("{name}:"));
        ComboBox::from_id_salt(("sweep-param", name))
            .selected_text(t(axis.param.label()))
            .show_ui(ui, |ui| {
                for p in SweepParam::ALL {
                    let was = axis.param;
                    if ui.selectable_value(&mut axis.param, p, t(p.label())).changed() && was != p {
                        *axis = default_axis(p);
                    }
                }
            })
            .response
            .labelled_by(label.id);
        let from = ui.label(t("from"));
        ui.add(value_field(&mut axis.lo)).labelled_by(from.id);
        let to = ui.label(t("to"));
        ui.add(value_field(&mut axis.hi)).labelled_by(to.id);
        let scale = ui.label(t("scale"));
        ComboBox::from_id_salt(("sweep-scale", name))
            .selected_text(t(if axis.scale == AxisScale::Log { "log" } else { "linear" }))
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut axis.scale, AxisScale::Linear, t("linear"));
                ui.selectable_value(&mut axis.scale, AxisScale::Log, t("log"));
            })
            .response
            .labelled_by(scale.id);
        let points = ui.label(t("points"));
        ui.add(DragValue::new(&mut axis.n).range(2..=400)).labelled_by(points.id);
    });
}

/// A typed number (no dragging: ranges span decades), shown with about four digits.
fn value_field(v: &mut f64) -> DragValue<'_> {
    DragValue::new(v).speed(0.0).range(-1e12..=1e12).custom_formatter(|x, _| style::format_value(x))
}

/// A sensible range for a parameter just chosen for an axis.
fn default_axis(param: SweepParam) -> SweepAxis {
    let (lo, hi, scale) = match param {
        SweepParam::Tn => (10.0, 600.0, AxisScale::Log),
        SweepParam::SigmaAm => (0.1, 10.0, AxisScale::Log),
        SweepParam::Rate => (0.5, 50.0, AxisScale::Log),
        SweepParam::Noise => (0.01, 3.0, AxisScale::Log),
        SweepParam::TMax => (10.0, 600.0, AxisScale::Log),
        SweepParam::Q => (1e-6, 1.0, AxisScale::Log),
        SweepParam::NMax => (10.0, 1000.0, AxisScale::Log),
        SweepParam::CalRate => (0.01, 1.0, AxisScale::Log),
        SweepParam::CalNoise => (0.01, 1.0, AxisScale::Log),
    };
    SweepAxis { param, lo, hi, scale, n: 30 }
}

fn controls_ui(ui: &mut Ui, sw: &mut SweepSettings) {
    axis_ui(ui, "x", &mut sw.x);
    axis_ui(ui, "y", &mut sw.y);
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(t("Metric"));
        ComboBox::from_id_salt("sweep-metric")
            .selected_text(t(sw.metric.label()))
            .width(300.0)
            .show_ui(ui, |ui| {
                for m in Metric::ALL {
                    ui.selectable_value(&mut sw.metric, m, t(m.label()));
                }
            })
            .response
            .labelled_by(label.id);
        let est = ui.label(t("of"));
        ui.add_enabled_ui(!sw.metric.is_comparison(), |ui| {
            ComboBox::from_id_salt("sweep-estimator")
                .selected_text(t(style::short(sw.estimator)))
                .show_ui(ui, |ui| {
                    for k in EstimatorKind::ALL {
                        ui.selectable_value(&mut sw.estimator, k, t(k.label()));
                    }
                })
                .response
                .labelled_by(est.id)
                .on_disabled_hover_text(t(
                    "The comparison metrics always compare the plain and the bias-augmented Kalman filters",
                ));
        });
        let lv = ui.label(fill("Contour levels ({unit})", &[("unit", &unit_text(sw.metric))]));
        ui.add(egui::TextEdit::singleline(&mut sw.levels).desired_width(120.0))
            .labelled_by(lv.id)
            .on_hover_text(t("Numbers separated by commas, in the metric's unit"));
        ui.checkbox(&mut sw.log_colour, t("Log colour scale"));
    });
}

/// The metric's unit in the current language, or "no unit".
fn unit_text(m: Metric) -> &'static str {
    match m.unit() {
        "" => t("no unit"),
        u => t(u),
    }
}

/// The metric's unit in the current language, empty for a plain number.
fn unit_of(m: Metric) -> &'static str {
    match m.unit() {
        "" => "",
        u => t(u),
    }
}

/// An axis problem in the current language (a parameter is named by its label).
fn axis_problem(p: &AxisProblem) -> String {
    match p {
        AxisProblem::Form(text) => t(text).to_owned(),
        AxisProblem::NotFinite => t("the range must be finite numbers").to_owned(),
        AxisProblem::Reversed { lo, hi } => fill("range {lo}..{hi}: lo must be below hi", &[("lo", lo), ("hi", hi)]),
        AxisProblem::LogNonPositive { lo, hi } => {
            fill("range {lo}..{hi}: a log axis needs lo > 0", &[("lo", lo), ("hi", hi)])
        }
        AxisProblem::Points { n, max } => fill("{n} points: must be between 2 and {max}", &[("n", n), ("max", max)]),
        AxisProblem::TooManyCells { nx, ny, max } => {
            fill("{nx} × {ny} points: at most {max} grid points", &[("nx", nx), ("ny", ny), ("max", max)])
        }
        AxisProblem::SameParam(param) => {
            fill("sweeps {param} like x: choose two different parameters", &[("param", &t(param.label()))])
        }
    }
}

/// A sweep error in the current language: axis names, grid points and fields keep their
/// code names.
fn sweep_error_text(e: &SweepError) -> String {
    match e {
        SweepError::Axis { axis, problem } => format!("{axis}: {}", axis_problem(problem)),
        SweepError::Cell { at, error } => fill("at {at}: {error}", &[("at", at), ("error", &scenario_error(error))]),
    }
}

/// Viridis, sampled at 9 points (matplotlib's table).
const VIRIDIS: [[u8; 3]; 9] = [
    [68, 1, 84],
    [71, 44, 122],
    [59, 81, 139],
    [44, 113, 142],
    [33, 144, 141],
    [39, 173, 129],
    [92, 200, 99],
    [170, 220, 50],
    [253, 231, 37],
];

/// The colour of a fraction `f` in `[0, 1]` of the colour scale.
fn viridis(f: f64) -> Color32 {
    let f = f.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let i = (f.floor() as usize).min(VIRIDIS.len() - 2);
    let t = f - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * t).round() as u8;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    Color32::from_rgb(mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2]))
}

/// Colour-scale coordinate of a value: the value, or its logarithm (`NaN` if not positive).
fn colour_coord(v: f64, log: bool) -> f64 {
    if !log {
        v
    } else if v > 0.0 {
        v.log10()
    } else {
        f64::NAN
    }
}

fn draw(
    ui: &mut Ui,
    settings: &mut Settings,
    r: &SweepResult,
    grid: &Grid,
    contours: &[Contour],
    fit: style::Fit,
) -> Option<Scenario> {
    let spec = &r.spec;
    let (nx, ny) = (r.xs.len(), r.ys.len());
    let (cx, cy) = (&grid.cx, &grid.cy);
    let dx = (cx[nx - 1] - cx[0]) / (nx - 1) as f64;
    let dy = (cy[ny - 1] - cy[0]) / (ny - 1) as f64;
    let (log, coords, c_lo, c_hi) = (grid.log, &grid.coords, grid.lo, grid.hi);
    let map = move |c: f64| if c.is_finite() { viridis((c - c_lo) / (c_hi - c_lo)) } else { Color32::from_gray(110) };
    let metric = spec.metric;
    let unit = unit_of(metric);
    let (x_axis, y_axis) = (spec.x, spec.y);
    let label_of = |a: &SweepAxis| {
        if a.scale == AxisScale::Log {
            fill("{label} — log scale", &[("label", &t(a.param.label()))])
        } else {
            t(a.param.label()).to_owned()
        }
    };
    let cell_at = |p: PlotPoint| -> Option<(usize, usize)> {
        let ix = ((p.x - cx[0]) / dx).round();
        let iy = ((p.y - cy[0]) / dy).round();
        ((0.0..nx as f64).contains(&ix) && (0.0..ny as f64).contains(&iy)).then_some((ix as usize, iy as usize))
    };
    let hover = |h: &egui_plot::HoverPosition<'_>| {
        let (name, p) = style::hovered(h);
        let (ix, iy) = cell_at(p)?;
        let head = if name.is_empty() { String::new() } else { format!("{name}\n") };
        Some(format!(
            "{head}{} = {}\n{} = {}\n{} = {} {unit}",
            t(x_axis.param.label()),
            style::format_value(r.xs[ix]),
            t(y_axis.param.label()),
            style::format_value(r.ys[iy]),
            t(metric.name()),
            style::format_value(r.get(ix, iy)),
        ))
    };
    let axis_fmt = |a: SweepAxis| {
        move |m: egui_plot::GridMark, _: &std::ops::RangeInclusive<f64>| match a.scale {
            AxisScale::Log => style::format_pow10(m.value),
            AxisScale::Linear => style::format_value(m.value),
        }
    };
    let dark = ui.visuals().dark_mode;
    let avail = ui.available_size();
    let bar_w = 130.0;
    let plot_w = (avail.x - bar_w - 12.0).max(200.0);
    let plot_h = (avail.y - 8.0).max(200.0);
    let marker =
        [x_axis.coord(x_axis.param.get(&settings.scenario)), y_axis.coord(y_axis.param.get(&settings.scenario))];
    let mut clicked = None;
    ui.horizontal(|ui| {
        let mut plot = Plot::new("sweep-map")
            .width(plot_w)
            .height(plot_h)
            .x_axis_label(label_of(&x_axis))
            .y_axis_label(label_of(&y_axis))
            .x_axis_formatter(axis_fmt(x_axis))
            .y_axis_formatter(axis_fmt(y_axis))
            .label_formatter(hover)
            .allow_double_click_reset(true);
        plot = if x_axis.scale == AxisScale::Log {
            plot.x_grid_spacer(style::log_grid)
        } else {
            plot.x_grid_spacer(style::nice_grid(62.0))
        };
        plot = if y_axis.scale == AxisScale::Log {
            plot.y_grid_spacer(style::log_grid)
        } else {
            plot.y_grid_spacer(style::nice_grid(22.0))
        };
        plot = fit.apply(ui, "sweep-map", plot);
        let resp = plot.show(ui, |pu| {
            let heat = Heatmap::new(coords.clone(), nx)
                .at(PlotPoint::new(cx[0] - dx / 2.0, cy[0] - dy / 2.0))
                .tile_size(dx as f32, dy as f32)
                .show_labels(false)
                .formatter(Box::new(|_| String::new()))
                .custom_mapping(Box::new(map));
            pu.add(heat);
            for (i, c) in contours.iter().enumerate() {
                let name = contour_name(metric, c.level, unit);
                for line in &c.lines {
                    let pts: Vec<[f64; 2]> = line.clone();
                    pu.add(
                        Line::new(name.clone(), PlotPoints::from(pts))
                            .color(Color32::WHITE)
                            .width(2.5)
                            .style(CONTOUR_STYLES[i % CONTOUR_STYLES.len()]),
                    );
                }
            }
            if marker.iter().all(|v| v.is_finite()) {
                pu.add(
                    Points::new(t("current scenario"), vec![marker])
                        .shape(MarkerShape::Circle)
                        .filled(false)
                        .radius(8.0)
                        .color(Color32::from_rgb(0xff, 0x30, 0x30)),
                );
            }
            pu.pointer_coordinate()
        });
        if resp.response.clicked() {
            if let Some((ix, iy)) = resp.inner.and_then(cell_at) {
                clicked = Some(spec.scenario_at(r.xs[ix], r.ys[iy]));
            }
        }
        ui.vertical(|ui| {
            let legend_h = 22.0 * contours.len() as f32;
            colour_bar(ui, metric, log, c_lo, c_hi, contours, bar_w, plot_h - legend_h);
            contour_legend_ui(ui, metric, unit, contours, dark);
        });
    });
    clicked
}

/// The line styles of the contour levels, in order.
const CONTOUR_STYLES: [LineStyle; 3] =
    [LineStyle::Solid, LineStyle::Dashed { length: 10.0 }, LineStyle::Dotted { spacing: 8.0 }];

/// A contour level's name: the metric's label, the level and its unit.
fn contour_name(metric: Metric, level: f64, unit: &str) -> String {
    format!("{} = {} {unit}", t(metric.label()), style::format_value(level)).trim_end().to_owned()
}

/// The contour levels' legend, outside the map: each level's line style and name (and
/// whether the map reaches it).
fn contour_legend_ui(ui: &mut Ui, metric: Metric, unit: &str, contours: &[Contour], dark: bool) {
    let ink = if dark { Color32::WHITE } else { Color32::BLACK };
    for (i, c) in contours.iter().enumerate() {
        ui.horizontal(|ui| {
            style::pattern_sample(ui, CONTOUR_STYLES[i % CONTOUR_STYLES.len()], ink);
            let name = contour_name(metric, c.level, unit);
            let name = if c.lines.is_empty() { fill("{name} (not reached)", &[("name", &name)]) } else { name };
            ui.small(name);
        });
    }
}

#[allow(clippy::too_many_arguments)]
fn colour_bar(ui: &mut Ui, metric: Metric, log: bool, lo: f64, hi: f64, contours: &[Contour], w: f32, h: f32) {
    const STEPS: usize = 128;
    let values: Vec<f64> = (0..STEPS).map(|i| lo + (hi - lo) * (i as f64 + 0.5) / STEPS as f64).collect();
    let fmt = move |m: egui_plot::GridMark, _: &std::ops::RangeInclusive<f64>| {
        if log { style::format_pow10(m.value) } else { style::format_value(m.value) }
    };
    let title = if log {
        fill("{label} — log scale", &[("label", &t(metric.label()))])
    } else {
        t(metric.label()).to_owned()
    };
    let unit = unit_of(metric);
    // The bar cannot be zoomed: refit it every frame, so it always spans the map's range.
    let mut bar = Plot::new("sweep-colour-bar").reset();
    bar = if log { bar.y_grid_spacer(style::log_grid) } else { bar.y_grid_spacer(style::nice_grid(22.0)) };
    bar.width(w)
        .height(h)
        .show_x(false)
        .show_axes([false, true])
        .show_grid(false)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .default_x_bounds(0.0, 1.0)
        .default_y_bounds(lo, hi)
        .y_axis_formatter(fmt)
        .y_axis_label(title)
        .label_formatter(move |hp| {
            let (_, p) = style::hovered(hp);
            let v = if log { 10f64.powf(p.y) } else { p.y };
            Some(format!("{} {unit}", style::format_value(v)))
        })
        .show(ui, |pu| {
            let map = move |c: f64| viridis((c - lo) / (hi - lo));
            pu.add(
                Heatmap::new(values, 1)
                    .at(PlotPoint::new(0.0, lo))
                    .tile_size(1.0, ((hi - lo) / STEPS as f64) as f32)
                    .show_labels(false)
                    .formatter(Box::new(|_| String::new()))
                    .custom_mapping(Box::new(map)),
            );
            for c in contours {
                let y = colour_coord(c.level, log);
                if y.is_finite() {
                    pu.add(HLine::new("", y).color(Color32::WHITE).width(2.0));
                }
            }
        });
}
