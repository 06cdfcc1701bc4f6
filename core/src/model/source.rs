//! Error sources: the slowly varying errors one measurement channel carries at once.
//!
//! A scenario holds a list of sources (at least one). Each is a name, a model, its `Tn`
//! and `σ_am`, and whether the bias-augmented filter models it (the consider filter then
//! considers it). Sources are independent of each other and of the white noise, and every
//! estimator here is linear in the measurements, so the error covariance of any estimator
//! is the sum of one covariance per source plus the noise's (`analysis::budget`).
//!
//! The first source is stored in the scenario's own fields (`svme`, `tn_s`, `sigma_am`,
//! plus [`super::Scenario::source_name`], [`super::Scenario::random_phase`] and
//! [`super::Scenario::modelled`]), so a one-source scenario is exactly the scenario of
//! before there were lists; the others are in [`super::Scenario::extra_sources`].
//! [`super::Scenario::sources`] gives the whole list.

use serde::{Deserialize, Serialize};

use super::svme::SvmeModel;

/// Most error sources in one scenario (the augmented filter carries up to two states per source).
pub const MAX_SOURCES: usize = 16;

/// Longest source name, characters.
pub const MAX_NAME_CHARS: usize = 40;

/// Name of the first source when none is given (a scenario of before the lists).
pub const DEFAULT_SOURCE_NAME: &str = "svme";

/// The model of one error source: the four SVME models of [`SvmeModel`] and the sine with
/// a random phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SourceModel {
    /// Eq. 1: `ΔUmax·(1 − 2t/Tn)`.
    Linear,
    /// Eq. 2: `ΔUmax·sin(2πt/Tn)`, the phase known (zero at `t = 0`).
    Sine,
    /// A sine of unknown phase, uniform on `[0, 2π)`: `A·sin(2πt/Tn + φ) = a·sin(2πt/Tn) +
    /// b·cos(2πt/Tn)` with `a = A·cos φ`, `b = A·sin φ` uncorrelated, each of variance
    /// `σ_am²/2` (`E[A²] = σ_am²`). The Monte Carlo draws `a` and `b` as independent
    /// normals (a Rayleigh amplitude, a uniform phase); every covariance here depends only
    /// on the second moments, which any amplitude law with `E[A²] = σ_am²` shares.
    SinePhase,
    /// A constant offset `ΔUmax`.
    Constant,
    /// A first-order Gauss–Markov process, RMS `σ_am`, correlation time `Tn`.
    GaussMarkov,
}

impl SourceModel {
    /// Every model, in the order the CLI lists them.
    pub const ALL: [Self; 5] = [Self::Linear, Self::Sine, Self::SinePhase, Self::Constant, Self::GaussMarkov];

    /// The names accepted, for messages.
    pub const NAMES: &'static str = "linear, sine, sine-phase, constant, gauss-markov";

    /// Machine name, as on the command line and in a scenario file.
    pub fn name(self) -> &'static str {
        match self {
            Self::Linear => "linear",
            Self::Sine => "sine",
            Self::SinePhase => "sine-phase",
            Self::Constant => "constant",
            Self::GaussMarkov => "gauss-markov",
        }
    }

    /// Parses a machine name (also `sin`, `gm`, `sine-random-phase`).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "sine-phase" | "sine-random-phase" => Some(Self::SinePhase),
            other => SvmeModel::from_name(other).map(Self::from_svme),
        }
    }

    /// The source model of an SVME model (phase known).
    pub fn from_svme(m: SvmeModel) -> Self {
        match m {
            SvmeModel::Linear => Self::Linear,
            SvmeModel::Sine => Self::Sine,
            SvmeModel::Constant => Self::Constant,
            SvmeModel::GaussMarkov => Self::GaussMarkov,
        }
    }

    /// The SVME model and whether its phase is random (how the first source is stored).
    pub fn to_svme(self) -> (SvmeModel, bool) {
        match self {
            Self::Linear => (SvmeModel::Linear, false),
            Self::Sine => (SvmeModel::Sine, false),
            Self::SinePhase => (SvmeModel::Sine, true),
            Self::Constant => (SvmeModel::Constant, false),
            Self::GaussMarkov => (SvmeModel::GaussMarkov, false),
        }
    }

    /// The independent components of the model (one, or two for the random-phase sine).
    pub fn components(self) -> &'static [Component] {
        match self {
            Self::Linear => &[Component::Linear],
            Self::Sine => &[Component::Sin],
            Self::SinePhase => &[Component::Sin, Component::Cos],
            Self::Constant => &[Component::Constant],
            Self::GaussMarkov => &[Component::GaussMarkov],
        }
    }

    /// Variance of each component as a fraction of `σ_am²` (½ for the random-phase sine's two).
    pub fn component_fraction(self) -> f64 {
        if self == Self::SinePhase { 0.5 } else { 1.0 }
    }
}

/// One independent random component of a source: a known shape times a random amplitude,
/// or a Gauss–Markov process.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Component {
    /// `1 − 2t/Tn`.
    Linear,
    /// `sin(2πt/Tn)`.
    Sin,
    /// `cos(2πt/Tn)` (the random-phase sine's second component).
    Cos,
    /// `1`.
    Constant,
    /// The Gauss–Markov state (measurement coefficient 1).
    GaussMarkov,
}

impl Component {
    /// The measurement coefficient of the component's state at `t_s`.
    pub fn shape(self, t_s: f64, tn_s: f64) -> f64 {
        match self {
            Self::Linear => SvmeModel::Linear.shape(t_s, tn_s),
            Self::Sin => SvmeModel::Sine.shape(t_s, tn_s),
            // libm, as every transcendental function of the core.
            Self::Cos => libm::cos(std::f64::consts::TAU * t_s / tn_s),
            Self::Constant | Self::GaussMarkov => 1.0,
        }
    }

    /// One-step transition of the component's state over `dt_s` (`exp(−dt/Tn)` for
    /// Gauss–Markov, else 1).
    pub fn transition(self, dt_s: f64, tn_s: f64) -> f64 {
        match self {
            Self::GaussMarkov => SvmeModel::GaussMarkov.transition(dt_s, tn_s),
            _ => 1.0,
        }
    }

    /// True for the Gauss–Markov process (the others are a shape times an amplitude).
    pub fn is_process(self) -> bool {
        self == Self::GaussMarkov
    }
}

fn yes() -> bool {
    true
}

fn default_tn_s() -> f64 {
    60.0
}

fn default_sigma_am() -> f64 {
    1.0
}

/// One error source, as in a scenario file's `sources` list.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Source {
    /// The source's name (unique in the scenario; 1 … 40 characters, none of `, " : `).
    pub name: String,
    /// The model.
    pub model: SourceModel,
    /// Correlation interval (period of a sine, drift time of the linear model), s.
    #[serde(default = "default_tn_s")]
    pub tn_s: f64,
    /// RMS amplitude `σ_am`, u (RMS of the process for Gauss–Markov).
    #[serde(default = "default_sigma_am")]
    pub sigma_am: f64,
    /// The bias-augmented filter carries the source in its state (the consider filter
    /// considers it); `false` keeps it out of both.
    #[serde(default = "yes")]
    pub modelled: bool,
}

impl Source {
    /// A modelled source.
    pub fn new(name: impl Into<String>, model: SourceModel, tn_s: f64, sigma_am: f64) -> Self {
        Self { name: name.into(), model, tn_s, sigma_am, modelled: true }
    }

    /// The same source, not modelled by the augmented and consider filters.
    pub fn unmodelled(self) -> Self {
        Self { modelled: false, ..self }
    }
}

/// Why a source name is refused, or `None` for a good one.
pub fn name_problem(name: &str) -> Option<&'static str> {
    let n = name.chars().count();
    if n == 0 || n > MAX_NAME_CHARS {
        return Some("must be 1 to 40 characters");
    }
    if name.chars().any(|c| matches!(c, ',' | '"' | ':') || c.is_control()) {
        return Some("must not contain a comma, a double quote, a colon or a control character");
    }
    if name == "noise" || name == "total" {
        return Some("'noise' and 'total' are the budget's own rows");
    }
    None
}
