//! Exact discrete curves and the estimators themselves, against independent computations.

use nalgebra::{DMatrix, DVector};
use svme_lab::analysis::closed_form::sine_corrected;
use svme_lab::analysis::exact::exact_curves;
use svme_lab::estimate::EstimatorKind;
use svme_lab::estimate::filter::FilterDesign;
use svme_lab::estimate::fixed_sample;
use svme_lab::model::track::simulate;
use svme_lab::model::{Calibration, Scenario, SvmeModel};

fn scenario(svme: SvmeModel, rate_hz: f64, sigma_n: f64) -> Scenario {
    Scenario { svme, rate_hz, sigma_n, ..Scenario::default() }
}

/// Relative agreement, with a floor of 1e-4 × `scale` for values crossing zero.
fn rel_close(a: f64, b: f64, rel: f64, scale: f64) -> bool {
    (a - b).abs() <= rel * (a.abs().max(b.abs()) + 1e-4 * scale)
}

/// Direct least squares on the whole window by a dense SVD solve (nalgebra), independent of the running sums.
fn direct_ls(t: &[f64], z: &[f64]) -> (f64, f64) {
    let h = DMatrix::from_fn(t.len(), 2, |i, j| if j == 0 { 1.0 } else { t[i] });
    let zv = DVector::from_column_slice(z);
    let theta = h.svd(true, true).solve(&zv, 1e-14).expect("full rank");
    (theta[0], theta[1])
}

#[test]
fn fixed_sample_curve_matches_a_direct_solve() {
    for svme in [SvmeModel::Sine, SvmeModel::Linear] {
        let s = scenario(svme, 2.0, 0.0);
        let curves = exact_curves(&s, EstimatorKind::FixedSample);
        for n in [2usize, 3, 10, 57, 121] {
            let t: Vec<f64> = (0..n).map(|i| s.t_s(i)).collect();
            let z: Vec<f64> = t.iter().map(|&ti| svme.shape(ti, s.tn_s)).collect();
            let (a, b) = direct_ls(&t, &z);
            let p = &curves.points[n - 2];
            assert!((p.e0 - a).abs() < 1e-12 && (p.v - b).abs() < 1e-13, "n = {n}: {} {} vs {a} {b}", p.e0, p.v);
            // Noise part: the unit-variance LS covariance is (HᵀH)⁻¹ from a dense inverse.
            let h = DMatrix::from_fn(n, 2, |i, j| if j == 0 { 1.0 } else { t[i] });
            let inv = (h.transpose() * &h).try_inverse().expect("invertible");
            let s1 = Scenario { sigma_n: 1.0, ..s.clone() };
            let q = &exact_curves(&s1, EstimatorKind::FixedSample).points[n - 2];
            let tn = t[n - 1];
            let var_now = inv[(0, 0)] + 2.0 * tn * inv[(0, 1)] + tn * tn * inv[(1, 1)];
            assert!(rel_close(q.noise_psin.p11, var_now, 1e-9, 1.0));
            assert!(rel_close(q.noise_psin.p22, inv[(1, 1)], 1e-9, 1.0));
        }
    }
}

#[test]
fn growing_memory_filter_equals_fixed_sample_at_every_sample() {
    for (svme, rate, noise) in
        [(SvmeModel::Sine, 10.0, 0.0), (SvmeModel::Sine, 100.0, 1.0), (SvmeModel::Linear, 3.0, 0.5)]
    {
        let s = scenario(svme, rate, noise);
        let ls = exact_curves(&s, EstimatorKind::FixedSample);
        let kf = exact_curves(&s, EstimatorKind::Recursive);
        let kq0 = exact_curves(&Scenario { estimators: Default::default(), ..s.clone() }, EstimatorKind::Kalman);
        assert_eq!(ls.points.len(), kf.points.len());
        let scale_v = ls.points.iter().map(|p| p.v.abs()).fold(0.0, f64::max);
        for ((a, b), c) in ls.points.iter().zip(&kf.points).zip(&kq0.points) {
            assert!(rel_close(a.en, b.en, 1e-9, 1.0), "en at {}: {} vs {}", a.t_s, a.en, b.en);
            assert!(rel_close(a.v, b.v, 1e-9, scale_v), "v at {}: {} vs {}", a.t_s, a.v, b.v);
            assert!(rel_close(a.e0, b.e0, 1e-9, 1.0), "e0 at {}: {} vs {}", a.t_s, a.e0, b.e0);
            assert_eq!(b.en, c.en, "q = 0 Kalman is the growing-memory filter");
            if noise > 0.0 {
                assert!(rel_close(a.noise_psin.p11, b.noise_psin.p11, 1e-9, 0.0));
                assert!(rel_close(a.noise_psin.p12, b.noise_psin.p12, 1e-9, 0.0));
                assert!(rel_close(a.noise_psin.p22, b.noise_psin.p22, 1e-9, 0.0));
                // The filter's own covariance is honest for white noise alone.
                assert!(rel_close(b.reported_psin.p11, b.noise_psin.p11, 1e-9, 0.0));
            }
        }
        // And on one noisy measurement stream, against the direct solve.
        let s_noisy = Scenario { sigma_n: 0.7, ..s.clone() };
        let tr = simulate(&s_noisy, 3);
        let kf_run = FilterDesign::new(&s_noisy, EstimatorKind::Recursive).expect("recursive").run(&tr.z, &[]);
        let ls_run = fixed_sample::run(&tr.t_s, &tr.z);
        for k in [1usize, 2, 5, tr.z.len() / 2, tr.z.len() - 1] {
            let (a, b) = direct_ls(&tr.t_s[..=k], &tr.z[..=k]);
            let u_now = a + b * tr.t_s[k];
            for est in [kf_run[k - 1], ls_run[k - 1]] {
                assert!(rel_close(est[0], u_now, 1e-9, 1.0), "U at sample {k}: {} vs {u_now}", est[0]);
                assert!(rel_close(est[1], b, 1e-9, 1.0), "U̇ at sample {k}: {} vs {b}", est[1]);
            }
        }
    }
}

#[test]
fn alpha_beta_gains_are_the_classic_growing_memory_gains() {
    // α_n = 2(2n+1)/((n+1)(n+2)), β_n = 6/((n+1)(n+2)) (velocity gain β_n/Δt), n = sample index.
    let s = scenario(SvmeModel::Sine, 4.0, 1.0);
    let d = FilterDesign::new(&s, EstimatorKind::Recursive).expect("recursive");
    for ev in &d.events {
        let n = ev.sample.expect("main sample") as f64;
        let alpha = 2.0 * (2.0 * n + 1.0) / ((n + 1.0) * (n + 2.0));
        let beta = 6.0 / ((n + 1.0) * (n + 2.0));
        assert!((ev.gain[0] - alpha).abs() < 1e-12 * alpha, "α at {n}");
        assert!((ev.gain[1] * d.dt_s - beta).abs() < 1e-12 * beta, "β at {n}");
    }
}

#[test]
fn linear_svme_is_reproduced_exactly_by_every_line_tracker() {
    // The linear SVME is itself a straight line, so every unbiased line estimator returns it.
    for q in [0.0, 1e-4, 1.0, 100.0] {
        for kind in
            [EstimatorKind::FixedSample, EstimatorKind::Recursive, EstimatorKind::MemoryLimited, EstimatorKind::Kalman]
        {
            let mut s = scenario(SvmeModel::Linear, 5.0, 0.3);
            s.estimators.q = q;
            s.estimators.n_max = 7;
            for p in exact_curves(&s, kind).points {
                let want_en = 1.0 - 2.0 * p.t_s / s.tn_s;
                assert!((p.en - want_en).abs() < 1e-9, "{kind:?} q={q} en at {}: {} vs {want_en}", p.t_s, p.en);
                assert!((p.v + 2.0 / s.tn_s).abs() < 1e-9, "{kind:?} q={q} v at {}", p.t_s);
                assert!((p.e0 - 1.0).abs() < 1e-9, "{kind:?} q={q} e0 at {}", p.t_s);
            }
        }
    }
}

#[test]
fn memory_limited_filter_freezes_its_gains() {
    let mut s = scenario(SvmeModel::Sine, 10.0, 1.0);
    s.estimators.n_max = 50;
    let d = FilterDesign::new(&s, EstimatorKind::MemoryLimited).expect("memory-limited");
    let g = FilterDesign::new(&s, EstimatorKind::Recursive).expect("recursive");
    for (a, b) in d.events.iter().zip(&g.events) {
        let k = a.sample.expect("main");
        if k <= 49 {
            assert_eq!(a.gain, b.gain);
        } else {
            assert_eq!(a.gain, d.events[49 - 2].gain);
        }
    }
    // Frozen gains forget: the noise variance settles instead of falling as 1/n.
    let c = exact_curves(&s, EstimatorKind::MemoryLimited);
    let last = c.points.last().expect("points").noise_psin.p11;
    let mid = c.points[300].noise_psin.p11;
    assert!((last - mid).abs() < 1e-6 * mid, "steady state: {mid} vs {last}");
}

/// First-order correction of the discrete fixed sample over the continuous one (docs/errata.md):
/// with residuals r₀ = −e0, r_t = sin x − en and Δ = 1/rate,
/// δe0 = (Δ/t)(2r₀ − r_t), δv = (3Δ/t²)(r_t − r₀), δen = (Δ/t)(2r_t − r₀).
#[test]
fn discrete_curves_approach_the_continuous_ones_at_first_order_in_the_sample_interval() {
    let tn = 60.0;
    for t in [22.5, 60.0] {
        let mut prev_raw: Option<[f64; 3]> = None;
        let mut prev_rem: Option<[f64; 3]> = None;
        for rate in [8.0, 16.0, 32.0, 64.0, 128.0] {
            let s = Scenario { rate_hz: rate, t_max_s: t, ..Scenario::default() };
            let p = *exact_curves(&s, EstimatorKind::FixedSample).points.last().expect("points");
            assert!((p.t_s - t).abs() < 1e-9);
            let cf = sine_corrected(t, tn);
            let delta = 1.0 / rate;
            let (r0, rt) = (-cf.e0, (std::f64::consts::TAU * t / tn).sin() - cf.en);
            let first =
                [(delta / t) * (2.0 * r0 - rt), (3.0 * delta / (t * t)) * (rt - r0), (delta / t) * (2.0 * rt - r0)];
            let raw = [p.e0 - cf.e0, p.v - cf.v, p.en - cf.en];
            let rem = [raw[0] - first[0], raw[1] - first[1], raw[2] - first[2]];
            if let (Some(pr), Some(pm)) = (prev_raw, prev_rem) {
                for i in 0..3 {
                    let order1 = pr[i] / raw[i];
                    let order2 = pm[i] / rem[i];
                    assert!((order1 - 2.0).abs() < 0.1, "t={t} rate={rate} comp {i}: error ratio {order1}");
                    assert!((order2 - 4.0).abs() < 0.25, "t={t} rate={rate} comp {i}: remainder ratio {order2}");
                }
            }
            prev_raw = Some(raw);
            prev_rem = Some(rem);
        }
    }
}

#[test]
fn svme_aware_filters_report_their_true_covariance() {
    // With the SVME model matched and no process noise, the augmented and consider filters'
    // own covariance equals the true total error covariance; the plain filter's does not.
    for svme in [SvmeModel::Sine, SvmeModel::GaussMarkov, SvmeModel::Constant] {
        for cal in [None, Some(Calibration { rate_hz: 0.5, sigma: 0.3 })] {
            let mut s = scenario(svme, 5.0, 0.5);
            s.sigma_am = 2.0;
            s.estimators.calibration = cal;
            for kind in [EstimatorKind::Augmented, EstimatorKind::Consider] {
                for p in exact_curves(&s, kind).points {
                    let (tot, rep) = (p.total_psin(), p.reported_psin);
                    assert!(
                        rel_close(tot.p11, rep.p11, 1e-8, 1e-3),
                        "{svme:?} {kind:?} at {}: {} vs {}",
                        p.t_s,
                        tot.p11,
                        rep.p11
                    );
                    assert!(rel_close(tot.p22, rep.p22, 1e-8, 1e-3));
                    assert!(rel_close(tot.p12, rep.p12, 1e-8, 1e-2));
                }
            }
            let plain = exact_curves(&s, EstimatorKind::Recursive);
            let p = plain.points.last().expect("points");
            assert!(p.total_psin().p11 > 2.0 * p.reported_psin.p11, "{svme:?}: plain filter is over-confident");
        }
    }
}

#[test]
fn calibration_helps_the_augmented_filter() {
    let mut s = scenario(SvmeModel::Sine, 10.0, 0.5);
    let base = exact_curves(&s, EstimatorKind::Augmented);
    s.estimators.calibration = Some(Calibration { rate_hz: 1.0, sigma: 0.1 });
    let cal = exact_curves(&s, EstimatorKind::Augmented);
    let (a, b) = (base.points.last().expect("p").total_psin(), cal.points.last().expect("p").total_psin());
    assert!(b.p11 < a.p11 && b.p22 < a.p22, "{a:?} vs {b:?}");
}

#[test]
fn gauss_markov_fixed_sample_matches_a_dense_covariance() {
    // Cov θ = M⁻¹ Hᵀ C H M⁻¹ with C_ij = σ² exp(−|t_i − t_j| / Tn), formed densely.
    let mut s = scenario(SvmeModel::GaussMarkov, 1.0, 0.0);
    s.tn_s = 20.0;
    s.t_max_s = 40.0;
    let curves = exact_curves(&s, EstimatorKind::FixedSample);
    for n in [2usize, 5, 17, 41] {
        let t: Vec<f64> = (0..n).map(|i| s.t_s(i)).collect();
        let h = DMatrix::from_fn(n, 2, |i, j| if j == 0 { 1.0 } else { t[i] });
        let c = DMatrix::from_fn(n, n, |i, j| (-(t[i] - t[j]).abs() / s.tn_s).exp());
        let m_inv = (h.transpose() * &h).try_inverse().expect("inv");
        let cov0 = &m_inv * h.transpose() * c * &h * &m_inv;
        let p = curves.points[n - 2].svme_psi0;
        assert!(rel_close(p.p11, cov0[(0, 0)], 1e-9, 1.0), "n={n}: {} vs {}", p.p11, cov0[(0, 0)]);
        assert!(rel_close(p.p12, cov0[(0, 1)], 1e-9, 1.0));
        assert!(rel_close(p.p22, cov0[(1, 1)], 1e-9, 1.0));
    }
    // The recursive filter sees the same process: its exact curve equals the fixed sample's.
    let kf = exact_curves(&s, EstimatorKind::Recursive);
    for (a, b) in curves.points.iter().zip(&kf.points) {
        assert!(rel_close(a.svme_psin.p11, b.svme_psin.p11, 1e-9, 1.0));
        assert!(rel_close(a.svme_psin.p22, b.svme_psin.p22, 1e-9, 1.0));
    }
}
