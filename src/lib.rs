//! SVME Lab: how slowly varying measurement errors (SVME) distort the estimates of a
//! straight radar trajectory, after Kovalenko et al., *The influence of measurement
//! errors on the estimates of target trajectory parameters*.
//!
//! Conventions, everywhere: error = estimate − truth; time in s, rate in Hz, the
//! coordinate `U` in a unit `u` (m, mrad, …), its rate in u/s. SVME-induced errors are
//! reported per unit amplitude `ΔUmax` and their covariances scaled by `σ_am²`.
//!
//! Module map:
//! * [`model`]: the scenario (parameters and validation), its error sources and the SVME
//!   models, the presets, the random stream, simulated tracks.
//! * [`estimate`]: the fixed-sample least squares and the recursive filters (gain schedules).
//! * [`analysis`]: the paper's closed forms (printed and corrected), exact discrete error
//!   curves for every estimator (in total and per error source), the error budget, Monte
//!   Carlo with confidence limits and NEES.
//! * [`radar`]: range and azimuth channels of a radar, the plan (x–y) picture with error ellipses.
//! * [`paper`]: the paper's equations 1–13 as printed and as corrected, in English and
//!   Ukrainian: the source of the app's Paper view and of `docs/errata.md`'s equation section.
//! * [`figure`]: one plot (title, axis titles with units, ticks, legend, series) as a
//!   standalone SVG or a PNG, for slides and papers.
//! * [`study`]: a study file (scenario, estimators, Monte Carlo, plan and sweep settings),
//!   the command-line flags over it, and the headless commands shared by the CLI and Python.
//! * `cli` (native): the headless `curves`, `mc`, `sweep`, `budget`, `plan`, `digest` and `errata` commands.
//! * `app` (feature `gui`): the interactive desktop and browser app.
//!
//! The numerical core never depends on egui; the app lives behind the `gui` feature.

// The numerical core is its own crate (`core/`); its modules keep their paths here.
pub use svme_lab_core::{analysis, estimate, model, paper, radar};

pub mod figure;
pub mod study;

#[cfg(feature = "gui")]
pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;

pub use estimate::EstimatorKind;
pub use model::{Scenario, ScenarioError, Source, SourceModel, SvmeModel};
