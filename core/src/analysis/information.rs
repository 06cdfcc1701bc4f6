//! The bias-augmented filter's end point in information form: what a sweep computes once
//! per row, and then per cell in a few operations.
//!
//! Without process noise (`q = 0`), calibrations or a Gauss–Markov SVME, the augmented
//! filter's state `[U, U̇, β]` has no process noise, and its exact two-point start is the
//! posterior of a diffuse `[U, U̇]` and the prior `β ~ (0, σ_am²)`: the filter is, in exact
//! arithmetic, the batch least-squares estimate with that prior. With the time centred on
//! the samples' mean `t̄` (`τ = t − t̄`), the line's Gram matrix `G = Σ [1, τ][1, τ]ᵀ`, the
//! least-squares fit `w` of the shape `s(t)` on `[1, τ]` and its residual sum of squares
//! `ρ = Σ (s − w₀ − w₁τ)²`, and `v = σ_am²/r` (`r` the design variance, `σ_n²` or 1 when
//! `σ_n = 0`), the Schur complement of the β entry gives, for the line `[U(t̄), U̇]`:
//!
//! * SVME response per unit `ΔUmax`: `w / (1 + vρ)`;
//! * white-noise covariance: `σ_n² · (G⁻¹ + w·wᵀ · ρ·v² / (1 + vρ)²)`;
//! * the filter's reported covariance: `r · (G⁻¹ + w·wᵀ · v / (1 + vρ))`;
//!
//! moved to the last sample by `U(t) = U(t̄) + (t − t̄)·U̇`. `G`, `w` and `ρ` depend on the
//! sample times and the shape only, not on `σ_n` or `σ_am`: a sweep row along either
//! costs one pass over the samples, and every cell a handful of operations. All the terms
//! are sums of positive parts (no cancellation), and for the linear and constant shapes,
//! which lie in the span of the line, `w` is exact and `ρ = 0` exactly, where the
//! recursion's curve is decided by rounding once `σ_am ≫ σ_n` (the conditioning monitor
//! flags it). Sign convention as everywhere: error = estimate − truth.

use super::exact::{CurvePoint, finish};
use crate::estimate::filter::Sym2;
use crate::model::{Scenario, SvmeModel};

/// What the augmented filter's end point needs of a scenario: its sample times and its
/// shape, nothing of `σ_n` or `σ_am`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AugmentedGeometry {
    /// Time of the last sample, s.
    t_end_s: f64,
    /// The centring time `t̄` (the samples' mean), s.
    t_mean_s: f64,
    /// `G⁻¹` for `[U(t̄), U̇]`, s⁰, s⁻¹, s⁻².
    g_inv: Sym2,
    /// Least-squares fit of the shape on `[1, τ]`: value at `t̄`, slope (1/s).
    fit: [f64; 2],
    /// Residual sum of squares of that fit.
    rho: f64,
}

/// Does the information form give the augmented filter's end point for this scenario?
/// A single source with a shape model (not Gauss–Markov), `q = 0`, no calibrations, and
/// at least two samples.
pub fn applies(s: &Scenario) -> bool {
    s.is_single_source()
        && s.svme.is_shape()
        && s.estimators.q == 0.0
        && s.estimators.calibration.is_none()
        && s.n_samples() >= 2
}

/// A sum with Neumaier's compensation: a row of a sweep can hold two million samples.
#[derive(Clone, Copy, Debug, Default)]
struct Sum {
    sum: f64,
    carry: f64,
}

impl Sum {
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        self.carry += if self.sum.abs() >= x.abs() { (self.sum - t) + x } else { (x - t) + self.sum };
        self.sum = t;
    }

    fn value(self) -> f64 {
        self.sum + self.carry
    }
}

impl AugmentedGeometry {
    /// The geometry of a valid scenario, `None` where the form does not apply ([`applies`]).
    pub fn of(s: &Scenario) -> Option<Self> {
        if !applies(s) {
            return None;
        }
        let n = s.n_samples();
        let t_end_s = s.t_s(n - 1);
        let t_mean_s = s.t_s(n - 1) / 2.0;
        // Centred sums of the line (Σ τ is 0 up to rounding; kept, so G⁻¹ is exact for
        // the τ actually used).
        let (mut s_t, mut s_tt) = (Sum::default(), Sum::default());
        for i in 0..n {
            let tau = s.t_s(i) - t_mean_s;
            s_t.add(tau);
            s_tt.add(tau * tau);
        }
        let (count, s_t, s_tt) = (n as f64, s_t.value(), s_tt.value());
        let det = count * s_tt - s_t * s_t;
        let g_inv = Sym2 { p11: s_tt / det, p12: -s_t / det, p22: count / det };
        let (fit, rho) = match s.svme {
            // The shape is the line 1 − 2t/Tn itself: exact fit, no residual.
            SvmeModel::Linear => ([1.0 - 2.0 * t_mean_s / s.tn_s, -2.0 / s.tn_s], 0.0),
            SvmeModel::Constant => ([1.0, 0.0], 0.0),
            // (Gauss–Markov does not get here: `applies`.)
            SvmeModel::Sine | SvmeModel::GaussMarkov => {
                let shapes: Vec<f64> = (0..n).map(|i| s.svme.shape(s.t_s(i), s.tn_s)).collect();
                let (mut s_h, mut s_th) = (Sum::default(), Sum::default());
                for (i, &h) in shapes.iter().enumerate() {
                    s_h.add(h);
                    s_th.add((s.t_s(i) - t_mean_s) * h);
                }
                let (s_h, s_th) = (s_h.value(), s_th.value());
                let fit = [g_inv.p11 * s_h + g_inv.p12 * s_th, g_inv.p12 * s_h + g_inv.p22 * s_th];
                let mut rho = Sum::default();
                for (i, &h) in shapes.iter().enumerate() {
                    let res = h - fit[0] - fit[1] * (s.t_s(i) - t_mean_s);
                    rho.add(res * res);
                }
                (fit, rho.value())
            }
        };
        Some(Self { t_end_s, t_mean_s, g_inv, fit, rho })
    }

    /// The exact error components at the last sample of the augmented filter for a valid
    /// scenario with this geometry (differing from the one it was computed for at most in
    /// `σ_n` and `σ_am`).
    pub fn end_point(&self, s: &Scenario) -> CurvePoint {
        let sd = if s.sigma_n > 0.0 { s.sigma_n } else { 1.0 };
        // Ratios first, as the filter's design does (σ_n² alone may underflow).
        let v = (s.sigma_am / sd) * (s.sigma_am / sd);
        let den = 1.0 + v * self.rho;
        let d = self.t_end_s - self.t_mean_s;
        // Moving the position from t̄ forward by d is `to_epoch0` of −d.
        let g_end = self.g_inv.to_epoch0(-d);
        let [w0, w1] = self.fit;
        let (wn, wv) = (w0 + w1 * d, w1);
        let ww = Sym2::outer(wn, wv);
        let noise_factor = self.rho * (v / den) * (v / den);
        let noise = g_end.plus(&ww.scaled(noise_factor)).scaled(s.sigma_n * s.sigma_n);
        let reported = g_end.plus(&ww.scaled(v / den)).scaled(sd * sd);
        finish(s, self.t_end_s, Some((wn / den, wv / den)), Sym2::default(), noise, reported)
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{DMatrix, DVector};

    use super::{AugmentedGeometry, applies};
    use crate::analysis::exact::{CurvePoint, exact_curves, exact_end_point};
    use crate::estimate::EstimatorKind;
    use crate::estimate::filter::Sym2;
    use crate::model::{Calibration, Scenario, SvmeModel};

    fn rel(a: f64, b: f64, scale: f64) -> f64 {
        (a - b).abs() / scale.max(f64::MIN_POSITIVE)
    }

    /// Largest difference between two points: each covariance entry and the SVME response
    /// against the scale of `b`'s total plus reported covariance (positive definite even
    /// where the total is the rank-one SVME part alone; `√(p11·p22)` for the cross term).
    fn worst_difference(a: &CurvePoint, b: &CurvePoint) -> f64 {
        let cov = |x: &Sym2, y: &Sym2, scale: &Sym2| {
            let (s1, s2) = (scale.p11.abs(), scale.p22.abs());
            rel(x.p11, y.p11, s1).max(rel(x.p22, y.p22, s2)).max(rel(x.p12, y.p12, (s1 * s2).sqrt()))
        };
        let total = b.total_psin().plus(&b.reported_psin);
        let resp = rel(a.en, b.en, total.p11.sqrt()).max(rel(a.v, b.v, total.p22.sqrt()));
        [
            cov(&a.noise_psin, &b.noise_psin, &total),
            cov(&a.svme_psin, &b.svme_psin, &total),
            cov(&a.reported_psin, &b.reported_psin, &total),
        ]
        .into_iter()
        .fold(resp, f64::max)
    }

    fn scenarios() -> Vec<Scenario> {
        let mut v = Vec::new();
        for svme in [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::Constant] {
            for (rate_hz, tn_s, t_max_s) in
                [(10.0, 60.0, 60.0), (2.0, 40.0, 100.0), (25.0, 300.0, 30.0), (1.0, 7.0, 3.0)]
            {
                for (sigma_n, sigma_am) in [(0.3, 1.0), (1.0, 0.1), (0.5, 0.0), (2.0, 6.0), (0.0, 1.0)] {
                    v.push(Scenario { svme, rate_hz, tn_s, t_max_s, sigma_n, sigma_am, ..Scenario::default() });
                }
            }
        }
        v
    }

    #[test]
    fn the_end_point_is_the_filters_where_its_recursion_is_well_conditioned() {
        let mut checked = 0;
        for s in scenarios() {
            // The linear and constant shapes lie in the span of the line: beyond σ_am ~ σ_n
            // the recursion's curve is decided by rounding (checked against the closed
            // limit below instead).
            if s.svme != SvmeModel::Sine && s.sigma_am > s.sigma_n {
                continue;
            }
            let g = AugmentedGeometry::of(&s).expect("applies");
            let got = g.end_point(&s);
            let want = exact_end_point(&s, EstimatorKind::Augmented).expect("a point");
            assert_eq!(got.t_s.to_bits(), want.t_s.to_bits());
            let d = worst_difference(&got, &want);
            assert!(d < 1e-10, "{s:?}: {d:e}\n{got:?}\n{want:?}");
            checked += 1;
        }
        assert!(checked > 30, "{checked}");
    }

    /// A direct solve of the batch problem with the prior, from the sampled rows: the
    /// whitened rows `H/√r` stacked on the prior's row `e_β/σ_am`, by a QR factorisation
    /// (so the conditioning is the stack's, not squared): `P = R⁻¹R⁻ᵀ` and the estimator
    /// matrix `W = R⁻¹·Q₁ᵀ/√r`; then the error covariances of `W·z − θ` for z = H·θ + n.
    fn direct_solve(s: &Scenario, like: &CurvePoint) -> CurvePoint {
        let n = s.n_samples();
        let t_end = s.t_s(n - 1);
        // Rows [1, t − t_end, shape]: parameters (U at the end, U̇, β).
        let h = DMatrix::from_fn(n, 3, |i, j| match j {
            0 => 1.0,
            1 => s.t_s(i) - t_end,
            _ => s.svme.shape(s.t_s(i), s.tn_s),
        });
        let sd = if s.sigma_n > 0.0 { s.sigma_n } else { 1.0 };
        let mut stack = DMatrix::zeros(n + 1, 3);
        stack.rows_mut(0, n).copy_from(&(&h / sd));
        stack[(n, 2)] = 1.0 / s.sigma_am;
        let qr = stack.qr();
        let r_inv = qr.r().try_inverse().expect("full rank");
        let p = &r_inv * r_inv.transpose();
        let w = &r_inv * qr.q().rows(0, n).transpose() / sd;
        // Error = (W·H − I)·θ + W·n; only β enters the first term.
        let resp: DVector<f64> = (&w * &h - DMatrix::identity(3, 3)).column(2).into_owned();
        let noise = &w * w.transpose() * (s.sigma_n * s.sigma_n);
        CurvePoint {
            en: resp[0],
            v: resp[1],
            svme_psin: Sym2::outer(resp[0], resp[1]).scaled(s.sigma_am * s.sigma_am),
            noise_psin: Sym2 { p11: noise[(0, 0)], p12: noise[(0, 1)], p22: noise[(1, 1)] },
            reported_psin: Sym2 { p11: p[(0, 0)], p12: p[(0, 1)], p22: p[(1, 1)] },
            ..*like
        }
    }

    /// The information form of `s` is within `tol` of [`direct_solve`].
    fn assert_matches_direct_solve(s: &Scenario, tol: f64) {
        let got = AugmentedGeometry::of(s).expect("applies").end_point(s);
        let direct = direct_solve(s, &got);
        let d = worst_difference(&got, &direct);
        assert!(d < tol, "{s:?}: {d:e}\n{got:?}\n{direct:?}");
    }

    #[test]
    fn the_end_point_equals_a_direct_solve_of_the_batch_problem() {
        for s in scenarios().into_iter().filter(|s| s.n_samples() <= 400 && s.sigma_am > 0.0) {
            assert_matches_direct_solve(&s, 1e-10);
        }
    }

    /// Where σ_am ≫ σ_n the recursion's end point is decided by rounding (the monitor
    /// flags the sine from σ_am/σ_n ~ 1e3: it moves by ~1e-9 relative there, ~2e-6 at 1e5,
    /// ~4e-4 at 1e8); the information form still agrees with the direct solve.
    #[test]
    fn at_large_amplitude_ratios_the_end_point_is_still_the_direct_solves() {
        // (Not beyond 1e8: the direct solve forms the response as W·H − I, which cannot
        // resolve less than ~1e-16 per unit β, and σ_am times that becomes visible.)
        for ratio in [1e3, 1e5, 1e8] {
            for (rate_hz, tn_s, t_max_s) in [(10.0, 60.0, 60.0), (2.0, 40.0, 100.0), (5.0, 300.0, 30.0)] {
                let s = Scenario { sigma_am: ratio * 0.5, sigma_n: 0.5, rate_hz, tn_s, t_max_s, ..Scenario::default() };
                assert_matches_direct_solve(&s, 1e-9);
            }
        }
    }

    #[test]
    fn a_shape_in_the_span_of_the_line_gives_the_fixed_samples_errors_at_any_amplitude() {
        // β cannot be told from the line: the estimate of the line is the least-squares
        // one, with the SVME's bias, whatever the prior; only the reported covariance
        // (which counts the prior's β) depends on σ_am.
        for svme in [SvmeModel::Linear, SvmeModel::Constant] {
            for sigma_am in [0.0, 1.0, 1e3, 1e6, 1e12] {
                let s = Scenario {
                    svme,
                    sigma_am,
                    sigma_n: 1.0,
                    rate_hz: 5.0,
                    tn_s: 80.0,
                    t_max_s: 80.0,
                    ..Scenario::default()
                };
                let got = AugmentedGeometry::of(&s).expect("applies").end_point(&s);
                let ls = *exact_curves(&s, EstimatorKind::FixedSample).points.last().expect("points");
                let noise = |p: &CurvePoint| CurvePoint { reported_psin: Sym2::default(), ..*p };
                let d = worst_difference(&noise(&got), &noise(&ls));
                assert!(d < 1e-12, "{svme:?} σ_am {sigma_am}: {d:e}\n{got:?}\n{ls:?}");
            }
        }
    }

    #[test]
    fn the_end_point_moves_smoothly_with_its_inputs() {
        // A relative change of 1e-11 in σ_n or σ_am moves every entry by at most ~1e-10.
        for s in scenarios().into_iter().filter(|s| s.sigma_n > 0.0 && s.sigma_am > 0.0) {
            let g = AugmentedGeometry::of(&s).expect("applies");
            let a = g.end_point(&s);
            for bumped in [
                Scenario { sigma_n: s.sigma_n * (1.0 + 1e-11), ..s.clone() },
                Scenario { sigma_am: s.sigma_am * (1.0 + 1e-11), ..s.clone() },
            ] {
                let d = worst_difference(&g.end_point(&bumped), &a);
                assert!(d < 1e-10, "{s:?}: {d:e}");
            }
        }
    }

    #[test]
    fn it_applies_only_without_process_noise_calibrations_or_a_gauss_markov_svme() {
        let s = Scenario::default();
        assert!(applies(&s));
        let mut q = s.clone();
        q.estimators.q = 1e-4;
        let mut cal = s.clone();
        cal.estimators.calibration = Some(Calibration { rate_hz: 0.2, sigma: 0.1 });
        let gm = Scenario { svme: SvmeModel::GaussMarkov, ..s.clone() };
        for other in [q, cal, gm] {
            assert!(!applies(&other));
            assert!(AugmentedGeometry::of(&other).is_none());
        }
    }
}
