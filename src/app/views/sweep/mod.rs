//! The sweep view: a metric at the end of tracking over two scenario parameters, as a
//! heatmap with a colour bar, contour lines at the user's levels, the current scenario
//! marked, a hover readout, and a click that loads a grid point into the other views.

mod colour;
mod controls;
mod runner;
mod state;
mod ui;

pub(crate) use self::colour::{CONTOUR_STYLES, contour_name, viridis};
pub(crate) use self::controls::unit_of;
pub use self::state::{Contour, Grid, PREVIEW_BUDGET_MS, SweepState, parse_levels, preview_spec, spec_of};
pub(crate) use self::ui::axis_title;
pub use self::ui::ui;
