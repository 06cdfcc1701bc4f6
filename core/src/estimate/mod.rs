//! The estimators of a straight trajectory `U(t) = U0 + U̇·t`, all linear in the measurements.
//!
//! * [`fixed_sample`]: least squares over all samples in `[0, t]` (the paper's fixed sample).
//! * [`filter`]: the recursive filters (growing-memory α-β / Kalman, memory-limited,
//!   Kalman with process noise, bias-augmented, consider), as gain schedules computed
//!   once per scenario and applied to any measurement stream.

pub mod filter;
pub mod fixed_sample;
pub mod lane;
pub mod multi;
pub mod set;
pub mod ud;

use serde::{Deserialize, Serialize};

pub use self::set::EstimatorSet;

/// The estimators SVME Lab compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EstimatorKind {
    /// Least-squares line over all samples so far (fixed sample over `[0, t]`).
    FixedSample,
    /// Growing-memory α-β filter: a Kalman filter with no process noise and an exact diffuse start.
    Recursive,
    /// The growing-memory filter whose gains freeze after `n_max` samples.
    MemoryLimited,
    /// Kalman filter with white-acceleration process noise `q`.
    Kalman,
    /// Kalman filter with state `[U, U̇, ΔUmax]` (or the Gauss–Markov SVME state): the SVME processed in the filter.
    Augmented,
    /// Schmidt (consider) filter: carries the SVME in its covariance without estimating it.
    Consider,
}

impl EstimatorKind {
    /// Every estimator, in display order.
    pub const ALL: [Self; 6] =
        [Self::FixedSample, Self::Recursive, Self::MemoryLimited, Self::Kalman, Self::Augmented, Self::Consider];

    /// Machine name, as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::FixedSample => "ls",
            Self::Recursive => "recursive",
            Self::MemoryLimited => "memory",
            Self::Kalman => "kalman",
            Self::Augmented => "augmented",
            Self::Consider => "consider",
        }
    }

    /// Parses a machine name (`fixed-sample` is accepted for `ls`).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name).or(match name {
            "fixed-sample" | "batch" => Some(Self::FixedSample),
            _ => None,
        })
    }

    /// Human-readable name.
    pub fn label(self) -> &'static str {
        match self {
            Self::FixedSample => "Fixed sample (LS)",
            Self::Recursive => "Recursive, growing memory",
            Self::MemoryLimited => "Recursive, memory-limited",
            Self::Kalman => "Kalman, process noise q",
            Self::Augmented => "Bias-augmented Kalman",
            Self::Consider => "Consider (Schmidt) filter",
        }
    }
}
