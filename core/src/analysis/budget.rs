//! The error budget: each source's share of an estimator's error variance at one time.
//!
//! From the exact per-source curves ([`super::sources`]): the covariance at the chosen
//! time is `Ψ = Σ_j Ψ_j + Ψ_noise` (independent sources add in covariance), so each
//! source's share of the position variance is `Ψ_j,11 / Ψ_11` and of the velocity variance
//! `Ψ_j,22 / Ψ_22`; the shares of the sources and the noise add up to 1. Nothing is sampled.
//!
//! "What if this source were removed": the total RMS of the scenario without that source,
//! computed afresh ([`Scenario::without_source`]): for the filters that model the source
//! (bias-augmented, consider) the design changes too, so this is not simply the total
//! minus the source's part. For the noise row it is the total without the noise's part at
//! the same gains (a noise-free design is a different filter, and `σ_n = 0` has no
//! design variance); for the total row it is `NaN` (nothing removed).
//!
//! CSV (`svme-lab budget`, [`Budget::to_csv`]): `source,estimator,pos_rms,vel_rms,
//! pos_share,vel_share,pos_rms_without,vel_rms_without`, a row per source (by name), then
//! `noise` and `total`, per estimator; RMS in u and u/s, shares as fractions.

use std::fmt::Write as _;

use super::csv::write_number;
use super::sources::{SourcesPoint, SourcesStream, is_after, sources_at};
use crate::estimate::EstimatorKind;
use crate::estimate::filter::Sym2;
use crate::model::scenario::number_text;
use crate::model::{Scenario, ScenarioError};

/// Header of a budget file.
pub const BUDGET_HEADER: &str = "source,estimator,pos_rms,vel_rms,pos_share,vel_share,pos_rms_without,vel_rms_without";

/// What a budget row is of.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RowKind {
    /// Source `i` of [`Scenario::sources`].
    Source(usize),
    /// The white noise.
    Noise,
    /// The total.
    Total,
}

/// One row of a budget.
#[derive(Clone, Debug, PartialEq)]
pub struct BudgetRow {
    /// The source's name, `noise` or `total`.
    pub name: String,
    /// What the row is of.
    pub kind: RowKind,
    /// The estimator.
    pub estimator: EstimatorKind,
    /// The covariance of (position at `t_s`, velocity) from this part, u², u²/s, u²/s².
    pub cov: Sym2,
    /// RMS position error, u.
    pub pos_rms: f64,
    /// RMS velocity error, u/s.
    pub vel_rms: f64,
    /// Share of the total position error variance (0 … 1; `NaN` when the total is 0).
    pub pos_share: f64,
    /// Share of the total velocity error variance.
    pub vel_share: f64,
    /// Total RMS position error without this part, u (`NaN` for the total row).
    pub pos_rms_without: f64,
    /// Total RMS velocity error without this part, u/s.
    pub vel_rms_without: f64,
}

/// The budget of one or more estimators at one time.
#[derive(Clone, Debug, PartialEq)]
pub struct Budget {
    /// Time of the sample the budget is at, s.
    pub t_s: f64,
    /// Rows: per estimator, the sources in order, then `noise`, then `total`.
    pub rows: Vec<BudgetRow>,
}

fn share(part: f64, total: f64) -> f64 {
    if total > 0.0 { part / total } else { f64::NAN }
}

fn rms(v: f64) -> f64 {
    v.max(0.0).sqrt()
}

/// The budget rows of one estimator from its per-source point at the chosen time, with
/// the totals of the scenario without each source (`without[j]`).
pub fn rows_of(s: &Scenario, kind: EstimatorKind, p: &SourcesPoint, without: &[Sym2]) -> Vec<BudgetRow> {
    let total = p.total();
    let names: Vec<String> = s.sources().into_iter().map(|src| src.name).collect();
    let mut rows = Vec::with_capacity(p.sources.len() + 2);
    let row = |name: String, kind_row: RowKind, cov: Sym2, w: Option<Sym2>| BudgetRow {
        name,
        kind: kind_row,
        estimator: kind,
        cov,
        pos_rms: rms(cov.p11),
        vel_rms: rms(cov.p22),
        pos_share: share(cov.p11, total.p11),
        vel_share: share(cov.p22, total.p22),
        pos_rms_without: w.map_or(f64::NAN, |w| rms(w.p11)),
        vel_rms_without: w.map_or(f64::NAN, |w| rms(w.p22)),
    };
    for (j, cov) in p.sources.iter().enumerate() {
        let name = names.get(j).cloned().unwrap_or_else(|| format!("source {j}"));
        rows.push(row(name, RowKind::Source(j), *cov, without.get(j).copied()));
    }
    rows.push(row("noise".to_owned(), RowKind::Noise, p.noise, Some(p.svme())));
    rows.push(row("total".to_owned(), RowKind::Total, total, None));
    rows
}

/// Checks a budget time: `None` (the last sample) or a time from the second sample to
/// the last, s.
pub fn check_time(s: &Scenario, t_s: Option<f64>) -> Result<(), ScenarioError> {
    let Some(t) = t_s else { return Ok(()) };
    let (t1, t_end) = (s.t_s(1), s.t_s(s.n_samples() - 1));
    if t.is_finite() && t >= t1 * (1.0 - 1e-12) && t <= s.t_max_s {
        Ok(())
    } else {
        Err(ScenarioError {
            field: "t",
            value: number_text(t),
            range: if t_end > 0.0 {
                "must be a time from the second sample (1 / rate_hz) to t_max_s, s"
            } else {
                "must be a time within the track, s"
            },
        })
    }
}

/// The per-source point of `kind` at `t_s` (the last sample at or before it; the last
/// sample for `None`) and the totals of the scenario without each source at that sample.
pub fn budget_point(s: &Scenario, kind: EstimatorKind, t_s: Option<f64>) -> Option<(SourcesPoint, Vec<Sym2>)> {
    let p = sources_at(s, kind, t_s)?;
    let without = (0..s.n_sources())
        .map(|j| sources_at(&s.without_source(j), kind, Some(p.t_s)).map_or(Sym2::default(), |q| q.total()))
        .collect();
    Some((p, without))
}

/// The budget of `kinds` for a valid scenario at `t_s` (`None`: the last sample).
pub fn budget(s: &Scenario, kinds: &[EstimatorKind], t_s: Option<f64>) -> Result<Budget, ScenarioError> {
    let mut steps = BudgetSteps::new(s, kinds, t_s)?;
    while !steps.step(usize::MAX) {}
    Ok(steps.finish())
}

/// A [`budget`] computed a few points at a time ([`BudgetSteps::step`]), so that an app
/// can spread it over frames or run it beside them: for each estimator its per-source
/// stream up to the time, then the stream of the scenario without each source up to the
/// same sample ([`budget_point`]). The same numbers however it is stepped.
#[derive(Debug)]
pub struct BudgetSteps {
    s: Scenario,
    kinds: Vec<EstimatorKind>,
    t_s: Option<f64>,
    /// The estimator being computed (an index into `kinds`).
    kind_index: usize,
    /// The stream being computed: 0 the scenario's, `j + 1` the scenario without source `j`.
    part: usize,
    stream: Option<SourcesStream>,
    /// The stream's last point not after its time.
    last: Option<SourcesPoint>,
    /// The estimator's point at the time (after its part 0).
    point: Option<SourcesPoint>,
    /// The totals without each source so far.
    without: Vec<Sym2>,
    rows: Vec<BudgetRow>,
    t_at: f64,
}

impl BudgetSteps {
    /// The budget of `kinds` for `s` at `t_s` (`None`: the last sample), nothing computed
    /// yet; an invalid scenario or time is refused here, by name.
    pub fn new(s: &Scenario, kinds: &[EstimatorKind], t_s: Option<f64>) -> Result<Self, ScenarioError> {
        s.validate()?;
        check_time(s, t_s)?;
        Ok(Self {
            s: s.clone(),
            kinds: kinds.to_vec(),
            t_s,
            kind_index: 0,
            part: 0,
            stream: None,
            last: None,
            point: None,
            without: Vec::new(),
            rows: Vec::new(),
            t_at: s.t_s(s.n_samples() - 1),
        })
    }

    /// Points to compute in all, at most: every stream up to the last sample.
    pub fn work_points(&self) -> usize {
        self.kinds.len().saturating_mul(1 + self.s.n_sources()).saturating_mul(self.s.n_samples())
    }

    /// Streams finished so far and in all (at most: an estimator without a point at the
    /// time skips its other streams).
    pub fn progress(&self) -> (usize, usize) {
        let per_kind = 1 + self.s.n_sources();
        (self.kind_index * per_kind + self.part, self.kinds.len() * per_kind)
    }

    /// Whether every estimator is done.
    pub fn is_done(&self) -> bool {
        self.kind_index >= self.kinds.len()
    }

    /// Computes at most `max_points` more points (at least one while any are left); true
    /// when the budget is complete.
    pub fn step(&mut self, max_points: usize) -> bool {
        let mut left = max_points.max(1);
        while left > 0 && !self.is_done() {
            let kind = self.kinds[self.kind_index];
            let limit = if self.part == 0 { self.t_s } else { self.point.as_ref().map(|p| p.t_s) };
            let stream = self.stream.get_or_insert_with(|| {
                let target = if self.part == 0 { self.s.clone() } else { self.s.without_source(self.part - 1) };
                SourcesStream::new(&target, kind)
            });
            let mut ended = false;
            while left > 0 {
                left -= 1;
                match stream.next() {
                    Some(q) if !is_after(q.t_s, limit) => self.last = Some(q),
                    _ => {
                        ended = true;
                        break;
                    }
                }
            }
            if ended {
                self.end_stream(kind);
            }
        }
        self.is_done()
    }

    /// The current stream has reached its time: its point is kept, the next stream is due.
    fn end_stream(&mut self, kind: EstimatorKind) {
        self.stream = None;
        let last = self.last.take();
        if self.part == 0 {
            match last {
                // No sample at the time: the estimator has no rows.
                None => self.next_kind(),
                Some(p) => {
                    self.point = Some(p);
                    self.without.clear();
                    self.part = 1;
                }
            }
        } else {
            self.without.push(last.map_or(Sym2::default(), |q| q.total()));
            self.part += 1;
        }
        if self.part > self.s.n_sources() {
            if let Some(p) = self.point.take() {
                self.t_at = p.t_s;
                self.rows.extend(rows_of(&self.s, kind, &p, &self.without));
            }
            self.next_kind();
        }
    }

    fn next_kind(&mut self) {
        self.kind_index += 1;
        self.part = 0;
        self.point = None;
    }

    /// The budget (complete once [`step`](Self::step) has said so).
    pub fn finish(self) -> Budget {
        Budget { t_s: self.t_at, rows: self.rows }
    }
}

impl Budget {
    /// The CSV text ([`BUDGET_HEADER`], then a line per row).
    pub fn to_csv(&self) -> String {
        let mut text = String::with_capacity(64 * (self.rows.len() + 1));
        text.push_str(BUDGET_HEADER);
        text.push('\n');
        for r in &self.rows {
            let _ = write!(text, "{},{}", r.name, r.estimator.name());
            for v in [r.pos_rms, r.vel_rms, r.pos_share, r.vel_share, r.pos_rms_without, r.vel_rms_without] {
                text.push(',');
                write_number(&mut text, v);
            }
            text.push('\n');
        }
        text
    }
}

/// Share of source `index`'s position (`velocity = false`) or velocity variance in the total
/// of `kind` at the last sample (`NaN` for a source that does not exist or a zero total).
pub fn source_share(s: &Scenario, kind: EstimatorKind, index: usize, velocity: bool) -> f64 {
    let Some(p) = sources_at(s, kind, None) else { return f64::NAN };
    let total = p.total();
    let Some(part) = p.sources.get(index) else { return f64::NAN };
    if velocity { share(part.p22, total.p22) } else { share(part.p11, total.p11) }
}
