//! The side panel: every scenario and estimator parameter, with units, range and a tooltip.

use egui::Ui;

use super::i18n::t;
use super::messages::{Arg, Message};
use super::param;
use super::presets::PRESETS;
use super::settings::{Settings, View};
use super::style;
use super::views::{Action, Changes};
use crate::estimate::EstimatorKind;
use crate::model::{Calibration, SvmeModel, presets, ranges};

/// The English name of an SVME model (draw it through `t`).
pub(crate) fn model_label(m: SvmeModel) -> &'static str {
    match m {
        SvmeModel::Sine => "Sinusoidal (eq. 2)",
        SvmeModel::Linear => "Linear drift (eq. 1)",
        SvmeModel::Constant => "Constant offset",
        SvmeModel::GaussMarkov => "Gauss–Markov process",
    }
}

/// Draws the controls into the settings being edited; presets and "Reset to defaults"
/// are asked for as actions.
pub fn controls_ui(ui: &mut Ui, out: &mut Changes) {
    ui.heading(t("Scenario"));
    ui.horizontal_wrapped(|ui| {
        ui.label(t("Presets:"));
        for (i, p) in PRESETS.iter().enumerate() {
            if ui.button(t(p.name)).on_hover_text(t(p.hint)).clicked() {
                out.push(Action::Preset(i));
            }
        }
    });
    if ui.button(t("Reset to defaults")).on_hover_text(t("Every parameter back to its default")).clicked() {
        out.push(Action::ResetDefaults);
    }
    channel_presets_ui(ui, out);
    ui.separator();
    let st = &mut out.settings;
    let in_plan = st.view == View::Plan;
    if in_plan {
        ui.weak(t("The radar plan view uses its own settings (above its plots); these apply to the other views."));
    }
    ui.add_enabled_ui(!in_plan, |ui| scenario_ui(ui, st));
    ui.add_enabled_ui(!in_plan, |ui| estimators_ui(ui, st));
    ui.add_enabled_ui(!in_plan, |ui| monte_carlo_ui(ui, st));
}

/// The error-budget presets: a radar channel's several sources at once, its rate, noise
/// and track (from [`crate::model::presets`]), said in the status bar.
fn channel_presets_ui(ui: &mut Ui, out: &mut Changes) {
    ui.horizontal_wrapped(|ui| {
        ui.label(t("Error budgets:"));
        for (name, scenario) in presets::all() {
            let hint = t("Several error sources of one radar channel at once (values and references in README)");
            if ui.button(t(name)).on_hover_text(hint).clicked() {
                let n = scenario.n_sources();
                let m = Message::new(
                    "Preset “{preset}”: {n} error sources, with its rate, noise and track (see the Budget view)",
                    vec![("preset", Arg::Key(name)), ("n", Arg::Plain(n.to_string()))],
                );
                out.push(Action::UseScenario(Box::new(scenario), m));
            }
        }
    });
}

/// The scenario's parameters.
fn scenario_ui(ui: &mut Ui, st: &mut Settings) {
    let sc = &mut st.scenario;
    super::sources_ui::sources_ui(ui, sc);
    ui.separator();
    param::number_ui(ui, &ranges::RATE_HZ, t("Sample rate (Hz)"), t("Measurement (revisit) rate"), &mut sc.rate_hz);
    param::number_ui(
        ui,
        &ranges::SIGMA_N,
        t("White noise σ_n (u)"),
        t("RMS of the fast white measurement noise"),
        &mut sc.sigma_n,
    );
    param::number_ui(ui, &ranges::T_MAX_S, t("Tracking time (s)"), t("Time of the last sample"), &mut sc.t_max_s);
    if ui.button(t("= Tn")).on_hover_text(t("Track over one correlation interval, as in the paper")).clicked() {
        sc.t_max_s = sc.tn_s;
    }
    param::number_ui(ui, &ranges::U0, t("True start U0 (u)"), t("True coordinate at t = 0"), &mut sc.u0);
    param::number_ui(ui, &ranges::U_DOT, t("True rate U̇ (u/s)"), t("True rate of the coordinate"), &mut sc.u_dot);
}

/// Which estimators are shown, and their settings.
fn estimators_ui(ui: &mut Ui, st: &mut Settings) {
    ui.separator();
    ui.heading(t("Estimators"));
    for kind in EstimatorKind::ALL {
        ui.horizontal(|ui| {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
            ui.painter().rect_filled(rect, 2.0, style::colour(kind));
            let mut on = st.enabled.contains(kind);
            if ui.checkbox(&mut on, t(kind.label())).on_hover_text(t(estimator_hint(kind))).changed() {
                st.enabled.set(kind, on);
            }
        });
    }
    let e = &mut st.scenario.estimators;
    param::whole_ui(
        ui,
        &ranges::N_MAX,
        t("Memory n_max (samples)"),
        t("Memory-limited filter: gains freeze after this many samples"),
        &mut e.n_max,
    );
    param::number_ui(
        ui,
        &ranges::Q,
        t("Process noise q (u²/s³)"),
        t("White-acceleration density of the Kalman, augmented and consider filters"),
        &mut e.q,
    );
    // The calibration while it is off is the control's memory, not a setting: the
    // scenario holds the one calibration in use.
    let memory = ui.make_persistent_id("calibration-off");
    let mut cal_on = e.calibration.is_some();
    if ui
        .checkbox(&mut cal_on, t("Calibration measurements"))
        .on_hover_text(t("A reference target of known position, measured at its own rate: it sees the SVME alone"))
        .changed()
    {
        e.calibration = if cal_on {
            Some(ui.data(|d| d.get_temp::<Calibration>(memory)).unwrap_or_default())
        } else {
            if let Some(cal) = e.calibration {
                ui.data_mut(|d| d.insert_temp(memory, cal));
            }
            None
        };
    }
    if let Some(cal) = e.calibration.as_mut() {
        param::number_ui(
            ui,
            &ranges::CAL_RATE_HZ,
            t("Calibration rate (Hz)"),
            t("Calibration measurement rate"),
            &mut cal.rate_hz,
        );
        param::number_ui(
            ui,
            &ranges::CAL_SIGMA,
            t("Calibration noise (u)"),
            t("RMS noise of a calibration measurement"),
            &mut cal.sigma,
        );
    }
}

/// The Monte Carlo's runs, seed and highlighted run.
fn monte_carlo_ui(ui: &mut Ui, st: &mut Settings) {
    ui.separator();
    ui.heading(t("Monte Carlo"));
    param::whole_ui(
        ui,
        &ranges::MC_RUNS,
        t("Runs"),
        t("Simulated tracks for the statistics (large runs go to the background)"),
        &mut st.mc_runs,
    );
    ui.horizontal(|ui| {
        let label = ui.label(t("Seed"));
        ui.add(egui::DragValue::new(&mut st.scenario.seed))
            .labelled_by(label.id)
            .on_hover_text(t("Seed of the random stream"));
        if ui.button(t("Re-roll")).on_hover_text(t("A new seed")).clicked() {
            st.scenario.seed =
                st.scenario.seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407) >> 16;
        }
    });
    ui.horizontal(|ui| {
        let label = ui.label(t("Highlighted run"));
        ui.add(egui::DragValue::new(&mut st.highlighted_run).range(0..=1_000_000).clamp_existing_to_range(false))
            .labelled_by(label.id)
            .on_hover_text(t("Which simulated track the tracks view shows"));
    });
}

/// The English tooltip of an estimator (draw it through `t`).
fn estimator_hint(kind: EstimatorKind) -> &'static str {
    match kind {
        EstimatorKind::FixedSample => "Least-squares line over all samples in [0, t] (the paper's fixed sample)",
        EstimatorKind::Recursive => "Growing-memory α-β filter: Kalman with no process noise; equals the fixed sample",
        EstimatorKind::MemoryLimited => "The growing-memory filter with its gains frozen after n_max samples",
        EstimatorKind::Kalman => "Kalman filter with white-acceleration process noise q",
        EstimatorKind::Augmented => {
            "Kalman filter that estimates the SVME amplitude too: the SVME processed in the filter"
        }
        EstimatorKind::Consider => {
            "Schmidt (consider) filter: carries the SVME in its covariance without estimating it"
        }
    }
}
