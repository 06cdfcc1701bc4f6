//! Serde forms of a study's names: estimators, metrics and sweep axes are written as on the
//! command line (`recursive`, `total_rms_vel`, `tn:10..600:log:40`), so that a study file
//! reads like the commands it stands for and a hand-written one needs no enum spellings.

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serializer};

use crate::analysis::sweep::{Metric, SweepAxis};
use crate::estimate::EstimatorKind;

/// The estimator names accepted, for messages.
pub const ESTIMATOR_NAMES: &str = "ls, recursive, memory, kalman, augmented, consider";

/// Parses an estimator name: the CLI's (`ls`, `memory`…) or the enum's kebab-case form.
pub fn estimator_from_name(name: &str) -> Option<EstimatorKind> {
    EstimatorKind::from_name(name).or(match name {
        "memory-limited" => Some(EstimatorKind::MemoryLimited),
        _ => None,
    })
}

/// One estimator, by name.
pub mod estimator {
    use super::*;

    /// Writes the CLI name.
    pub fn serialize<S: Serializer>(k: &EstimatorKind, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(k.name())
    }

    /// Reads a name.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<EstimatorKind, D::Error> {
        let name = String::deserialize(d)?;
        estimator_from_name(&name)
            .ok_or_else(|| D::Error::custom(format!("unknown estimator '{name}': one of {ESTIMATOR_NAMES}")))
    }
}

/// A list of estimators, by name.
pub mod estimators {
    use super::*;

    /// Writes the CLI names.
    pub fn serialize<S: Serializer>(ks: &[EstimatorKind], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(ks.iter().map(|k| k.name()))
    }

    /// Reads names.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<EstimatorKind>, D::Error> {
        let names = Vec::<String>::deserialize(d)?;
        names
            .iter()
            .map(|name| {
                estimator_from_name(name)
                    .ok_or_else(|| D::Error::custom(format!("unknown estimator '{name}': one of {ESTIMATOR_NAMES}")))
            })
            .collect()
    }
}

/// A sweep metric, by name.
pub mod metric {
    use super::*;

    /// Writes the CLI name.
    pub fn serialize<S: Serializer>(m: &Metric, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&m.spec())
    }

    /// Reads a name.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Metric, D::Error> {
        let name = String::deserialize(d)?;
        Metric::from_name(&name).ok_or_else(|| {
            let names = Metric::ALL.map(Metric::name).join(", ");
            D::Error::custom(format!("unknown metric '{name}': one of {names}, share_pos:I, share_vel:I"))
        })
    }
}

/// A sweep axis, as its `name:lo..hi:lin|log:n` text.
pub mod axis {
    use super::*;
    use crate::analysis::sweep::SweepError;

    /// Writes the axis text.
    pub fn serialize<S: Serializer>(a: &SweepAxis, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&a.spec())
    }

    /// Reads and checks an axis text.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<SweepAxis, D::Error> {
        let text = String::deserialize(d)?;
        SweepAxis::parse(&text).map_err(|e| match e {
            SweepError::Axis { problem, .. } => D::Error::custom(format!("'{text}': {problem}")),
            other => D::Error::custom(other.to_string()),
        })
    }
}
