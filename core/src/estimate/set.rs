//! A set of estimators (which ones a view shows, a study runs), in display order.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::EstimatorKind;

/// A set of [`EstimatorKind`]s; iterates in [`EstimatorKind::ALL`] order. Written as a
/// list of names (`["fixed-sample", "recursive"]`); read from that or from the six flags
/// in `ALL` order that earlier app stores hold.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct EstimatorSet {
    bits: u8,
}

impl EstimatorSet {
    /// No estimator.
    pub const NONE: Self = Self { bits: 0 };

    /// Every estimator.
    pub const ALL: Self = Self { bits: (1 << EstimatorKind::ALL.len()) - 1 };

    /// Exactly these estimators.
    pub fn of(kinds: &[EstimatorKind]) -> Self {
        let mut set = Self::NONE;
        for &k in kinds {
            set.set(k, true);
        }
        set
    }

    fn bit(kind: EstimatorKind) -> u8 {
        let i = EstimatorKind::ALL.iter().position(|&k| k == kind).unwrap_or(0);
        1 << i
    }

    /// Is `kind` in the set?
    pub fn contains(self, kind: EstimatorKind) -> bool {
        self.bits & Self::bit(kind) != 0
    }

    /// Adds (`on`) or removes `kind`.
    pub fn set(&mut self, kind: EstimatorKind, on: bool) {
        if on {
            self.bits |= Self::bit(kind);
        } else {
            self.bits &= !Self::bit(kind);
        }
    }

    /// The set without `kind`.
    pub fn without(mut self, kind: EstimatorKind) -> Self {
        self.set(kind, false);
        self
    }

    /// The estimators in the set, in display order.
    pub fn iter(self) -> impl Iterator<Item = EstimatorKind> {
        EstimatorKind::ALL.into_iter().filter(move |&k| self.contains(k))
    }

    /// The estimators in the set, in display order.
    pub fn to_vec(self) -> Vec<EstimatorKind> {
        self.iter().collect()
    }

    /// How many estimators are in the set.
    pub fn len(self) -> usize {
        self.bits.count_ones() as usize
    }

    /// Is the set empty?
    pub fn is_empty(self) -> bool {
        self.bits == 0
    }
}

impl Serialize for EstimatorSet {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.iter())
    }
}

impl<'de> Deserialize<'de> for EstimatorSet {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Stored {
            Names(Vec<EstimatorKind>),
            Flags([bool; 6]),
        }
        Ok(match Stored::deserialize(deserializer) {
            Ok(Stored::Names(kinds)) => Self::of(&kinds),
            Ok(Stored::Flags(flags)) => {
                let on: Vec<EstimatorKind> =
                    EstimatorKind::ALL.into_iter().zip(flags).filter(|(_, on)| *on).map(|(k, _)| k).collect();
                Self::of(&on)
            }
            Err(_) => {
                return Err(serde::de::Error::custom(
                    "expected a list of estimator names (fixed-sample, recursive, memory-limited, kalman, augmented, consider) or six true/false flags",
                ));
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_legacy_flags_read_the_same() {
        let names: EstimatorSet = serde_json::from_str(r#"["recursive","kalman"]"#).expect("names");
        let flags: EstimatorSet = serde_json::from_str("[false,true,false,true,false,false]").expect("flags");
        assert_eq!(names, flags);
        assert_eq!(names.to_vec(), vec![EstimatorKind::Recursive, EstimatorKind::Kalman]);
        assert_eq!(serde_json::to_string(&names).expect("json"), r#"["recursive","kalman"]"#);
        assert!(serde_json::from_str::<EstimatorSet>(r#"["nope"]"#).is_err());
        assert!(serde_json::from_str::<EstimatorSet>("[true,false]").is_err());
    }

    #[test]
    fn set_and_clear() {
        let mut s = EstimatorSet::NONE;
        for k in EstimatorKind::ALL {
            s.set(k, true);
            assert!(s.contains(k));
        }
        assert_eq!(s, EstimatorSet::ALL);
        assert_eq!(s.len(), 6);
        s.set(EstimatorKind::Consider, false);
        assert!(!s.contains(EstimatorKind::Consider));
        assert_eq!(s.len(), 5);
    }
}
