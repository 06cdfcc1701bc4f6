//! The Paper view's state: Fig. 3 of the current `Tn` and rate, and the conclusion's
//! figures, recomputed only when they change.

use egui_plot::PlotPoint;

use crate::analysis::closed_form::sine_corrected;
use crate::analysis::conclusions::Conclusions;
use crate::analysis::exact::exact_curves;
use crate::app::settings::Settings;
use crate::estimate::EstimatorKind;
use crate::model::{Scenario, ScenarioError, SvmeModel};

/// Samples of the Fig. 3 curves at most (the rate is lowered beyond, with a note).
const MAX_FIG3_SAMPLES: usize = 20_000;

/// Points of the continuous curves (t/Tn steps of 1/4000: the maxima to ~1e-7).
const CONTINUOUS_POINTS: usize = 4000;

/// The Fig. 3 scenario: the current `Tn` and rate, sine SVME, fixed sample, `t ≤ Tn`.
pub fn fig3_scenario(current: &Scenario) -> Scenario {
    let mut s = current.clone();
    s.svme = SvmeModel::Sine;
    s.t_max_s = s.tn_s;
    s.sigma_am = 1.0;
    s.sigma_n = 0.0;
    s.estimators.calibration = None;
    if s.n_samples() > MAX_FIG3_SAMPLES {
        s.rate_hz = (MAX_FIG3_SAMPLES - 1) as f64 / s.t_max_s;
    }
    s
}

/// The three curves of Fig. 3 at the samples of a scenario, per unit `ΔUmax`, over `t/Tn`:
/// 1. rate error `ΔU̇0/ΔUmax` (1/s), 2. current coordinate `ΔÛn/ΔUmax`, 3. mixed moment
///    `10·ΔÛ0·ΔU̇0/ΔUmax²` (1/s).
#[derive(Clone, Debug, Default)]
pub struct Fig3 {
    /// The scenario the curves are of.
    pub scenario: Option<Scenario>,
    /// Discrete fixed-sample curves 1, 2, 3 (points `(t/Tn, value)`).
    pub discrete: [Vec<PlotPoint>; 3],
    /// The paper's continuous curves (corrected forms).
    pub continuous: [Vec<PlotPoint>; 3],
    /// The conclusion's figures from the discrete curves.
    pub conclusions: Option<Conclusions>,
    /// The same from the continuous formulas (the paper's limit of an infinite rate).
    pub continuous_conclusions: Option<Conclusions>,
    /// Range of the mixed moment (curve 3), 1/s.
    pub mixed_range: [f64; 2],
}

impl Fig3 {
    /// Computes the figure for a valid scenario (see [`fig3_scenario`]).
    pub fn compute(s: &Scenario) -> Self {
        let curves = exact_curves(s, EstimatorKind::FixedSample);
        let tn = s.tn_s;
        let mut fig = Self { scenario: Some(s.clone()), ..Self::default() };
        let mut mixed = [f64::INFINITY, f64::NEG_INFINITY];
        for p in &curves.points {
            let x = p.t_s / tn;
            let m = 10.0 * p.e0 * p.v;
            mixed = [mixed[0].min(m), mixed[1].max(m)];
            for (curve, y) in fig.discrete.iter_mut().zip([p.v, p.en, m]) {
                curve.push(PlotPoint::new(x, y));
            }
        }
        // The continuous curves on a fixed grid, from just above 0 (the forms are series there).
        let mut closed = Vec::with_capacity(CONTINUOUS_POINTS);
        for i in 1..=CONTINUOUS_POINTS {
            let t_s = tn * i as f64 / CONTINUOUS_POINTS as f64;
            let c = sine_corrected(t_s, tn);
            for (curve, y) in fig.continuous.iter_mut().zip([c.v, c.en, 10.0 * c.e0 * c.v]) {
                curve.push(PlotPoint::new(t_s / tn, y));
            }
            closed.push((t_s, c.en, c.v));
        }
        fig.continuous_conclusions = Conclusions::from_points(tn, closed);
        fig.conclusions = Conclusions::from_points(tn, curves.points.iter().map(|p| (p.t_s, p.en, p.v)));
        fig.mixed_range = mixed;
        fig
    }
}

/// The Paper view's cached figure.
#[derive(Default)]
pub struct PaperState {
    fig3: Fig3,
    /// Why the current settings give no figure (the last good one stays).
    pub problem: Option<ScenarioError>,
    /// Counts new figures: the plot refits when it changes.
    generation: u64,
}

impl PaperState {
    /// Recomputes Fig. 3 when `Tn` or the rate changed; a scenario that does not validate
    /// keeps the last figure and is named.
    pub fn update(&mut self, settings: &Settings) {
        let s = fig3_scenario(&settings.scenario);
        if self.fig3.scenario.as_ref() == Some(&s) {
            self.problem = None;
            return;
        }
        match s.validate() {
            Ok(()) => {
                self.problem = None;
                self.fig3 = Fig3::compute(&s);
                self.generation += 1;
            }
            Err(e) => self.problem = Some(e),
        }
    }

    /// Counts the figures computed (the plot refits when it changes).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The current figure.
    pub fn fig3(&self) -> &Fig3 {
        &self.fig3
    }
}
