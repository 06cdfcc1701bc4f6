//! Slowly varying measurement error (SVME) models.
//!
//! The paper's two models (eqs. 1 and 2) are a known shape times a random amplitude
//! `ΔUmax ~ N(0, σ_am²)`. Two more are offered for comparison: a constant offset (the
//! same amplitude at every sample) and a first-order Gauss–Markov process with
//! correlation time `Tn`, a random process rather than shape × amplitude.

use serde::{Deserialize, Serialize};

/// Which slowly varying error rides on the measurements.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SvmeModel {
    /// Eq. 1: `ΔU(t) = ΔUmax·(1 − 2t/Tn)`, a linear drift through zero at `Tn/2`.
    Linear,
    /// Eq. 2: `ΔU(t) = ΔUmax·sin(2πt/Tn)`.
    Sine,
    /// A constant offset `ΔU(t) = ΔUmax` (e.g. a fixed misalignment).
    Constant,
    /// A stationary first-order Gauss–Markov process: RMS `σ_am`, correlation time `Tn`,
    /// autocorrelation `σ_am²·exp(−|τ|/Tn)`.
    GaussMarkov,
}

impl SvmeModel {
    /// Every model, in the order the CLI and the app list them.
    pub const ALL: [Self; 4] = [Self::Sine, Self::Linear, Self::Constant, Self::GaussMarkov];

    /// Short machine name, as used on the command line and in saved scenarios.
    pub fn name(self) -> &'static str {
        match self {
            Self::Linear => "linear",
            Self::Sine => "sine",
            Self::Constant => "constant",
            Self::GaussMarkov => "gauss-markov",
        }
    }

    /// Parses a machine name (also accepts `gm` and `sin`).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "linear" => Some(Self::Linear),
            "sine" | "sin" => Some(Self::Sine),
            "constant" => Some(Self::Constant),
            "gauss-markov" | "gm" => Some(Self::GaussMarkov),
            _ => None,
        }
    }

    /// True for the models that are a known shape times a random amplitude.
    pub fn is_shape(self) -> bool {
        !matches!(self, Self::GaussMarkov)
    }

    /// The shape `s(t)` with `ΔU(t) = ΔUmax·s(t)`, for the shape models.
    ///
    /// For the Gauss–Markov model there is no shape; it returns 1, which is the
    /// coefficient with which the process state enters a measurement.
    pub fn shape(self, t_s: f64, tn_s: f64) -> f64 {
        match self {
            Self::Linear => 1.0 - 2.0 * t_s / tn_s,
            // libm, not the platform's sin: the same bits on x86_64 and wasm32.
            Self::Sine => libm::sin(std::f64::consts::TAU * t_s / tn_s),
            Self::Constant | Self::GaussMarkov => 1.0,
        }
    }

    /// One-step transition of the SVME state over `dt_s`: 1 for a fixed amplitude,
    /// `exp(−dt/Tn)` for the Gauss–Markov process.
    pub fn transition(self, dt_s: f64, tn_s: f64) -> f64 {
        match self {
            Self::GaussMarkov => libm::exp(-dt_s / tn_s),
            _ => 1.0,
        }
    }

    /// Correlation of the SVME state at two times `dt_s` apart (the state's variance is `σ_am²`).
    pub fn correlation(self, dt_s: f64, tn_s: f64) -> f64 {
        self.transition(dt_s.abs(), tn_s)
    }
}

/// The first source's shape at every main sample of one scenario (`shape(k / rate, Tn)`,
/// `k = 0 … n − 1`), computed once and shared by everything one recompute runs over the
/// same samples (the filters' designs, the monitor's second design, the tracks): a sine
/// costs ~13 ns a sample, which is a fifth of a plain filter's exact curve. The same
/// values as [`SvmeModel::shape`]; for the other models (cheap to evaluate) nothing is held.
#[derive(Clone, Debug, Default)]
pub struct SampleShapes(Option<std::sync::Arc<[f64]>>);

impl SampleShapes {
    /// The shapes of a valid scenario's main samples.
    pub fn of(s: &crate::model::Scenario) -> Self {
        if s.svme != SvmeModel::Sine {
            return Self(None);
        }
        Self(Some((0..s.n_samples()).map(|k| s.svme.shape(s.t_s(k), s.tn_s)).collect()))
    }

    /// `s.svme.shape(t_s, s.tn_s)` at main sample `k` (`t_s = s.t_s(k)`) of the scenario
    /// these shapes are of.
    #[inline(always)]
    pub fn at(&self, s: &crate::model::Scenario, k: usize, t_s: f64) -> f64 {
        match self.0.as_deref().and_then(|v| v.get(k)) {
            Some(&v) => v,
            None => s.svme.shape(t_s, s.tn_s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{SampleShapes, SvmeModel};
    use crate::model::Scenario;

    #[test]
    fn sample_shapes_are_the_shape_at_every_sample() {
        for svme in SvmeModel::ALL {
            let s = Scenario { svme, rate_hz: 7.0, tn_s: 13.0, t_max_s: 40.0, ..Scenario::default() };
            let shapes = SampleShapes::of(&s);
            assert_eq!(shapes.0.is_some(), svme == SvmeModel::Sine);
            for k in 0..s.n_samples() + 3 {
                let t = s.t_s(k);
                // The sine directly, not through `shape`.
                let want = match svme {
                    SvmeModel::Sine => libm::sin(2.0 * std::f64::consts::PI * t / s.tn_s),
                    _ => svme.shape(t, s.tn_s),
                };
                assert_eq!(shapes.at(&s, k, t).to_bits(), want.to_bits(), "{svme:?} sample {k}");
            }
        }
    }
}
