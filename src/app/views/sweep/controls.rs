//! The sweep's own controls above the map, and its texts in the current language.

use egui::{ComboBox, DragValue, Ui};

use crate::analysis::sweep::{AxisProblem, AxisScale, Metric, SweepAxis, SweepError, SweepParam};
use crate::app::i18n::{fill, scenario_error, t};
use crate::app::settings::SweepSettings;
use crate::app::style;
use crate::estimate::EstimatorKind;
use crate::model::Scenario;

/// One axis: its parameter, range, scale and points.
/// One axis: its parameter, range, scale and points.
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

/// The axes, the metric, the estimator, the contour levels and the colour scale.
pub(super) fn controls_ui(ui: &mut Ui, settings: &mut SweepSettings, scenario: &Scenario) {
    let names: Vec<String> = scenario.sources().into_iter().map(|s| s.name).collect();
    let sw = &mut settings.study;
    axis_ui(ui, "x", &mut sw.x);
    axis_ui(ui, "y", &mut sw.y);
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(t("Metric"));
        ComboBox::from_id_salt("sweep-metric")
            .selected_text(metric_text(sw.metric, &names))
            .width(300.0)
            .show_ui(ui, |ui| {
                for m in Metric::ALL {
                    ui.selectable_value(&mut sw.metric, m, t(m.label()));
                }
                for i in 0..names.len().min(usize::from(u16::MAX)) {
                    for m in [Metric::SourceSharePos(i as u16), Metric::SourceShareVel(i as u16)] {
                        ui.selectable_value(&mut sw.metric, m, metric_text(m, &names));
                    }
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
        levels_ui(ui, lv.id, &mut sw.levels);
        ui.checkbox(&mut settings.log_colour, t("Log colour scale"));
    });
    let id = levels_id();
    for b in ui.data(|d| d.get_temp::<LevelsEdit>(id)).map(|e| e.bad).unwrap_or_default() {
        ui.colored_label(ui.visuals().error_fg_color, fill("⚠ Contour levels: {problem}", &[("problem", &b)]));
    }
}

/// The contour levels' text while it is edited, and what was wrong with it.
#[derive(Clone, Debug, Default)]
struct LevelsEdit {
    text: String,
    /// The levels the text was last made from.
    shown: Option<Vec<f64>>,
    /// A message per bad entry (worded when typed).
    bad: Vec<String>,
}

fn levels_id() -> egui::Id {
    egui::Id::unique("sweep-contour-levels")
}

/// The typed contour levels: the levels change when every entry is a number (at most
/// eight); a bad entry is named, the field keeps its text and the levels their values.
fn levels_ui(ui: &mut Ui, label: egui::Id, levels: &mut Vec<f64>) {
    let id = levels_id();
    let mut edit: LevelsEdit = ui.data(|d| d.get_temp(id)).unwrap_or_default();
    let text_id = id.with("text");
    if !ui.memory(|m| m.has_focus(text_id)) && edit.shown.as_ref() != Some(levels) {
        // Changed elsewhere (a study file, a preset): show it.
        edit.text = levels.iter().map(|v| style::format_value(*v)).collect::<Vec<_>>().join(", ");
        edit.shown = Some(levels.clone());
        edit.bad.clear();
    }
    let mut te = egui::TextEdit::singleline(&mut edit.text).id(text_id).desired_width(120.0);
    if !edit.bad.is_empty() {
        te = te.background_color(ui.visuals().error_fg_color.gamma_multiply(0.35));
    }
    let r = ui.add(te).labelled_by(label).on_hover_text(t("Numbers separated by commas, in the metric's unit"));
    if r.changed() {
        let (values, bad) = super::state::parse_levels(&edit.text);
        if bad.is_empty() {
            *levels = values;
            edit.shown = Some(levels.clone());
        }
        edit.bad = bad;
    }
    ui.data_mut(|d| d.insert_temp(id, edit));
}

/// A metric's name in the current language; a share names its source.
fn metric_text(m: Metric, names: &[String]) -> String {
    let Some(i) = m.source_index() else { return t(m.label()).to_owned() };
    let name = names.get(i).cloned().unwrap_or_else(|| format!("#{}", i + 1));
    let template = match m {
        Metric::SourceShareVel(_) => "share of source “{name}” in the velocity error variance (fraction)",
        _ => "share of source “{name}” in the position error variance (fraction)",
    };
    fill(template, &[("name", &name)])
}

/// The metric's unit in the current language, or "no unit".
pub(super) fn unit_text(m: Metric) -> &'static str {
    match m.unit() {
        "" => t("no unit"),
        u => t(u),
    }
}

/// The metric's unit in the current language, empty for a plain number.
pub(crate) fn unit_of(m: Metric) -> &'static str {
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
pub(super) fn sweep_error_text(e: &SweepError) -> String {
    match e {
        SweepError::Axis { axis, problem } => format!("{axis}: {}", axis_problem(problem)),
        SweepError::Cell { at, error } => fill("at {at}: {error}", &[("at", at), ("error", &scenario_error(error))]),
    }
}
