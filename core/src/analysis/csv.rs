//! CSV text of error curves and Monte Carlo statistics, shared by the CLI and the app.
//!
//! Numbers are written with Rust's shortest round-trip formatting, so a file parses back
//! to the same `f64` values; very small and very large magnitudes in exponent form
//! (`3.009e-15`, not `0.000000000000003009`).

use std::fmt::Write as _;

use super::closed_form::ClosedForm;
use super::exact::ErrorCurves;
use super::monte_carlo::McResult;
use super::table;
use crate::model::Scenario;

/// Header of a curves file. `t` s; `e0`, `en` per unit `ΔUmax`, `v` 1/s per unit `ΔUmax`;
/// `psi*` SVME-induced covariances scaled by `σ_am²`; then the noise and total covariances.
pub const CURVES_HEADER: &str = "t,e0,v,en,psi0_11,psi0_12,psi0_22,psin_11,psin_12,psin_22,\
noise_psin_11,noise_psin_12,noise_psin_22,total_psin_11,total_psin_12,total_psin_22";

/// Header of a Monte Carlo file.
pub const MC_HEADER: &str = "t,mean_pos,rms_pos,rms_pos_lo,rms_pos_hi,mean_vel,rms_vel,rms_vel_lo,rms_vel_hi,\
exact_rms_pos,exact_rms_vel,nees,nees_lo,nees_hi";

fn row(text: &mut String, values: &[f64]) {
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            text.push(',');
        }
        write_number(text, *v);
    }
    text.push('\n');
}

/// One number, shortest round-trip: plain between 1e-4 and 1e16, else in exponent form.
pub fn write_number(text: &mut String, v: f64) {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-4..1e16).contains(&a) {
        let _ = write!(text, "{v}");
    } else {
        let _ = write!(text, "{v:e}");
    }
}

/// Header of a curves file with the conditioning monitor's flag: [`CURVES_HEADER`] then
/// `reliable` (1, or 0 where rounding decides the row: `analysis::conditioning`).
pub const CURVES_RELIABLE_HEADER: &str = "t,e0,v,en,psi0_11,psi0_12,psi0_22,psin_11,psin_12,psin_22,\
noise_psin_11,noise_psin_12,noise_psin_22,total_psin_11,total_psin_12,total_psin_22,reliable";

/// Header of a Monte Carlo file with the flag: [`MC_HEADER`] then `reliable`.
pub const MC_RELIABLE_HEADER: &str = "t,mean_pos,rms_pos,rms_pos_lo,rms_pos_hi,mean_vel,rms_vel,rms_vel_lo,rms_vel_hi,\
exact_rms_pos,exact_rms_vel,nees,nees_lo,nees_hi,reliable";

/// Header of a sweep file with the flag: [`SWEEP_HEADER`] then `reliable`.
pub const SWEEP_RELIABLE_HEADER: &str = "x,y,value,reliable";

/// One curves row (the [`CURVES_HEADER`] columns), with its line end.
pub fn curve_row(text: &mut String, p: &super::exact::CurvePoint) {
    let (p0, pn, nn, tot) = (p.svme_psi0, p.svme_psin, p.noise_psin, p.total_psin());
    row(
        text,
        &[
            p.t_s, p.e0, p.v, p.en, p0.p11, p0.p12, p0.p22, pn.p11, pn.p12, pn.p22, nn.p11, nn.p12, nn.p22, tot.p11,
            tot.p12, tot.p22,
        ],
    );
}

/// Ends a row just written by [`curve_row`] with the flag column.
pub fn push_flag(text: &mut String, reliable: bool) {
    if text.ends_with('\n') {
        text.pop();
    }
    text.push_str(if reliable { ",1\n" } else { ",0\n" });
}

/// Exact curves: every `every`-th point (and the last).
pub fn curves_csv(curves: &ErrorCurves, every: usize) -> String {
    table::curves_table(curves, every).to_csv()
}

/// A closed form sampled at `points` times evenly spaced over `(0, t_max]`, with the
/// continuous-limit white-noise covariance at the scenario's rate.
pub fn closed_form_csv(s: &Scenario, f: fn(f64, f64) -> ClosedForm, points: usize) -> String {
    table::closed_form_table(s, f, points).to_csv()
}

/// Monte Carlo statistics.
pub fn mc_csv(res: &McResult) -> String {
    table::mc_table(res).to_csv()
}

/// Header of a sweep file (long format, one row per grid point, x varying fastest).
pub const SWEEP_HEADER: &str = "x,y,value";

/// A sweep as long-format CSV; `NaN` where the metric is undefined.
pub fn sweep_csv(r: &super::sweep::SweepResult) -> String {
    table::sweep_table(r).to_csv()
}

/// Header of a radar plan file: the series (`truth`, `plots`, `estimate_<kind>`,
/// `mc_track_<i>`, `centre`, `truth_at_cursor`, `ellipse_<total|svme|noise>_<1|2>sigma`, `mc_scatter`),
/// time in s, east and north in m.
pub const PLAN_HEADER: &str = "series,t,x_m,y_m";

#[cfg(test)]
mod tests {
    use super::write_number;

    #[test]
    fn numbers_are_short_and_round_trip() {
        for (v, want) in [(3.009e-15, "3.009e-15"), (0.25, "0.25"), (60.0, "60"), (-2.5e20, "-2.5e20"), (0.0, "0")] {
            let mut s = String::new();
            write_number(&mut s, v);
            assert_eq!(s, want);
            assert_eq!(s.parse::<f64>().expect("parses"), v);
        }
    }
}
