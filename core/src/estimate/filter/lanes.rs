//! [`LANES`] designs of one SVME-modelling filter (bias-augmented, consider) stepped
//! together, for scenarios that differ only in `σ_n`, `σ_am` and `q`: then every design
//! has the same events at the same times, and only the numbers differ.
//!
//! The operations are those of [`DesignSteps::next`] and [`Ud3`]'s updates for these
//! filters (a shape SVME, no calibrations), in the same order, on [`Lanes`], so every lane
//! has the bits of its own scalar design (`tests::each_lane_is_its_own_design`).
//! Measured on a sweep's cells: four scalar recursions interleaved step by step ran no
//! faster than one after the other (a step is longer than what the processor looks ahead
//! over), while in lanes the same steps run as SIMD, ~3× faster.

use super::{Cov, DesignSteps, Sym2};
use crate::estimate::lane::{LANES, Lanes, or};
use crate::estimate::ud::Ud3;

/// [`Ud3`] in lanes, state order `[β, U, U̇]`.
#[derive(Clone, Copy, Debug)]
struct UdLanes {
    u: [Lanes; 3],
    d: [Lanes; 3],
}

/// One pivot `j` of [`Ud3::rank_one`] (its `d_new`, `s·b` and next `c`), lane by lane.
#[inline(always)]
fn pivot(c: Lanes, s: Lanes, dj: Lanes) -> (Lanes, Lanes, Lanes) {
    let d_new = dj + c * s * s;
    let pos = d_new.positive();
    let b = Lanes::select(pos, c / d_new, Lanes::splat(0.0));
    let c_next = Lanes::select(pos, c * dj / d_new, c);
    (d_new, s * b, c_next)
}

impl UdLanes {
    /// [`Ud3::rank_one`].
    #[inline(always)]
    fn rank_one(&mut self, c: Lanes, a: [Lanes; 3]) {
        let [mut a0, mut a1, a2] = a;
        // j = 2.
        let s = a2;
        let (d_new, beta, c) = pivot(c, s, self.d[2]);
        let u02 = self.u[1];
        a0 = a0 - s * u02;
        self.u[1] = u02 + beta * a0;
        let u12 = self.u[2];
        a1 = a1 - s * u12;
        self.u[2] = u12 + beta * a1;
        self.d[2] = d_new;
        // j = 1.
        let s = a1;
        let (d_new, beta, c) = pivot(c, s, self.d[1]);
        let u01 = self.u[0];
        a0 = a0 - s * u01;
        self.u[0] = u01 + beta * a0;
        self.d[1] = d_new;
        self.d[0] = self.d[0] + c * a0 * a0;
    }

    /// [`Ud3::rank_one_bias`].
    #[inline(always)]
    fn rank_one_bias(&mut self, c: Lanes, a0: Lanes) {
        self.d[0] = self.d[0] + c * a0 * a0;
    }

    /// [`Ud3::update`].
    #[inline(always)]
    fn update(&mut self, h: [Lanes; 3], r: Lanes) -> ([Lanes; 3], Lanes) {
        let [u01, u02, u12] = self.u;
        let f = [h[0], u01 * h[0] + h[1], u02 * h[0] + u12 * h[1] + h[2]];
        let v = [self.d[0] * f[0], self.d[1] * f[1], self.d[2] * f[2]];
        let mut alpha = r + v[0] * f[0];
        self.d[0] = self.d[0] * (r / alpha);
        let mut b0 = v[0];
        // j = 1.
        let alpha_prev = alpha;
        alpha = alpha + v[1] * f[1];
        self.d[1] = self.d[1] * (alpha_prev / alpha);
        let lambda = -f[1] / alpha_prev;
        self.u[0] = u01 + b0 * lambda;
        b0 = b0 + u01 * v[1];
        let mut b1 = v[1];
        // j = 2.
        let alpha_prev = alpha;
        alpha = alpha + v[2] * f[2];
        self.d[2] = self.d[2] * (alpha_prev / alpha);
        let lambda = -f[2] / alpha_prev;
        self.u[1] = u02 + b0 * lambda;
        b0 = b0 + u02 * v[2];
        self.u[2] = u12 + b1 * lambda;
        b1 = b1 + u12 * v[2];
        let b2 = v[2];
        ([b0 / alpha, b1 / alpha, b2 / alpha], alpha)
    }

    /// Lane by lane, `if mask { a } else { self }`.
    fn take_where(&mut self, mask: [bool; LANES], a: &Self) {
        for i in 0..3 {
            self.u[i] = Lanes::select(mask, a.u[i], self.u[i]);
            self.d[i] = Lanes::select(mask, a.d[i], self.d[i]);
        }
    }
}

/// One event of the designs in lanes: what the exact propagation needs.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LaneEvent {
    /// Time, s.
    pub(crate) t_s: f64,
    /// Time since the previous event, s.
    pub(crate) dt_s: f64,
    /// Main sample index.
    pub(crate) sample: usize,
    /// The true measurement row `[1, 0, s(t)]`.
    pub(crate) h: [f64; 3],
    /// The gain of each lane, state order `[U, U̇, β]`.
    pub(crate) gain: [Lanes; 3],
    /// The true noise variance of each lane, u².
    pub(crate) r_true: Lanes,
}

/// [`LANES`] designs stepped together (see the module).
#[derive(Clone, Debug)]
pub(crate) struct DesignLanes {
    steps: Vec<DesignSteps>,
    ud: UdLanes,
    q_hat: Lanes,
    r_true: Lanes,
}

impl DesignLanes {
    /// The designs `steps` (just started, [`LANES`] of them) stepped together; `None`
    /// unless they are designs of an SVME-modelling filter with a shape SVME and no
    /// calibrations, of scenarios that differ only in `σ_n`, `σ_am` and `q`, with process
    /// noise in all of them or in none.
    pub(crate) fn new(steps: Vec<DesignSteps>) -> Option<Self> {
        let first = steps.first()?;
        let same_events = |d: &DesignSteps| {
            let blank = |d: &DesignSteps| {
                let mut s = d.s.clone();
                (s.sigma_n, s.sigma_am, s.estimators.q) = (0.0, 0.0, 0.0);
                s
            };
            d.m.models_bias
                && d.m.freeze_at.is_none()
                && d.cal.is_none()
                && d.s.svme.is_shape()
                && d.k == 2
                && d.m.estimates_bias == first.m.estimates_bias
                && (d.q_hat > 0.0) == (first.q_hat > 0.0)
                && blank(d) == blank(first)
        };
        if steps.len() != LANES || !steps.iter().all(same_events) {
            return None;
        }
        let mut uds = [Ud3::default(); LANES];
        for (ud, d) in uds.iter_mut().zip(&steps) {
            let Cov::Ud(u) = d.cov else { return None };
            *ud = u;
        }
        let lanes = |f: &dyn Fn(usize) -> f64| Lanes(std::array::from_fn(f));
        let ud = UdLanes {
            u: std::array::from_fn(|i| lanes(&|l| uds[l].u[i])),
            d: std::array::from_fn(|i| lanes(&|l| uds[l].d[i])),
        };
        let q_hat = lanes(&|l| steps[l].q_hat);
        let r_true = lanes(&|l| steps[l].s.sigma_n * steps[l].s.sigma_n);
        Some(Self { steps, ud, q_hat, r_true })
    }

    /// The next event of every lane ([`DesignSteps::next`]).
    #[inline(always)]
    pub(crate) fn next(&mut self) -> Option<LaneEvent> {
        let d = &self.steps[0];
        if d.k >= d.n {
            return None;
        }
        let (s, k) = (&d.s, d.k);
        let t_k = s.t_s(k);
        let shape = d.shapes.at(s, k, t_k);
        let dt_s = t_k - d.t_prev;
        let phi_bias = s.svme.transition(dt_s, s.tn_s);
        let estimates_bias = d.m.estimates_bias;
        let gain = self.step(dt_s, phi_bias, [1.0, 0.0, shape], estimates_bias);
        for d in &mut self.steps {
            d.t_prev = t_k;
            d.k += 1;
        }
        Some(LaneEvent { t_s: t_k, dt_s, sample: k, h: [1.0, 0.0, shape], gain, r_true: self.r_true })
    }

    /// [`DesignSteps::step`] of an SVME-modelling filter in the square-root form, at a
    /// main sample (`r_hat = 1`).
    #[inline(always)]
    fn step(&mut self, dt_s: f64, phi_bias: f64, h: [f64; 3], estimates_bias: bool) -> [Lanes; 3] {
        let sp = Lanes::splat;
        let ud = &mut self.ud;
        // Ud3::predict; a shape SVME's transition is 1.
        ud.u[2] = ud.u[2] + sp(dt_s);
        debug_assert_eq!(phi_bias, 1.0);
        if self.q_hat.positive()[0] {
            let q = self.q_hat;
            ud.rank_one(q * sp(dt_s) * sp(dt_s) * sp(dt_s) / sp(12.0), [sp(0.0), sp(1.0), sp(0.0)]);
            ud.rank_one(q * sp(dt_s), [sp(0.0), sp(0.5 * dt_s), sp(1.0)]);
        }
        // No Gauss–Markov process noise for a shape SVME.
        ud.d[0] = ud.d[0] + sp(0.0);
        let (k_opt, innov_var) = ud.update([sp(h[2]), sp(h[0]), sp(h[1])], sp(1.0));
        let k_opt = [k_opt[1], k_opt[2], k_opt[0]];
        let gain = if estimates_bias { k_opt } else { [k_opt[0], k_opt[1], sp(0.0)] };
        let dk = [gain[0] - k_opt[0], gain[1] - k_opt[1], gain[2] - k_opt[2]];
        // Lanes whose correction has a `[U, U̇]` part take the whole rank-one update; those
        // with a β part alone (the consider filter's) `Ud3::rank_one_bias`.
        let whole = or(dk[0].nonzero(), dk[1].nonzero());
        let bias_only: [bool; LANES] = std::array::from_fn(|l| !whole[l] && dk[2].0[l] != 0.0);
        if whole == [true; LANES] {
            ud.rank_one(innov_var, [dk[2], dk[0], dk[1]]);
        } else if whole.contains(&true) {
            let mut corrected = *ud;
            corrected.rank_one(innov_var, [dk[2], dk[0], dk[1]]);
            ud.take_where(whole, &corrected);
        }
        if bias_only.contains(&true) {
            let mut corrected = *ud;
            corrected.rank_one_bias(innov_var, dk[2]);
            ud.d[0] = Lanes::select(bias_only, corrected.d[0], ud.d[0]);
        }
        gain
    }

    /// Each lane's reported `[U, U̇]` covariance now, u² ([`DesignSteps::p_filter`]).
    pub(crate) fn p_filters(&mut self) -> Vec<Sym2> {
        let ud = self.ud;
        self.steps
            .iter_mut()
            .enumerate()
            .map(|(l, d)| {
                d.cov = Cov::Ud(Ud3 { u: ud.u.map(|x| x.0[l]), d: ud.d.map(|x| x.0[l]) });
                d.p_filter()
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::EstimatorKind;
    use crate::estimate::filter::CovarianceForm;
    use crate::model::{Scenario, SvmeModel};

    /// Lane scenarios: σ_n and σ_am spanning many decades (and 0), with and without q.
    fn lane_sets() -> Vec<Vec<Scenario>> {
        let mut sets = Vec::new();
        for svme in [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::Constant] {
            for q in [0.0, 1e-3] {
                // (σ_n, σ_am) of the lanes, taken LANES at a time from two starting points.
                let pairs = [(0.3, 1.0), (1e-3, 1.0), (10.0, 1.0), (0.0, 2.0)];
                let more = [(1.0, 0.0), (1.0, 1e6), (1e-8, 1e-8), (3.0, 0.01)];
                let all: Vec<(f64, f64)> = pairs.into_iter().chain(more).collect();
                for first in [0, 4] {
                    let set = (0..LANES)
                        .map(|l| all[(first + l) % all.len()])
                        .map(|(sigma_n, sigma_am)| {
                            let mut s = Scenario {
                                svme,
                                sigma_n,
                                sigma_am,
                                rate_hz: 5.0,
                                t_max_s: 40.0,
                                ..Scenario::default()
                            };
                            s.estimators.q = q;
                            s
                        })
                        .collect();
                    sets.push(set);
                }
            }
        }
        sets
    }

    #[test]
    fn each_lane_is_its_own_design() {
        for kind in [EstimatorKind::Augmented, EstimatorKind::Consider] {
            for set in lane_sets() {
                let start =
                    |s: &Scenario| DesignSteps::new(s, kind, CovarianceForm::SquareRoot, 1.0).expect("recursive");
                let mut scalar: Vec<DesignSteps> = set.iter().map(start).collect();
                let mut lanes = DesignLanes::new(set.iter().map(start).collect()).expect("lanes apply");
                let mut events = 0;
                while let Some(ev) = lanes.next() {
                    for (l, d) in scalar.iter_mut().enumerate() {
                        let e = d.next().expect("as many events");
                        assert_eq!((e.t_s, e.dt_s, e.sample), (ev.t_s, ev.dt_s, Some(ev.sample)));
                        assert_eq!(e.h.as_slice(), &ev.h);
                        assert_eq!(e.r_true.to_bits(), ev.r_true.0[l].to_bits());
                        for i in 0..3 {
                            assert_eq!(e.gain[i].to_bits(), ev.gain[i].0[l].to_bits(), "{kind:?} lane {l} gain {i}");
                        }
                    }
                    events += 1;
                }
                assert!(scalar.iter_mut().all(|d| d.next().is_none()));
                assert_eq!(events, set[0].n_samples() - 2);
                for (p, d) in lanes.p_filters().iter().zip(&scalar) {
                    assert_eq!(format!("{p:?}"), format!("{:?}", d.p_filter()));
                }
            }
        }
    }

    #[test]
    fn lanes_refuse_designs_whose_events_differ() {
        let kind = EstimatorKind::Consider;
        let start = |s: &Scenario| DesignSteps::new(s, kind, CovarianceForm::SquareRoot, 1.0).expect("recursive");
        let base = Scenario { sigma_n: 0.3, ..Scenario::default() };
        let with = |f: &dyn Fn(&mut Scenario)| {
            let mut set = vec![base.clone(); LANES];
            f(&mut set[2]);
            DesignLanes::new(set.iter().map(start).collect()).is_some()
        };
        assert!(with(&|s| s.sigma_n = 7.0));
        assert!(!with(&|s| s.tn_s = 61.0));
        assert!(!with(&|s| s.rate_hz = 11.0));
        assert!(!with(&|s| s.estimators.q = 1e-3), "process noise in some lanes only");
        let gm = Scenario { svme: SvmeModel::GaussMarkov, ..base.clone() };
        assert!(DesignLanes::new(vec![start(&gm); LANES]).is_none());
        assert!(DesignLanes::new(vec![start(&base); LANES - 1]).is_none());
        let plain = DesignSteps::new(&base, EstimatorKind::Kalman, CovarianceForm::SquareRoot, 1.0).expect("recursive");
        assert!(DesignLanes::new(vec![plain; LANES]).is_none());
    }
}
