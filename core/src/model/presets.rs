//! Preset error budgets: a typical surveillance-radar range channel and azimuth channel,
//! each with the slowly varying error sources such a channel carries at once.
//!
//! The values are orders of magnitude, not the specification of any one radar: they are
//! chosen inside the accuracy limits published for air-traffic surveillance radars and
//! from the physics of each error, so that the budget shows the sources in realistic
//! proportion. `docs/error_budget.md` gives the same table for readers, with the
//! references. Sources (cited by short name below):
//!
//! * **[EC97]** EUROCONTROL, *Standard Document for Radar Surveillance in En-Route Airspace
//!   and Major Terminal Areas*, SUR.ET1.ST01.1000-STD-01-01, ed. 1.0, March 1997, and its
//!   successor *EUROCONTROL Specification for ATM Surveillance System Performance*
//!   (EUROCONTROL-SPEC-147, 2015/2021): the accuracy requirements of surveillance radars,
//!   systematic (bias) and random parts given separately, with range biases of the order
//!   of 100 m and azimuth biases of the order of 0.1° (≈ 1.7 mrad) as upper limits, random
//!   errors of the order of tens of metres and below 0.1°.
//! * **[J17]** Á. J. Jarama, J. López-Araquistain, G. de Miguel, J. A. Besada, *Complete
//!   Systematic Error Model of SSR for Sensor Registration in ATC Surveillance Networks*,
//!   Sensors 17 (2017): the physical causes of the biases: azimuth from antenna
//!   calibration (north alignment) and the angle-measuring device, range from clock
//!   (timing) errors and the atmosphere's refractivity.
//! * **[B05]** D. K. Barton, *Radar System Analysis and Modeling*, Artech House, 2005, and
//!   D. K. Barton, H. R. Ward, *Handbook of Radar Measurement*, Prentice-Hall, 1969: radar
//!   error budgets by component: bias, drift, multipath (an oscillating error whose phase
//!   depends on the geometry), propagation, noise.
//! * **[S72]** J. Saastamoinen, *Atmospheric correction for the troposphere and
//!   stratosphere in radio ranging of satellites*, AGU Geophysical Monograph 15 (1972): the
//!   zenith tropospheric delay, ≈ 2.3 m, growing as ≈ 1/sin(elevation) (≈ 25 m at 5°); a
//!   model removes most of it, leaving a residual of a few per cent that varies slowly
//!   with the weather (correlation times of tens of minutes to hours).
//!
//! Both presets track for 300 s at a 4 s scan (0.25 Hz), a typical terminal-area rotation.

use super::scenario::Scenario;
use super::source::{Source, SourceModel};

/// Name of the range-channel preset.
pub const RANGE_CHANNEL: &str = "Typical radar range channel";

/// Name of the azimuth-channel preset.
pub const AZIMUTH_CHANNEL: &str = "Typical azimuth channel";

/// A typical surveillance-radar range channel, in metres.
///
/// * `alignment` — constant, `σ_am` = 30 m: the range bias left after registration
///   (timing and cable delays, [J17]); well inside the bias limit of the order of 100 m of
///   [EC97].
/// * `thermal drift` — linear, `Tn` = 600 s, `σ_am` = 5 m: the receiver's and the
///   transponder's delays drift with temperature over tens of minutes; a few metres, a
///   small fraction of the bias ([B05]).
/// * `multipath` — sine with a random phase, `Tn` = 60 s, `σ_am` = 10 m: reflections off the
///   ground or the sea make an error that oscillates as the geometry changes, of a
///   fraction of the range cell (150 m for a 1 µs pulse), phase unknown ([B05]).
/// * `troposphere` — Gauss–Markov, `Tn` = 900 s, `σ_am` = 3 m: the residual of the
///   tropospheric delay after a standard correction, ~10 % of ≈ 25 m at low elevation
///   ([S72]), varying with the weather over tens of minutes.
/// * White noise `σ_n` = 40 m per plot: random range errors of tens of metres ([EC97]).
///
/// Target at 100 km closing at 250 m/s.
pub fn range_channel() -> Scenario {
    let mut s =
        Scenario { rate_hz: 0.25, sigma_n: 40.0, t_max_s: 300.0, u0: 100_000.0, u_dot: -250.0, ..Scenario::default() };
    s.set_sources(vec![
        Source::new("alignment", SourceModel::Constant, 300.0, 30.0),
        Source::new("thermal drift", SourceModel::Linear, 600.0, 5.0),
        Source::new("multipath", SourceModel::SinePhase, 60.0, 10.0),
        Source::new("troposphere", SourceModel::GaussMarkov, 900.0, 3.0),
    ]);
    s
}

/// A typical surveillance-radar azimuth channel, in milliradians.
///
/// * `north alignment` — constant, `σ_am` = 1 mrad (0.057°): the antenna's north
///   alignment and encoder offset left after registration ([J17]); inside the bias limit
///   of the order of 0.1° ≈ 1.7 mrad of [EC97].
/// * `encoder drift` — linear, `Tn` = 600 s, `σ_am` = 0.2 mrad: thermal and mechanical drift of
///   the angle measurement over tens of minutes ([B05]).
/// * `lobing` — sine with a random phase, `Tn` = 40 s, `σ_am` = 0.3 mrad: multipath and
///   radome effects on the beam's pointing, oscillating with the geometry ([B05]).
/// * `refraction` — Gauss–Markov, `Tn` = 600 s, `σ_am` = 0.05 mrad: horizontal refractivity
///   gradients bend the ray sideways far less than they delay it; a small, slow error.
/// * White noise `σ_n` = 1 mrad per plot (0.057°): random azimuth errors below 0.1° ([EC97]).
///
/// Target crossing at 2 mrad/s (200 m/s across at 100 km).
pub fn azimuth_channel() -> Scenario {
    let mut s = Scenario { rate_hz: 0.25, sigma_n: 1.0, t_max_s: 300.0, u0: 600.0, u_dot: 2.0, ..Scenario::default() };
    s.set_sources(vec![
        Source::new("north alignment", SourceModel::Constant, 300.0, 1.0),
        Source::new("encoder drift", SourceModel::Linear, 600.0, 0.2),
        Source::new("lobing", SourceModel::SinePhase, 40.0, 0.3),
        Source::new("refraction", SourceModel::GaussMarkov, 600.0, 0.05),
    ]);
    s
}

/// Every preset, by name.
pub fn all() -> [(&'static str, Scenario); 2] {
    [(RANGE_CHANNEL, range_channel()), (AZIMUTH_CHANNEL, azimuth_channel())]
}

#[cfg(test)]
mod tests {
    #[test]
    fn presets_are_valid() {
        for (name, s) in super::all() {
            assert!(s.validate().is_ok(), "{name}: {:?}", s.validate());
            assert_eq!(s.n_sources(), 4, "{name}");
        }
    }
}
