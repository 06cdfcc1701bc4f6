//! What the budget view remembers: its estimators, its time and the highlighted source.

use serde::{Deserialize, Serialize};

use crate::estimate::{EstimatorKind, EstimatorSet};

/// The budget view's choices.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BudgetSettings {
    /// The estimators whose budgets are shown.
    pub estimators: EstimatorSet,
    /// At the tracks view's cursor (`true`) or at the end of tracking.
    pub at_cursor: bool,
    /// The source highlighted (by name) in the budget and in the error view's "by source" mode.
    pub highlight: Option<String>,
}

impl Default for BudgetSettings {
    /// The growing-memory filter, which ignores the sources, beside the bias-augmented
    /// filter, which models them.
    fn default() -> Self {
        Self {
            estimators: EstimatorSet::of(&[EstimatorKind::Recursive, EstimatorKind::Augmented]),
            at_cursor: false,
            highlight: None,
        }
    }
}

impl BudgetSettings {
    /// Highlights `name`, or clears the highlight when it is `name` already.
    pub fn toggle_highlight(&mut self, name: &str) {
        if self.highlight.as_deref() == Some(name) {
            self.highlight = None;
        } else {
            self.highlight = Some(name.to_owned());
        }
    }
}
