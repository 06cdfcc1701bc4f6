//! SVME Lab's numerical core: everything that computes, nothing that draws. The `svme-lab`
//! crate re-exports these modules under the same paths (`svme_lab::analysis`, …); see its
//! documentation for the conventions (error = estimate − truth, units) and the module map.
//!
//! * [`model`]: the scenario (parameters and validation), its error sources and the SVME
//!   models, the presets, the random stream, simulated tracks.
//! * [`estimate`]: the fixed-sample least squares and the recursive filters (gain schedules).
//! * [`analysis`]: the paper's closed forms, exact discrete error curves, the error budget,
//!   Monte Carlo, sweeps, the conditioning monitor.
//! * [`radar`]: range and azimuth channels of a radar, the plan (x–y) picture.
//! * [`paper`]: the paper's equations 1–13 as printed and as corrected.

pub mod analysis;
pub mod estimate;
pub mod model;
pub mod paper;
pub mod radar;

pub use estimate::EstimatorKind;
pub use model::{Scenario, ScenarioError, Source, SourceModel, SvmeModel};
