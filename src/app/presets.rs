//! Ready-made scenarios, each showing one point of the paper.

use super::settings::{Settings, View};
use crate::estimate::{EstimatorKind, EstimatorSet};
use crate::model::{Calibration, Scenario, SvmeModel};

/// A named preset.
pub struct Preset {
    /// Button text, in English (the key of its translation: drawn through `t`).
    pub name: &'static str,
    /// What to look at, in English (drawn through `t`).
    pub hint: &'static str,
    /// Applies the preset to the settings.
    pub apply: fn(&mut Settings),
}

/// "Linear drift": the fixed-sample, memory-limited and Kalman trackers on a linear SVME,
/// in the tracks view.
pub(crate) fn linear_drift(s: &mut Settings) {
    *s = Settings {
        scenario: Scenario { svme: SvmeModel::Linear, u0: 0.0, u_dot: 0.2, sigma_n: 0.3, ..Scenario::default() },
        enabled: EstimatorSet::of(&[EstimatorKind::FixedSample, EstimatorKind::MemoryLimited, EstimatorKind::Kalman]),
        view: View::Tracks,
        ..Settings::default()
    };
    s.scenario.estimators.q = 0.01;
    s.scenario.estimators.n_max = 50;
}

/// "Bias-augmented filter": the plain recursive, bias-augmented and consider filters on a
/// sine SVME with calibration measurements, in the error view.
pub(crate) fn bias_augmented(s: &mut Settings) {
    *s = Settings {
        scenario: Scenario { u0: 0.0, u_dot: 0.2, sigma_n: 0.5, ..Scenario::default() },
        enabled: EstimatorSet::of(&[EstimatorKind::Recursive, EstimatorKind::Augmented, EstimatorKind::Consider]),
        view: View::Errors,
        ..Settings::default()
    };
    s.scenario.estimators.calibration = Some(Calibration { rate_hz: 0.2, sigma: 0.2 });
}

/// The presets, in menu order.
pub const PRESETS: [Preset; 4] = [
    Preset {
        name: "Paper, Fig. 3",
        hint: "Sinusoidal SVME, Tn = 60 s, no white noise: the normalised fixed-sample errors of Fig. 3.",
        apply: |s| {
            *s = Settings {
                scenario: Scenario { u0: 0.0, u_dot: 0.2, ..Scenario::default() },
                enabled: EstimatorSet::of(&[EstimatorKind::FixedSample, EstimatorKind::Recursive]),
                view: View::Errors,
                normalised: true,
                show_noise: false,
                ..Settings::default()
            };
        },
    },
    Preset {
        name: "Linear drift: the filter cannot see it",
        hint: "A linear SVME is itself a straight line: every line tracker returns it exactly, whatever its gains.",
        apply: linear_drift,
    },
    Preset {
        name: "Bias-augmented filter",
        hint: "The SVME processed inside the filter, with calibration measurements of a reference target.",
        apply: bias_augmented,
    },
    Preset {
        name: "Fast radar",
        hint: "1 kHz instead of 10 Hz: the noise part falls as 1/√rate, the SVME part hardly moves.",
        apply: |s| {
            *s = Settings {
                scenario: Scenario { rate_hz: 1000.0, sigma_n: 1.0, u0: 0.0, u_dot: 0.2, ..Scenario::default() },
                enabled: EstimatorSet::of(&[EstimatorKind::FixedSample, EstimatorKind::Augmented]),
                view: View::Errors,
                mc_runs: 100,
                ..Settings::default()
            };
        },
    },
];
