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
use super::sources::{SourcesPoint, sources_at};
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
    s.validate()?;
    check_time(s, t_s)?;
    let mut rows = Vec::new();
    let mut t_at = s.t_s(s.n_samples() - 1);
    for &kind in kinds {
        if let Some((p, without)) = budget_point(s, kind, t_s) {
            t_at = p.t_s;
            rows.extend(rows_of(s, kind, &p, &without));
        }
    }
    Ok(Budget { t_s: t_at, rows })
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
