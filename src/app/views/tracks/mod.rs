//! The tracks view: truth, measurements, the SVME, the estimates as they evolve, faded
//! Monte Carlo tracks, a time cursor; under it the errors of the highlighted run with
//! ±1σ and ±2σ bands from the exact covariance.

mod state;
mod ui;

pub use self::state::{EstimateSeries, TrackSeries, TracksState, cursor_sample, track_series};
pub use self::ui::ui;
