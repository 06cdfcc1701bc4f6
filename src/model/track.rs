//! One simulated track: the true straight trajectory, the SVME, the measurements.
//!
//! Measurements are truth + SVME + white noise at `t_i = i / rate_hz`; calibration
//! measurements (when enabled) see the SVME + their own noise. Random draws, in this
//! order, from the run's own stream: the SVME amplitude (or the Gauss–Markov state at
//! `t = 0`), then for every event in time order (calibrations before a main sample at
//! a later time) the Gauss–Markov innovation (that model only) and the event's noise.

use super::random::NormalStream;
use super::{Scenario, SvmeModel};

/// A simulated track.
#[derive(Clone, Debug, Default)]
pub struct Track {
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// True coordinate `U0 + U̇·t`, u.
    pub truth: Vec<f64>,
    /// SVME at each sample, u.
    pub svme: Vec<f64>,
    /// Measurements, u.
    pub z: Vec<f64>,
    /// Calibration measurement times, s.
    pub cal_t_s: Vec<f64>,
    /// Calibration measurements (SVME + calibration noise), u.
    pub z_cal: Vec<f64>,
    /// The run's SVME amplitude `ΔUmax` (shape models), u.
    pub amplitude: f64,
}

/// Simulates run `run` of the scenario's seed.
pub fn simulate(s: &Scenario, run: u64) -> Track {
    let mut rng = NormalStream::new(s.seed, run);
    let n = s.n_samples();
    let cal_t_s = s.calibration_times();
    let cal_sigma = s.estimators.calibration.map_or(0.0, |c| c.sigma);
    let gm = s.svme == SvmeModel::GaussMarkov;
    let mut tr = Track {
        t_s: Vec::with_capacity(n),
        truth: Vec::with_capacity(n),
        svme: Vec::with_capacity(n),
        z: Vec::with_capacity(n),
        z_cal: Vec::with_capacity(cal_t_s.len()),
        ..Track::default()
    };
    let first = s.sigma_am * rng.normal();
    tr.amplitude = if gm { 0.0 } else { first };
    let mut b = first;
    let mut t_prev = 0.0;
    let gm_step = |rng: &mut NormalStream, t: f64, t_prev: f64, b: &mut f64| {
        if gm && t > t_prev {
            let phi = s.svme.transition(t - t_prev, s.tn_s);
            *b = phi * *b + s.sigma_am * (1.0 - phi * phi).max(0.0).sqrt() * rng.normal();
        }
    };
    let mut cal = cal_t_s.iter().copied().peekable();
    for i in 0..n {
        let t = s.t_s(i);
        while let Some(tc) = cal.next_if(|&tc| tc < t) {
            gm_step(&mut rng, tc, t_prev, &mut b);
            t_prev = tc;
            let e = if gm { b } else { first * s.svme.shape(tc, s.tn_s) };
            tr.z_cal.push(e + cal_sigma * rng.normal());
        }
        if i > 0 {
            gm_step(&mut rng, t, t_prev, &mut b);
        }
        t_prev = t;
        let e = if gm { b } else { first * s.svme.shape(t, s.tn_s) };
        let truth = s.u0 + s.u_dot * t;
        tr.t_s.push(t);
        tr.truth.push(truth);
        tr.svme.push(e);
        tr.z.push(truth + e + s.sigma_n * rng.normal());
    }
    tr.cal_t_s = cal_t_s;
    tr
}
