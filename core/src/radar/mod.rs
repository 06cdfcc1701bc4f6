//! Radar geometry: a radar at the origin measures the range and azimuth of a target on a
//! straight course. Each channel is one of the paper's coordinates `U`, with its own SVME,
//! white noise and estimator; the estimated track is their conversion to the plane.
//!
//! Conventions: `x` east, `y` north, metres; azimuth `β` clockwise from north, in mrad
//! (the azimuth channel's unit `u` is mrad); heading likewise, in degrees. Errors are
//! estimate − truth, as everywhere.

pub mod plan;

use serde::{Deserialize, Serialize};

use crate::model::{Scenario, ScenarioError, SvmeModel};

/// One measurement channel: its SVME and white noise, in the channel's unit (m or mrad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Channel {
    /// SVME model.
    pub svme: SvmeModel,
    /// SVME correlation interval `Tn`, s.
    pub tn_s: f64,
    /// RMS SVME amplitude `σ_am`.
    pub sigma_am: f64,
    /// RMS white noise `σ_n`.
    pub sigma_n: f64,
}

impl Default for Channel {
    fn default() -> Self {
        Self { svme: SvmeModel::Sine, tn_s: 60.0, sigma_am: 1.0, sigma_n: 1.0 }
    }
}

/// A radar tracking experiment in the plane.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RadarScenario {
    /// Target east coordinate at `t = 0`, m.
    pub x0_m: f64,
    /// Target north coordinate at `t = 0`, m.
    pub y0_m: f64,
    /// Course, degrees clockwise from north.
    pub heading_deg: f64,
    /// Speed, m/s.
    pub speed_mps: f64,
    /// Revisit rate, Hz (both channels).
    pub rate_hz: f64,
    /// Tracking time, s.
    pub t_max_s: f64,
    /// Range channel, metres: e.g. a propagation error.
    pub range: Channel,
    /// Azimuth channel, mrad: e.g. a misalignment drift.
    pub azimuth: Channel,
    /// Random seed of the measurement errors.
    pub seed: u64,
}

impl Default for RadarScenario {
    /// A target 50 km north-east of the radar inbound at 250 m/s, 8° off the radial, a
    /// sinusoidal range error of 20 m and a linear azimuth drift of 1 mrad, tracked for
    /// 60 s at 1 Hz.
    fn default() -> Self {
        Self {
            x0_m: 30_000.0,
            y0_m: 40_000.0,
            heading_deg: 225.0,
            speed_mps: 250.0,
            rate_hz: 1.0,
            t_max_s: 60.0,
            range: Channel { svme: SvmeModel::Sine, tn_s: 60.0, sigma_am: 20.0, sigma_n: 10.0 },
            azimuth: Channel { svme: SvmeModel::Linear, tn_s: 60.0, sigma_am: 1.0, sigma_n: 0.5 },
            seed: 1,
        }
    }
}

/// Which channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// Range, m.
    Range,
    /// Azimuth, mrad.
    Azimuth,
}

/// Closest the target may come to the radar, m (the azimuth is undefined at the radar).
pub const MIN_RANGE_M: f64 = 100.0;

fn check(field: &'static str, value: f64, ok: bool, range: &'static str) -> Result<(), ScenarioError> {
    if value.is_finite() && ok { Ok(()) } else { Err(ScenarioError { field, value: format!("{value}"), range }) }
}

impl RadarScenario {
    /// Checks every parameter; the first bad one is named with its valid range.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        check("x0_m", self.x0_m, self.x0_m.abs() <= 1e7, "must be a finite number with |x0| ≤ 1e7 m")?;
        check("y0_m", self.y0_m, self.y0_m.abs() <= 1e7, "must be a finite number with |y0| ≤ 1e7 m")?;
        check("heading_deg", self.heading_deg, self.heading_deg.abs() <= 360.0, "must be between −360° and 360°")?;
        check("speed_mps", self.speed_mps, (0.0..=1e4).contains(&self.speed_mps), "must be between 0 and 1e4 m/s")?;
        for (which, c) in [(Which::Range, &self.range), (Which::Azimuth, &self.azimuth)] {
            let (tn, am, n) = match which {
                Which::Range => ("range.tn_s", "range.sigma_am", "range.sigma_n"),
                Which::Azimuth => ("azimuth.tn_s", "azimuth.sigma_am", "azimuth.sigma_n"),
            };
            check(tn, c.tn_s, c.tn_s >= 1e-3 && c.tn_s <= 1e7, "must be between 0.001 s and 1e7 s")?;
            check(am, c.sigma_am, (0.0..=1e6).contains(&c.sigma_am), "must be between 0 and 1e6 (m or mrad)")?;
            check(n, c.sigma_n, (0.0..=1e6).contains(&c.sigma_n), "must be between 0 and 1e6 (m or mrad)")?;
        }
        // The channel scenarios check rate, tracking time, sample count and σ_am/σ_n.
        for which in [Which::Range, Which::Azimuth] {
            self.channel_scenario(which).validate().map_err(|e| ScenarioError {
                field: match e.field {
                    "rate_hz" => "rate_hz",
                    "t_max_s" => "t_max_s",
                    "sigma_am" if which == Which::Range => "range.sigma_am",
                    "sigma_am" => "azimuth.sigma_am",
                    "sigma_n" if which == Which::Range => "range.sigma_n",
                    "sigma_n" => "azimuth.sigma_n",
                    other => other,
                },
                ..e
            })?;
        }
        let closest = self.closest_approach_m();
        if closest < MIN_RANGE_M {
            return Err(ScenarioError {
                field: "heading_deg",
                value: format!("{}", self.heading_deg),
                range: "the course passes within 100 m of the radar during tracking: choose another start or heading",
            });
        }
        Ok(())
    }

    /// Unit vector of the course (east, north).
    fn course(&self) -> (f64, f64) {
        let h = self.heading_deg.to_radians();
        (libm::sin(h), libm::cos(h))
    }

    /// True position at `t_s`, m.
    pub fn position(&self, t_s: f64) -> (f64, f64) {
        let (ex, ey) = self.course();
        (self.x0_m + self.speed_mps * ex * t_s, self.y0_m + self.speed_mps * ey * t_s)
    }

    /// True range (m) and azimuth (mrad) at `t_s`. The azimuth is continuous along the
    /// track: within π of its value at `t = 0` (a straight course that keeps clear of the
    /// radar turns by less than π), so a course crossing due south does not jump by 2π.
    pub fn range_azimuth(&self, t_s: f64) -> (f64, f64) {
        use std::f64::consts::{PI, TAU};
        let (x, y) = self.position(t_s);
        let b0 = libm::atan2(self.x0_m, self.y0_m);
        let mut d = libm::atan2(x, y) - b0;
        if d > PI {
            d -= TAU;
        } else if d <= -PI {
            d += TAU;
        }
        (libm::hypot(x, y), 1e3 * (b0 + d))
    }

    /// Smallest range over the tracking interval, m.
    pub fn closest_approach_m(&self) -> f64 {
        let (ex, ey) = self.course();
        let v = self.speed_mps;
        // Time of the closest point of the infinite line, clamped into [0, t_max].
        let t_star = if v > 0.0 { -(self.x0_m * ex + self.y0_m * ey) / v } else { 0.0 };
        let t = t_star.clamp(0.0, self.t_max_s);
        let (x, y) = self.position(t);
        libm::hypot(x, y)
    }

    /// The channel as one of the paper's coordinates: its SVME and noise at the radar's
    /// rate, with the truth's value and rate at `t = 0` (the filters do not use them).
    pub fn channel_scenario(&self, which: Which) -> Scenario {
        let c = match which {
            Which::Range => self.range,
            Which::Azimuth => self.azimuth,
        };
        let (r0, b0) = self.range_azimuth(0.0);
        let h = 1e-3;
        let (r1, b1) = self.range_azimuth(h);
        let (u0, u_dot) = match which {
            Which::Range => (r0, (r1 - r0) / h),
            Which::Azimuth => (b0, (b1 - b0) / h),
        };
        Scenario {
            tn_s: c.tn_s,
            sigma_am: c.sigma_am,
            rate_hz: self.rate_hz,
            sigma_n: c.sigma_n,
            t_max_s: self.t_max_s,
            u0,
            u_dot,
            svme: c.svme,
            seed: self.seed.wrapping_mul(2).wrapping_add(u64::from(which == Which::Azimuth)),
            ..Scenario::default()
        }
    }

    /// Number of revisits.
    pub fn n_samples(&self) -> usize {
        self.channel_scenario(Which::Range).n_samples()
    }

    /// Time of revisit `i`, s.
    pub fn t_s(&self, i: usize) -> f64 {
        i as f64 / self.rate_hz
    }
}
