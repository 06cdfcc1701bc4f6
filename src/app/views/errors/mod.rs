//! The error-components view: SVME, noise and total over tracking time, with the paper's
//! continuous curve, the exact discrete curves, Monte Carlo and NEES.

mod by_source;
mod by_source_ui;
mod legend;
mod state;
mod ui;

pub use self::by_source::{SourceLines, SourceSeries};
pub use self::state::{Components, ErrorSeries, ErrorsState, EstimatorSeries, McSeries, Quantity, Scale, error_series};
pub use self::ui::{NEES_TITLE, titles, ui};
