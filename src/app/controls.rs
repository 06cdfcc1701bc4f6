//! The side panel: every scenario and estimator parameter, with units, range and a tooltip.

use egui::{Slider, Ui};

use super::i18n::t;
use super::presets::PRESETS;
use super::settings::Settings;
use super::style;
use crate::estimate::EstimatorKind;
use crate::model::SvmeModel;

/// What the user asked for besides changing the settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ControlActions {
    /// Reset to defaults was pressed.
    pub reset: bool,
    /// A preset was applied (its index).
    pub preset: Option<usize>,
}

/// The English name of an SVME model (draw it through `t`).
pub(crate) fn model_label(m: SvmeModel) -> &'static str {
    match m {
        SvmeModel::Sine => "Sinusoidal (eq. 2)",
        SvmeModel::Linear => "Linear drift (eq. 1)",
        SvmeModel::Constant => "Constant offset",
        SvmeModel::GaussMarkov => "Gauss–Markov process",
    }
}

/// Draws the controls; returns the buttons pressed.
pub fn controls_ui(ui: &mut Ui, st: &mut Settings) -> ControlActions {
    let mut actions = ControlActions::default();
    ui.heading(t("Scenario"));
    ui.horizontal_wrapped(|ui| {
        ui.label(t("Presets:"));
        for (i, p) in PRESETS.iter().enumerate() {
            if ui.button(t(p.name)).on_hover_text(t(p.hint)).clicked() {
                (p.apply)(st);
                actions.preset = Some(i);
            }
        }
    });
    if ui.button(t("Reset to defaults")).on_hover_text(t("Every parameter back to its default")).clicked() {
        *st = Settings::default();
        actions.reset = true;
    }
    ui.separator();

    let sc = &mut st.scenario;
    // A fixed id: the label changes with the language.
    egui::ComboBox::new("svme-model", t("SVME model"))
        .selected_text(t(model_label(sc.svme)))
        .show_ui(ui, |ui| {
            for m in SvmeModel::ALL {
                ui.selectable_value(&mut sc.svme, m, t(model_label(m)));
            }
        })
        .response
        .on_hover_text(t("Shape of the slowly varying error ΔU(t) = ΔUmax·s(t), or a random Gauss–Markov process"));
    ui.add(Slider::new(&mut sc.tn_s, 1.0..=36_000.0).logarithmic(true).text(t("Tn (s)"))).on_hover_text(t(
        "SVME correlation interval Tn, 1 s to 10 h (the paper takes it equal to the tracking interval)",
    ));
    ui.add(Slider::new(&mut sc.sigma_am, 0.0..=100.0).logarithmic(true).smallest_positive(1e-3).text(t("σ_am (u)")))
        .on_hover_text(t("RMS of the SVME amplitude ΔUmax, 0 to 100 u (u: the unit of the coordinate, e.g. m)"));
    ui.add(Slider::new(&mut sc.rate_hz, 0.1..=1000.0).logarithmic(true).text(t("Sample rate (Hz)")))
        .on_hover_text(t("Measurement (revisit) rate, 0.1 Hz to 1 kHz"));
    ui.add(
        Slider::new(&mut sc.sigma_n, 0.0..=100.0)
            .logarithmic(true)
            .smallest_positive(1e-3)
            .text(t("White noise σ_n (u)")),
    )
    .on_hover_text(t("RMS of the fast white measurement noise, 0 to 100 u"));
    ui.horizontal(|ui| {
        ui.add(Slider::new(&mut sc.t_max_s, 0.1..=36_000.0).logarithmic(true).text(t("Tracking time (s)")))
            .on_hover_text(t("Time of the last sample, 0.1 s to 10 h"));
        if ui.small_button(t("= Tn")).on_hover_text(t("Track over one correlation interval, as in the paper")).clicked()
        {
            sc.t_max_s = sc.tn_s;
        }
    });
    ui.horizontal(|ui| {
        let label = ui.label(t("True start U0 (u)"));
        ui.add(egui::DragValue::new(&mut sc.u0).speed(0.1).range(-1e6..=1e6))
            .labelled_by(label.id)
            .on_hover_text(t("True coordinate at t = 0, −1e6 … 1e6 u"));
    });
    ui.horizontal(|ui| {
        let label = ui.label(t("True rate U̇ (u/s)"));
        ui.add(egui::DragValue::new(&mut sc.u_dot).speed(0.01).range(-1e4..=1e4))
            .labelled_by(label.id)
            .on_hover_text(t("True rate of the coordinate, −1e4 … 1e4 u/s"));
    });

    ui.separator();
    ui.heading(t("Estimators"));
    for (i, kind) in EstimatorKind::ALL.into_iter().enumerate() {
        ui.horizontal(|ui| {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
            ui.painter().rect_filled(rect, 2.0, style::colour(kind));
            if let Some(on) = st.enabled.get_mut(i) {
                ui.checkbox(on, t(kind.label())).on_hover_text(t(estimator_hint(kind)));
            }
        });
    }
    let e = &mut st.scenario.estimators;
    ui.add(Slider::new(&mut e.n_max, 2..=10_000).logarithmic(true).text(t("Memory n_max (samples)")))
        .on_hover_text(t("Memory-limited filter: gains freeze after this many samples, 2 … 10 000"));
    ui.add(
        Slider::new(&mut e.q, 0.0..=100.0).logarithmic(true).smallest_positive(1e-6).text(t("Process noise q (u²/s³)")),
    )
    .on_hover_text(t("White-acceleration density of the Kalman, augmented and consider filters, 0 … 100 u²/s³"));
    let mut cal_on = e.calibration.is_some();
    if ui
        .checkbox(&mut cal_on, t("Calibration measurements"))
        .on_hover_text(t("A reference target of known position, measured at its own rate: it sees the SVME alone"))
        .changed()
    {
        e.calibration = cal_on.then_some(st.calibration);
    }
    if let Some(cal) = e.calibration.as_mut() {
        ui.add(Slider::new(&mut cal.rate_hz, 0.001..=10.0).logarithmic(true).text(t("Calibration rate (Hz)")))
            .on_hover_text(t("0.001 … 10 Hz"));
        ui.add(Slider::new(&mut cal.sigma, 0.001..=10.0).logarithmic(true).text(t("Calibration noise (u)")))
            .on_hover_text(t("RMS noise of a calibration measurement, 0.001 … 10 u"));
        st.calibration = *cal;
    }

    ui.separator();
    ui.heading(t("Monte Carlo"));
    ui.add(Slider::new(&mut st.mc_runs, 0..=10_000).logarithmic(true).text(t("Runs")))
        .on_hover_text(t("Simulated tracks for the statistics, 0 … 10 000 (large runs go to the background)"));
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
        ui.add(egui::DragValue::new(&mut st.highlighted_run).range(0..=1_000_000))
            .labelled_by(label.id)
            .on_hover_text(t("Which simulated track the tracks view shows"));
    });
    actions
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
