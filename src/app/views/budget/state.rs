//! The budget view's state: the budget of the chosen estimators at the chosen time
//! ([`crate::analysis::budget::budget`]), and its two bar charts sorted, computed only when
//! the scenario, the estimators or the time change: in the update step when it is small
//! ([`FRAME_POINTS`]), else in the background, the last budget staying on screen (marked as
//! updating) meanwhile. At 1 kHz × 60 s with three sources a budget took ~0.5 s in the
//! frame, and again at every move of the cursor.

use crate::analysis::budget::{Budget, BudgetRow, BudgetSteps, RowKind};
use crate::app::background::{Job, Runner};
use crate::app::results::Results;
use crate::app::results::SLICE_POINTS;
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

/// Most points of a budget (all its per-source streams) computed within a frame: a few
/// milliseconds (a point of several sources costs ~0.5 µs natively). A larger budget is
/// computed in the background.
pub const FRAME_POINTS: usize = 10_000;

/// A budget as background work: its streams a slice of points at a time.
pub struct BudgetJob(BudgetSteps);

impl Job for BudgetJob {
    type Output = Budget;

    /// Its streams: the scenario's and one without each source, for each estimator.
    fn total(&self) -> usize {
        self.0.progress().1
    }

    fn done(&self) -> usize {
        self.0.progress().0
    }

    fn is_done(&self) -> bool {
        self.0.is_done()
    }

    fn step(&mut self) {
        self.0.step(SLICE_POINTS);
    }

    fn run_all(&mut self, progress: &mut dyn FnMut(usize) -> bool) -> bool {
        while !self.0.step(SLICE_POINTS) {
            if !progress(self.done()) {
                return false;
            }
        }
        progress(self.total())
    }

    fn output(self) -> Budget {
        self.0.finish()
    }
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
    /// A budget being computed in the background, and what for.
    runner: Runner<BudgetJob>,
    pending: Option<BudgetKey>,
    /// Counts the budgets started in the background (a result carries its count).
    started: u64,
}

/// The time of a budget at the cursor: the cursor, within the second to the last sample, s.
pub fn cursor_time(s: &Scenario, cursor_s: f64) -> f64 {
    let (t1, t_end) = (s.t_s(1), s.t_s(s.n_samples().saturating_sub(1)));
    if cursor_s.is_finite() { cursor_s.max(t1).min(t_end) } else { t_end }
}

impl BudgetState {
    /// Recomputes the budget when the scenario computed, the chosen estimators or the time
    /// changed. A budget under way in the background is not cancelled by a further change:
    /// it finishes and is shown, then the latest is computed, so that the budget keeps
    /// following the cursor while it is dragged.
    pub fn update(&mut self, settings: &Settings, results: &Results) {
        if let Some((started, budget)) = self.runner.poll(8.0)
            && started == self.started
            && let Some(key) = self.pending.take()
        {
            self.show(Ok(budget), key);
        }
        let s = &results.scenario;
        let b = &settings.budget;
        let key = BudgetKey {
            scenario: s.clone(),
            kinds: b.estimators.to_vec(),
            t_s: b.at_cursor.then(|| cursor_time(s, settings.cursor_s)),
        };
        if self.built_for.as_ref() == Some(&key) {
            // Back at the budget shown: what is under way is for another.
            self.runner.cancel();
            self.pending = None;
            return;
        }
        if self.runner.is_running() {
            return;
        }
        match BudgetSteps::new(s, &key.kinds, key.t_s) {
            Err(e) => self.show(Err(e), key),
            Ok(mut steps) if steps.work_points() <= FRAME_POINTS => {
                while !steps.step(usize::MAX) {}
                self.show(Ok(steps.finish()), key);
            }
            Ok(steps) => {
                self.started += 1;
                self.runner.start(BudgetJob(steps), self.started);
                self.pending = Some(key);
            }
        }
    }

    /// Whether a budget is being computed in the background (the one shown is of earlier
    /// settings, or there is none yet).
    pub fn is_updating(&self) -> bool {
        self.runner.is_running()
    }

    fn show(&mut self, result: Result<Budget, ScenarioError>, key: BudgetKey) {
        match result {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::budget::budget;
    use crate::app::results::compute;
    use crate::model::{Source, SourceModel};

    fn text(b: Option<&Budget>) -> String {
        // By the exact text: a total row's "without" is NaN, which no `==` equals.
        format!("{b:?}")
    }

    /// A budget too large for a frame is computed in the background, the update step
    /// staying short; a change while it runs does not cancel it: it is shown, then the
    /// latest settings' budget, each the budget computed directly.
    #[test]
    fn a_large_budget_comes_from_the_background_and_follows_the_latest_settings() {
        let mut settings = Settings::default();
        settings.scenario.rate_hz = 50.0;
        settings.scenario.sigma_n = 0.3;
        settings.scenario.extra_sources =
            vec![Source::new("b", SourceModel::Sine, 20.0, 0.5), Source::new("c", SourceModel::Linear, 60.0, 0.5)];
        let results = compute(&settings);
        let s = &results.scenario;
        let kinds = settings.budget.estimators.to_vec();
        let work = BudgetSteps::new(s, &kinds, None).expect("valid").work_points();
        assert!(work > FRAME_POINTS, "{work} points fit a frame");
        let at_end = budget(s, &kinds, None).expect("valid");
        let at_cursor = budget(s, &kinds, Some(cursor_time(s, 21.7))).expect("valid");
        let mut st = BudgetState::default();
        st.update(&settings, &results);
        assert!(st.is_updating() && st.budget.is_none());
        // The cursor moves while the first is computed.
        settings.budget.at_cursor = true;
        settings.cursor_s = 21.7;
        let mut shown = Vec::new();
        let mut seen = st.generation();
        for _ in 0..100_000 {
            st.update(&settings, &results);
            if st.generation() != seen {
                seen = st.generation();
                shown.push(text(st.budget.as_ref()));
            }
            if !st.is_updating() {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        assert!(!st.is_updating());
        assert_eq!(shown, vec![text(Some(&at_end)), text(Some(&at_cursor))]);
        // Back at a budget shown: nothing is computed.
        st.update(&settings, &results);
        assert!(!st.is_updating());
        assert_eq!(st.generation(), seen);
    }

    /// An invalid scenario is said by name at once, and the last budget goes.
    #[test]
    fn an_invalid_scenario_is_said_by_name_at_once() {
        let settings = Settings::default();
        let results = compute(&settings);
        let mut st = BudgetState::default();
        st.update(&settings, &results);
        assert!(st.budget.is_some() && !st.is_updating());
        let mut bad = results.scenario.clone();
        bad.t_max_s = f64::NAN;
        let bad_results = Results { scenario: bad, ..compute(&settings) };
        st.update(&settings, &bad_results);
        assert!(st.budget.is_none() && !st.is_updating());
        assert_eq!(st.error.as_ref().map(|e| e.field), Some("t_max_s"));
    }
}
