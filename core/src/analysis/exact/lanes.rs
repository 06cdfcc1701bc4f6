//! [`exact_end_points`]: many end points of one estimator, those of scenarios that differ
//! only in `σ_n`, `σ_am` or `q` computed [`LANES`] at a time (a sweep's cells along a σ
//! axis), with the bits of [`exact_end_point`].

use std::array::from_fn;

use nalgebra::{Matrix3, Vector3};

use super::{CurvePoint, RecursiveState, exact_end_point};
use crate::estimate::EstimatorKind;
use crate::estimate::filter::lanes::{DesignLanes, LaneEvent};
use crate::estimate::filter::{CovarianceForm, DesignSteps};
use crate::estimate::lane::{LANES, Lanes};
use crate::model::{SampleShapes, Scenario, SvmeModel};

/// [`exact_end_point`] of every scenario (each valid), the same bits.
///
/// Consecutive scenarios that differ only in `σ_n`, `σ_am` or `q` have the same events,
/// so an SVME-modelling filter (bias-augmented, consider) of a shape SVME without
/// calibrations is designed and propagated for [`LANES`] of them at once (a last,
/// shorter group is padded with copies); everything else is computed one by one.
pub fn exact_end_points(scenarios: &[Scenario], kind: EstimatorKind) -> Vec<Option<CurvePoint>> {
    let mut out = Vec::with_capacity(scenarios.len());
    // The sine's samples, shared by consecutive groups with the same samples.
    let mut shapes: Option<(&Scenario, SampleShapes)> = None;
    for group in scenarios.chunks(LANES) {
        let s0 = &group[0];
        let same_samples =
            |p: &Scenario| (p.svme, p.tn_s, p.rate_hz, p.t_max_s) == (s0.svme, s0.tn_s, s0.rate_hz, s0.t_max_s);
        if !shapes.as_ref().is_some_and(|(p, _)| same_samples(p)) && s0.svme == SvmeModel::Sine {
            shapes = Some((s0, SampleShapes::of(s0)));
        }
        let group_shapes = shapes.as_ref().filter(|(p, _)| same_samples(p)).map(|(_, sh)| sh);
        match in_lanes(group, kind, group_shapes) {
            Some(points) => out.extend(points.into_iter().take(group.len())),
            None => out.extend(group.iter().map(|s| exact_end_point(s, kind))),
        }
    }
    out
}

/// The end points of `group` (at most [`LANES`] scenarios, padded with its last) in
/// lanes; `None` where the lanes do not apply.
fn in_lanes(group: &[Scenario], kind: EstimatorKind, shapes: Option<&SampleShapes>) -> Option<Vec<Option<CurvePoint>>> {
    in_lanes_by(group, kind, shapes, propagate)
}

/// The propagation loop of [`in_lanes`]: [`propagate`], or in tests its baseline alone.
type Propagate = fn(&mut LaneRun) -> Option<f64>;

/// What the propagation loop advances: the lanes' design, their SVME responses and noise
/// covariances, and the index of the last sample.
struct LaneRun {
    design: DesignLanes,
    e: [Lanes; 3],
    noise: [[Lanes; 3]; 3],
    beta_free_gain: bool,
    last: usize,
}

/// [`in_lanes`] with the propagation loop `run`.
fn in_lanes_by(
    group: &[Scenario],
    kind: EstimatorKind,
    shapes: Option<&SampleShapes>,
    run: Propagate,
) -> Option<Vec<Option<CurvePoint>>> {
    let last_s = group.last()?;
    let padded: Vec<&Scenario> = group.iter().chain(std::iter::repeat(last_s)).take(LANES).collect();
    if !padded.iter().all(|s| s.is_single_source()) {
        return None;
    }
    let mut steps: Vec<DesignSteps> =
        padded.iter().map(|s| DesignSteps::new(s, kind, CovarianceForm::SquareRoot, 1.0)).collect::<Option<_>>()?;
    if let Some(sh) = shapes {
        // The same values as evaluating the shape: the same events.
        for d in &mut steps {
            d.set_shapes(sh.clone());
        }
    }
    let (mut states, firsts): (Vec<RecursiveState>, Vec<CurvePoint>) =
        padded.iter().zip(&steps).map(|(s, d)| RecursiveState::start(s, &d.start, 1.0)).unzip();
    let last = steps[0].start.n_samples.saturating_sub(1);
    if states.iter().any(|st| st.gm || st.factor != 1.0) {
        return None;
    }
    let mut lanes = LaneRun {
        design: DesignLanes::new(steps)?,
        e: from_fn(|i| Lanes(from_fn(|l| states[l].e[i]))),
        noise: from_fn(|i| from_fn(|j| Lanes(from_fn(|l| states[l].noise[(i, j)])))),
        beta_free_gain: states[0].beta_free_gain,
        last,
    };
    let Some(t_s) = run(&mut lanes) else {
        // No event reached the last sample: the two-point start is the end (two samples).
        return Some(firsts.into_iter().map(|p| (last == 1).then_some(p)).collect());
    };
    let reported = lanes.design.p_filters();
    let (e, noise) = (lanes.e, lanes.noise);
    let points = states
        .iter_mut()
        .enumerate()
        .map(|(l, st)| {
            st.e = Vector3::from_fn(|i, _| e[i].0[l]);
            st.noise = Matrix3::from_fn(|i, j| noise[i][j].0[l]);
            Some(st.point(padded[l], t_s, reported[l]))
        })
        .collect();
    Some(points)
}

/// Every event of the lanes' design applied to their responses and covariances
/// ([`advance`]); the time of the event at the last sample, if there is one. Where the CPU has AVX2 (x86_64), compiled for
/// it: a lane group is two 256-bit registers instead of four SSE2 ones (the x86_64 baseline),
/// the same IEEE operations on each lane, so the same bits
/// (`tests::avx2_lanes_give_the_baselines_bits`); about 30 % off the consider sweep.
///
/// `unsafe` (as in `exact::fixed_points`, the crate's only other one): calling a function
/// compiled for a CPU feature after checking at run time that the CPU has it, which the
/// compiler cannot check itself.
#[allow(unsafe_code)]
fn propagate(lanes: &mut LaneRun) -> Option<f64> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: `propagate_avx2` needs AVX2, and the CPU has it (just checked).
        return unsafe { propagate_avx2(lanes) };
    }
    propagate_baseline(lanes)
}

/// [`propagate`] compiled for AVX2 (without FMA: no operation is fused).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn propagate_avx2(lanes: &mut LaneRun) -> Option<f64> {
    propagate_baseline(lanes)
}

/// [`propagate`]'s loop, inlined into each of its compilations.
#[inline(always)]
fn propagate_baseline(lanes: &mut LaneRun) -> Option<f64> {
    let mut t_last = None;
    while let Some(ev) = lanes.design.next() {
        advance(&mut lanes.e, &mut lanes.noise, &ev, lanes.beta_free_gain);
        if ev.sample == lanes.last {
            t_last = Some(ev.t_s);
        }
    }
    t_last
}

/// [`RecursiveState::advance`] of an SVME-modelling filter's shape response and noise
/// covariance (no Gauss–Markov state, factor 1) in lanes: the same operations in the
/// same order (`mul3`, `sandwich3` or the `[U, U̇]` block, nalgebra's matrix–vector
/// product).
#[inline(always)]
#[allow(clippy::needless_range_loop)] // Index arithmetic over 3 × 3 entries, as in `mul3`.
fn advance(e: &mut [Lanes; 3], noise: &mut [[Lanes; 3]; 3], ev: &LaneEvent, beta_free_gain: bool) {
    let sp = Lanes::splat;
    let r = ev.r_true * sp(1.0);
    if beta_free_gain && r.positive() == [true; LANES] {
        advance_beta_free_shape(e, noise, ev, r);
        return;
    }
    // Φ of a shape SVME (its transition is 1), row by row.
    let f = [[1.0, ev.dt_s, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let g = ev.gain;
    let zero = [[sp(0.0); 3]; 3];
    let mut a = zero;
    for i in 0..3 {
        for j in 0..3 {
            a[i][j] = sp(if i == j { 1.0 } else { 0.0 }) - g[i] * sp(ev.h[j]);
        }
    }
    let mut af = zero;
    if a.iter().flatten().all(|x| x.0.iter().all(|v| v.is_finite())) {
        // `times_shape_phi` in lanes (`shape_step` holds: Φ's β transition is 1): the
        // same bits as the products below.
        for i in 0..3 {
            af[i] = [a[i][0], a[i][0] * sp(ev.dt_s) + a[i][1], a[i][2]];
        }
    } else {
        for i in 0..3 {
            for j in 0..3 {
                af[i][j] = a[i][0] * sp(f[0][j]) + a[i][1] * sp(f[1][j]) + a[i][2] * sp(f[2][j]);
            }
        }
    }
    let e_old = *e;
    for i in 0..3 {
        e[i] = af[i][0] * e_old[0] + af[i][1] * e_old[1] + af[i][2] * e_old[2];
    }
    // `RecursiveState::advance` takes the `[U, U̇]` block alone where the gain has no β
    // part and r > 0, the whole sandwich elsewhere.
    let block = if beta_free_gain { r.positive() } else { [false; LANES] };
    let old = *noise;
    if block != [true; LANES] {
        let mut m = zero;
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] = af[i][0] * old[0][j] + af[i][1] * old[1][j] + af[i][2] * old[2][j];
            }
        }
        for i in 0..3 {
            for j in 0..3 {
                noise[i][j] = (m[i][0] * af[j][0] + m[i][1] * af[j][1] + m[i][2] * af[j][2]) + g[i] * g[j] * r;
            }
        }
    }
    if block.contains(&true) {
        let (a00, a01, a10, a11) = (af[0][0], af[0][1], af[1][0], af[1][1]);
        let (n00, n01, n10, n11) = (old[0][0], old[0][1], old[1][0], old[1][1]);
        let (m00, m01) = (a00 * n00 + a01 * n10, a00 * n01 + a01 * n11);
        let (m10, m11) = (a10 * n00 + a11 * n10, a10 * n01 + a11 * n11);
        let (g0, g1) = (g[0], g[1]);
        let b = [
            [(m00 * a00 + m01 * a01) + g0 * g0 * r, (m00 * a10 + m01 * a11) + g0 * g1 * r],
            [(m10 * a00 + m11 * a01) + g1 * g0 * r, (m10 * a10 + m11 * a11) + g1 * g1 * r],
        ];
        for i in 0..2 {
            for j in 0..2 {
                noise[i][j] = Lanes::select(block, b[i][j], noise[i][j]);
            }
        }
    }
}

/// [`RecursiveState::advance_beta_free_shape`] in lanes (a gain without a β part, a shape
/// SVME, `r > 0` in every lane): the same operations in the same order, so the same bits
/// without the generic form's terms that multiply by an exact zero.
#[inline(always)]
fn advance_beta_free_shape(e: &mut [Lanes; 3], noise: &mut [[Lanes; 3]; 3], ev: &LaneEvent, r: Lanes) {
    let sp = Lanes::splat;
    let [g0, g1, _] = ev.gain;
    let [h0, h1, h2] = ev.h.map(sp);
    // A shape SVME's transition is 1 (`DesignLanes::step` checks it).
    let (dt, phi) = (sp(ev.dt_s), sp(1.0));
    // A = I − K·hᵀ, rows 0 and 1 (row 2 is e₂ᵀ: K_β = 0).
    let (a00, a01, a02) = (sp(1.0) - g0 * h0, sp(0.0) - g0 * h1, sp(0.0) - g0 * h2);
    let (a10, a11, a12) = (sp(0.0) - g1 * h0, sp(1.0) - g1 * h1, sp(0.0) - g1 * h2);
    // A·Φ, Φ = [[1, Δt, 0], [0, 1, 0], [0, 0, φ]].
    let (f00, f01, f02) = (a00, a00 * dt + a01, a02 * phi);
    let (f10, f11, f12) = (a10, a10 * dt + a11, a12 * phi);
    let [e0, e1, e2] = *e;
    *e = [f00 * e0 + f01 * e1 + f02 * e2, f10 * e0 + f11 * e1 + f12 * e2, phi * e2];
    let (n00, n01, n10, n11) = (noise[0][0], noise[0][1], noise[1][0], noise[1][1]);
    let (m00, m01) = (f00 * n00 + f01 * n10, f00 * n01 + f01 * n11);
    let (m10, m11) = (f10 * n00 + f11 * n10, f10 * n01 + f11 * n11);
    noise[0][0] = (m00 * f00 + m01 * f01) + g0 * g0 * r;
    noise[0][1] = (m00 * f10 + m01 * f11) + g0 * g1 * r;
    noise[1][0] = (m10 * f00 + m11 * f01) + g1 * g0 * r;
    noise[1][1] = (m10 * f10 + m11 * f11) + g1 * g1 * r;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Calibration;

    fn bits(p: &Option<CurvePoint>) -> String {
        format!("{p:?}")
    }

    /// Columns of a sweep across σ_n (and σ_am), of every shape, with and without q.
    fn columns() -> Vec<Vec<Scenario>> {
        let mut cols = Vec::new();
        for svme in [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::Constant] {
            for (rate_hz, t_max_s) in [(10.0, 60.0), (3.0, 200.0), (1.0, 1.0), (1.0, 2.0)] {
                for q in [0.0, 1e-2] {
                    let base = Scenario { svme, rate_hz, t_max_s, ..Scenario::default() };
                    let mut col: Vec<Scenario> = [1e-6, 0.01, 0.3, 1.0, 7.0, 0.0, 1e3]
                        .iter()
                        .map(|&sigma_n| {
                            let mut s = Scenario { sigma_n, ..base.clone() };
                            s.estimators.q = q;
                            s
                        })
                        .collect();
                    col.push(Scenario { sigma_am: 0.0, sigma_n: 0.5, ..col[0].clone() });
                    col.push(Scenario { sigma_am: 1e5, sigma_n: 0.5, ..col[0].clone() });
                    cols.push(col);
                }
            }
        }
        cols
    }

    #[test]
    fn the_end_points_in_lanes_are_each_scenarios_own() {
        for kind in EstimatorKind::ALL {
            for col in columns() {
                for s in &col {
                    s.validate().expect("valid");
                }
                let together = exact_end_points(&col, kind);
                assert_eq!(together.len(), col.len());
                for (s, p) in col.iter().zip(&together) {
                    assert_eq!(bits(p), bits(&exact_end_point(s, kind)), "{kind:?} {s:?}");
                }
            }
        }
    }

    /// The claim behind compiling the propagation for AVX2: the same bits as the baseline
    /// (SSE2) compilation, for both SVME-modelling filters over every column (σ_n = 0 and
    /// > 0, q, every shape). Where the CPU lacks AVX2 both runs are the baseline.
    #[test]
    fn avx2_lanes_give_the_baselines_bits() {
        let mut groups = 0;
        for kind in [EstimatorKind::Augmented, EstimatorKind::Consider] {
            for col in columns() {
                for group in col.chunks(LANES) {
                    let dispatched = in_lanes_by(group, kind, None, propagate);
                    let baseline = in_lanes_by(group, kind, None, propagate_baseline);
                    assert!(dispatched.is_some(), "{kind:?} {group:?}");
                    let as_bits = |v: &Option<Vec<Option<CurvePoint>>>| format!("{v:?}");
                    assert_eq!(as_bits(&dispatched), as_bits(&baseline), "{kind:?} {group:?}");
                    groups += 1;
                }
            }
        }
        // Every column, in as many groups as its scenarios fill.
        let want: usize = columns().iter().map(|c| c.len().div_ceil(LANES)).sum();
        assert_eq!(groups, 2 * want);
    }

    #[test]
    fn lanes_compute_what_they_apply_to_and_nothing_else() {
        let col = &columns()[0];
        assert!(in_lanes(&col[..LANES], EstimatorKind::Consider, None).is_some());
        assert!(in_lanes(&col[..2], EstimatorKind::Augmented, None).is_some(), "a short group is padded");
        assert!(in_lanes(&col[..LANES], EstimatorKind::Kalman, None).is_none());
        assert!(in_lanes(&col[..LANES], EstimatorKind::FixedSample, None).is_none());
        let mut cal = col[..LANES].to_vec();
        for s in &mut cal {
            s.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.1 });
        }
        assert!(in_lanes(&cal, EstimatorKind::Augmented, None).is_none());
        // Scenarios whose events differ are each computed alone, with their own bits.
        let mixed: Vec<Scenario> =
            (0..LANES + 2).map(|i| Scenario { tn_s: 30.0 + i as f64, sigma_n: 0.2, ..Scenario::default() }).collect();
        assert!(in_lanes(&mixed[..LANES], EstimatorKind::Consider, None).is_none());
        for (s, p) in mixed.iter().zip(exact_end_points(&mixed, EstimatorKind::Consider)) {
            assert_eq!(bits(&p), bits(&exact_end_point(s, EstimatorKind::Consider)));
        }
    }
}
