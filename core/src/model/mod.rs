//! What is being measured: the scenario, the SVME models, the simulated measurements.

pub mod presets;
pub mod random;
pub mod ranges;
pub mod scenario;
pub mod source;
pub mod svme;
pub mod track;

pub use scenario::{Calibration, EstimatorSettings, LoadError, Scenario, ScenarioError};
pub use source::{Source, SourceModel};
pub use svme::{SampleShapes, SvmeModel};
