//! The guided tour: a few steps, each setting up a scenario and saying what to look at.
//! The plot a step points at is outlined in the view (see [`super::highlight`]).

use super::highlight::{HIGHLIGHT, Target};
use super::i18n::{fill, t};
use super::presets;
use super::settings::{PaperPage, Settings, View};
use super::views::{Action, Changes};
use crate::estimate::{EstimatorKind, EstimatorSet};
use crate::model::Scenario;

/// One step of the tour; the texts are English keys (drawn through `t`).
pub struct Step {
    /// Title.
    pub title: &'static str,
    /// What the scenario shows and why.
    pub text: &'static str,
    /// What to look at.
    pub look: &'static str,
    /// The plot to outline.
    pub target: Target,
    /// Sets up the step's scenario and view.
    pub apply: fn(&mut Settings),
}

/// Settings of the error view with these estimators and a scenario.
fn errors_with(scenario: Scenario, kinds: &[EstimatorKind]) -> Settings {
    Settings { scenario, enabled: EstimatorSet::of(kinds), view: View::Errors, ..Settings::default() }
}

fn sine(rate_hz: f64, sigma_n: f64) -> Scenario {
    Scenario { rate_hz, sigma_n, u0: 0.0, u_dot: 0.2, ..Scenario::default() }
}

/// The tour, in order.
pub const STEPS: [Step; 8] = [
    Step {
        title: "1. A linear drift cannot be seen",
        text: "The SVME here is a linear drift ΔUmax·(1 − 2t/Tn): itself a straight line. Truth plus drift is just another straight trajectory, so every line tracker (fixed sample, memory-limited, Kalman) follows it, whatever its gains.",
        look: "The errors of the highlighted run: the estimate error sits on the drift itself (the dashed SVME curve), and more samples never remove it.",
        target: Target::TrackErrors,
        apply: |s| {
            presets::linear_drift(s);
            s.cursor_s = 45.0;
        },
    },
    Step {
        title: "2. Fixed sample and recursive smoothing",
        text: "A sinusoidal SVME over one Tn. The growing-memory recursive filter is the fixed-sample least-squares fit computed sample by sample: its curves lie on the fixed-sample ones. The memory-limited filter freezes its gains after n_max samples and forgets the start of the track.",
        look: "Current position error: blue and orange coincide; green departs after n_max = 100 samples (10 s), its noise part stops falling.",
        target: Target::PositionNow,
        apply: |s| {
            *s = errors_with(
                sine(10.0, 0.3),
                &[EstimatorKind::FixedSample, EstimatorKind::Recursive, EstimatorKind::MemoryLimited],
            );
        },
    },
    Step {
        title: "3. Sample rate, part 1: 1 Hz",
        text: "The fixed sample at 1 Hz with white noise σn = 1 u. Note the two parts of the velocity error at the end of tracking: dashed is the SVME part, dotted the noise part.",
        look: "Velocity error: read the dashed and the dotted curve at t = 60 s, then go to the next step (100 Hz).",
        target: Target::Velocity,
        apply: |s| {
            *s = errors_with(sine(1.0, 1.0), &[EstimatorKind::FixedSample]);
        },
    },
    Step {
        title: "4. Sample rate, part 2: 100 Hz",
        text: "The same at 100 Hz. The SVME part is the fit of one smooth curve: more samples of the same curve give almost the same line, so it barely moves. The noise part is averaged down: 100 times the samples, 10 times (√100) less error.",
        look: "Velocity error: the dashed curve is where it was at 1 Hz, the dotted one is ten times lower. Past a modest rate only the SVME matters.",
        target: Target::Velocity,
        apply: |s| {
            *s = errors_with(sine(100.0, 1.0), &[EstimatorKind::FixedSample]);
        },
    },
    Step {
        title: "5. Processing the SVME in the filter",
        text: "The paper's proposal: estimate the SVME along with the trajectory. The bias-augmented Kalman filter carries the SVME amplitude as a third state, helped by calibration measurements of a reference target. The plain recursive filter treats the SVME as part of the track.",
        look: "Current position error: purple (augmented) falls well below orange (recursive) once the track covers a good part of Tn.",
        target: Target::PositionNow,
        apply: |s| {
            presets::bias_augmented(s);
            s.enabled = EstimatorSet::of(&[EstimatorKind::Recursive, EstimatorKind::Augmented]);
        },
    },
    Step {
        title: "6. The plain filter is over-confident",
        text: "NEES compares each run's error with the estimator's own covariance; a consistent estimator of (U, U̇) has mean NEES 2, inside the grey χ² band. The plain recursive filter's covariance knows only the white noise, not the SVME. The augmented and the consider (Schmidt) filters account for it.",
        look: "Mean NEES (log scale): orange climbs far above the band, purple and brown stay in it.",
        target: Target::Nees,
        apply: presets::bias_augmented,
    },
    Step {
        title: "7. The paper's Fig. 3 and its conclusion",
        text: "Fig. 3 for Tn = 50 s: the rate error, the current-coordinate error and the mixed moment of the fixed sample. The table below it checks the conclusion's numbers on these curves: 1.2·ΔUmax holds; 0.13 holds only read per second and for Tn ≥ 48.3 s.",
        look: "Fig. 3 and the table under it; then try another Tn in the side panel and watch the verdicts change.",
        target: Target::Fig3,
        apply: |s| {
            *s = Settings {
                scenario: Scenario { tn_s: 50.0, t_max_s: 50.0, u0: 0.0, u_dot: 0.2, ..Scenario::default() },
                enabled: EstimatorSet::of(&[EstimatorKind::FixedSample, EstimatorKind::Recursive]),
                view: View::Paper,
                paper_page: PaperPage::Figure,
                ..Settings::default()
            };
        },
    },
    Step {
        title: "8. When rounding decides the curve",
        text: "The consider (Schmidt) filter at σ_am/σ_n = 300: it knows the SVME is there but does not estimate it, and its gains grow until the recursion amplifies any rounding. The shaded stretch is where a change of 1e-11 in an input moves its curve visibly: no precision makes that part meaningful. The plain Kalman filter beside it, which ignores the SVME, stays well-conditioned: only its error is large.",
        look: "Current position error: the shaded stretch of the brown curve and the warning above the plots; the Paper view's note has the same scenario at σ_am/σ_n = 3, where nothing is shaded.",
        target: Target::PositionNow,
        apply: |s| {
            use crate::paper::stability;
            *s = Settings {
                scenario: stability::lecture_scenario(300.0),
                enabled: EstimatorSet::of(&[EstimatorKind::Kalman, stability::ESTIMATOR, EstimatorKind::Augmented]),
                view: View::Errors,
                ..Settings::default()
            };
        },
    },
];

/// Where the tour is (`None`: closed).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tour {
    /// The current step.
    pub step: Option<usize>,
}

impl Tour {
    /// Opens the tour at step `i` and sets it up; the user's preferences (language,
    /// export folder) are kept.
    pub fn go(&mut self, i: usize, settings: &mut Settings) {
        let Some(step) = STEPS.get(i) else { return };
        let preferences = settings.preferences();
        (step.apply)(settings);
        settings.restore(preferences);
        self.step = Some(i);
    }

    /// The plot the current step points at, if the tour is open.
    pub fn target(&self) -> Option<Target> {
        self.step.and_then(|i| STEPS.get(i)).map(|s| s.target)
    }

    /// The tour's window; its buttons ask for a step (or its end) as an action.
    pub fn window_ui(&self, ctx: &egui::Context, out: &mut Changes) {
        let Some(i) = self.step else { return };
        let Some(step) = STEPS.get(i) else {
            out.push(Action::Tour(None));
            return;
        };
        let mut open = true;
        egui::Window::new(t("Guided tour"))
            .id(egui::Id::unique("tour"))
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .default_width(300.0)
            .max_width(300.0)
            // Over the lower side panel: the plots it points at stay in view.
            .anchor(egui::Align2::LEFT_BOTTOM, [4.0, -36.0])
            .show(ctx, |ui| {
                ui.set_max_width(300.0);
                ui.label(egui::RichText::new(t(step.title)).strong().size(16.0));
                ui.label(t(step.text));
                ui.add_space(4.0);
                ui.horizontal_wrapped(|ui| {
                    ui.label(egui::RichText::new(t("Look at:")).strong().color(HIGHLIGHT));
                    ui.label(t(step.look));
                });
                ui.add_space(4.0);
                ui.horizontal_wrapped(|ui| {
                    if ui.add_enabled(i > 0, egui::Button::new(t("◀ Back"))).clicked() {
                        out.push(Action::Tour(Some(i - 1)));
                    }
                    ui.label(fill("step {i} of {n}", &[("i", &(i + 1)), ("n", &STEPS.len())]));
                    if i + 1 < STEPS.len() {
                        if ui.button(t("Next ▶")).clicked() {
                            out.push(Action::Tour(Some(i + 1)));
                        }
                    } else if ui.button(t("Finish")).clicked() {
                        out.push(Action::Tour(None));
                    }
                    if ui.small_button(t("Set up again")).on_hover_text(t("Restore this step's scenario")).clicked() {
                        out.push(Action::Tour(Some(i)));
                    }
                });
            });
        if !open {
            out.push(Action::Tour(None));
        }
    }
}
