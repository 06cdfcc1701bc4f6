//! Results as named columns of numbers: the CLI writes them as CSV, the Python package
//! hands them over as arrays. One builder per result, so both see the same numbers.

use super::closed_form::{ClosedForm, noise_continuous};
use super::exact::ErrorCurves;
use super::monte_carlo::McResult;
use super::sweep::SweepResult;
use crate::model::Scenario;

/// Columns of equal length, each with its name.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Column names, in order.
    pub header: Vec<&'static str>,
    /// The columns, in the header's order.
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// An empty table with the columns of a CSV header (`a,b,c`).
    pub fn new(header: &'static str) -> Self {
        let header: Vec<&'static str> = header.split(',').collect();
        let columns = vec![Vec::new(); header.len()];
        Self { header, columns }
    }

    /// Appends one row (one value per column).
    pub fn push(&mut self, row: &[f64]) {
        for (c, &v) in self.columns.iter_mut().zip(row) {
            c.push(v);
        }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// As CSV: the header, then one line per row; numbers in Rust's shortest round-trip form
    /// ([`super::csv::write_number`]).
    pub fn to_csv(&self) -> String {
        let mut text = String::with_capacity(self.rows() * self.columns.len() * 20 + 256);
        text.push_str(&self.header.join(","));
        text.push('\n');
        for i in 0..self.rows() {
            for (j, c) in self.columns.iter().enumerate() {
                if j > 0 {
                    text.push(',');
                }
                super::csv::write_number(&mut text, c[i]);
            }
            text.push('\n');
        }
        text
    }
}

/// Exact curves: every `every`-th point (and the last), with the `curves` CSV columns.
pub fn curves_table(curves: &ErrorCurves, every: usize) -> Table {
    let every = every.max(1);
    let mut t = Table::new(super::csv::CURVES_HEADER);
    let last = curves.points.len().saturating_sub(1);
    for (j, p) in curves.points.iter().enumerate() {
        if j % every != 0 && j != last {
            continue;
        }
        let (p0, pn, nn, tot) = (p.svme_psi0, p.svme_psin, p.noise_psin, p.total_psin());
        t.push(&[
            p.t_s, p.e0, p.v, p.en, p0.p11, p0.p12, p0.p22, pn.p11, pn.p12, pn.p22, nn.p11, nn.p12, nn.p22, tot.p11,
            tot.p12, tot.p22,
        ]);
    }
    t
}

/// A closed form sampled at `points` times evenly spaced over `(0, t_max]`, with the
/// continuous-limit white-noise covariance at the scenario's rate.
pub fn closed_form_table(s: &Scenario, f: fn(f64, f64) -> ClosedForm, points: usize) -> Table {
    let mut t = Table::new(super::csv::CURVES_HEADER);
    let var = s.sigma_am * s.sigma_am;
    for k in 1..=points {
        let tk = s.t_max_s * k as f64 / points as f64;
        let cf = f(tk, s.tn_s);
        let (_, nn) = noise_continuous(tk, s.rate_hz, s.sigma_n);
        let (p0, pn) = (cf.psi0.scaled(var), cf.psin.scaled(var));
        let tot = pn.plus(&nn);
        t.push(&[
            tk, cf.e0, cf.v, cf.en, p0.p11, p0.p12, p0.p22, pn.p11, pn.p12, pn.p22, nn.p11, nn.p12, nn.p22, tot.p11,
            tot.p12, tot.p22,
        ]);
    }
    t
}

/// Monte Carlo statistics, with the `mc` CSV columns.
pub fn mc_table(res: &McResult) -> Table {
    let mut t = Table::new(super::csv::MC_HEADER);
    for p in &res.points {
        t.push(&[
            p.t_s,
            p.mean_pos,
            p.rms_pos,
            p.rms_pos_lo,
            p.rms_pos_hi,
            p.mean_vel,
            p.rms_vel,
            p.rms_vel_lo,
            p.rms_vel_hi,
            p.exact_rms_pos,
            p.exact_rms_vel,
            p.nees,
            p.nees_lo,
            p.nees_hi,
        ]);
    }
    t
}

/// A sweep in long format (`x,y,value`, x varying fastest); `NaN` where undefined.
pub fn sweep_table(r: &SweepResult) -> Table {
    let mut t = Table::new(super::csv::SWEEP_HEADER);
    for (iy, &y) in r.ys.iter().enumerate() {
        for (ix, &x) in r.xs.iter().enumerate() {
            t.push(&[x, y, r.get(ix, iy)]);
        }
    }
    t
}

/// An estimator's exact curves, every `every`-th point (and the last), with the
/// conditioning monitor's `reliable` column (1, or 0 where rounding decides the row) and
/// the monitor itself, for its warning: the `curves` CSV of an estimator.
pub fn monitored_curves_table(
    s: &Scenario,
    kind: crate::estimate::EstimatorKind,
    every: usize,
) -> (Table, super::conditioning::CurvesMonitor) {
    let every = every.max(1);
    let mut t = Table::new(super::csv::CURVES_RELIABLE_HEADER);
    let mut monitor = super::conditioning::CurvesMonitor::new(s, kind);
    let stream = super::exact::CurveStream::monitored(s, kind);
    let last = stream.len_points().saturating_sub(1);
    for (j, m) in stream.enumerate() {
        monitor.add(m.point.t_s, m.sensitivity);
        if j % every != 0 && j != last {
            continue;
        }
        let p = &m.point;
        let (p0, pn, nn, tot) = (p.svme_psi0, p.svme_psin, p.noise_psin, p.total_psin());
        let ok = if super::conditioning::is_reliable(m.sensitivity) { 1.0 } else { 0.0 };
        t.push(&[
            p.t_s, p.e0, p.v, p.en, p0.p11, p0.p12, p0.p22, pn.p11, pn.p12, pn.p22, nn.p11, nn.p12, nn.p22, tot.p11,
            tot.p12, tot.p22, ok,
        ]);
    }
    (t, monitor)
}

/// Monte Carlo statistics with the `reliable` column of the estimator's exact curve at each
/// sample (the runs use the same rounded gains), and the monitor for its warning: the `mc`
/// CSV.
pub fn monitored_mc_table(s: &Scenario, res: &McResult) -> (Table, super::conditioning::CurvesMonitor) {
    let plain = mc_table(res);
    let mut monitor = super::conditioning::CurvesMonitor::new(s, res.kind);
    // The monitor streams; its flags are kept only at the output times (the same
    // arithmetic as the Monte Carlo's times, so equal floats).
    let mut flags = Vec::with_capacity(res.points.len());
    let mut wanted = res.points.iter().map(|p| p.t_s).peekable();
    for m in super::exact::CurveStream::monitored(s, res.kind) {
        monitor.add(m.point.t_s, m.sensitivity);
        if wanted.next_if(|&t| t == m.point.t_s).is_some() {
            flags.push(if super::conditioning::is_reliable(m.sensitivity) { 1.0 } else { 0.0 });
        }
    }
    let mut t = Table::new(super::csv::MC_RELIABLE_HEADER);
    t.columns = plain.columns;
    flags.resize(plain_rows(&t), 1.0);
    t.columns.push(flags);
    (t, monitor)
}

fn plain_rows(t: &Table) -> usize {
    t.columns.first().map_or(0, Vec::len)
}
