//! The budget view's state: the budget of the chosen estimators at the chosen time
//! ([`crate::analysis::budget::budget`]), and its two bar charts sorted, computed in the
//! update step only when the scenario, the estimators or the time change.

use crate::analysis::budget::{Budget, BudgetRow, RowKind, budget};
use crate::app::results::Results;
use crate::app::settings::Settings;
use crate::estimate::EstimatorKind;
use crate::model::{Scenario, ScenarioError};

/// One bar chart: a row per source and one for the noise, sorted by the first estimator's
/// share, largest first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Chart {
    /// The rows, top first: the source's name (or `noise`) and what the row is of.
    pub rows: Vec<(String, RowKind)>,
    /// Per estimator, its share of each row in %, in the order of `rows` (0 where the
    /// share is undefined: a zero total).
    pub bars: Vec<(EstimatorKind, Vec<f64>)>,
}

impl Chart {
    /// The chart of one quantity (`velocity` or position) from a budget's rows.
    fn of(budget: &Budget, kinds: &[EstimatorKind], velocity: bool) -> Self {
        let share = |r: &BudgetRow| {
            let v = if velocity { r.vel_share } else { r.pos_share };
            if v.is_finite() { 100.0 * v } else { 0.0 }
        };
        let parts =
            |kind: EstimatorKind| budget.rows.iter().filter(move |r| r.estimator == kind && r.kind != RowKind::Total);
        let Some(&first) = kinds.first() else { return Self::default() };
        let mut order: Vec<(String, RowKind, f64)> =
            parts(first).map(|r| (r.name.clone(), r.kind.clone(), share(r))).collect();
        // Largest first; ties keep the sources' order.
        order.sort_by(|a, b| b.2.total_cmp(&a.2));
        let bars = kinds
            .iter()
            .map(|&kind| {
                let values = order
                    .iter()
                    .map(|(_, row_kind, _)| parts(kind).find(|r| &r.kind == row_kind).map_or(0.0, share))
                    .collect();
                (kind, values)
            })
            .collect();
        Self { rows: order.into_iter().map(|(name, kind, _)| (name, kind)).collect(), bars }
    }
}

/// What the budget was computed for.
#[derive(Clone, Debug, PartialEq)]
struct BudgetKey {
    scenario: Scenario,
    kinds: Vec<EstimatorKind>,
    t_s: Option<f64>,
}

/// The budget view's state.
#[derive(Default)]
pub struct BudgetState {
    /// The budget, when the scenario allows one.
    pub budget: Option<Budget>,
    /// Why there is none.
    pub error: Option<ScenarioError>,
    /// Shares of the position error variance.
    pub position: Chart,
    /// Shares of the velocity error variance.
    pub velocity: Chart,
    built_for: Option<BudgetKey>,
    generation: u64,
}

/// The time of a budget at the cursor: the cursor, within the second to the last sample, s.
pub fn cursor_time(s: &Scenario, cursor_s: f64) -> f64 {
    let (t1, t_end) = (s.t_s(1), s.t_s(s.n_samples().saturating_sub(1)));
    if cursor_s.is_finite() { cursor_s.max(t1).min(t_end) } else { t_end }
}

impl BudgetState {
    /// Recomputes the budget when the scenario computed, the chosen estimators or the time changed.
    pub fn update(&mut self, settings: &Settings, results: &Results) {
        let s = &results.scenario;
        let b = &settings.budget;
        let key = BudgetKey {
            scenario: s.clone(),
            kinds: b.estimators.to_vec(),
            t_s: b.at_cursor.then(|| cursor_time(s, settings.cursor_s)),
        };
        if self.built_for.as_ref() == Some(&key) {
            return;
        }
        match budget(s, &key.kinds, key.t_s) {
            Ok(budget) => {
                self.position = Chart::of(&budget, &key.kinds, false);
                self.velocity = Chart::of(&budget, &key.kinds, true);
                self.budget = Some(budget);
                self.error = None;
            }
            Err(e) => {
                self.budget = None;
                self.position = Chart::default();
                self.velocity = Chart::default();
                self.error = Some(e);
            }
        }
        self.built_for = Some(key);
        self.generation += 1;
    }

    /// The rows of one estimator: its sources in order, the noise, the total.
    pub fn rows_of(&self, kind: EstimatorKind) -> impl Iterator<Item = &BudgetRow> {
        self.budget.iter().flat_map(|b| b.rows.iter()).filter(move |r| r.estimator == kind)
    }

    /// Counts the budgets computed (the charts refit when it changes).
    pub fn generation(&self) -> u64 {
        self.generation
    }
}
