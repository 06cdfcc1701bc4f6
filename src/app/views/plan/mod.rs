//! The plan view: a radar at the origin, the target's true track, the measured plots, the
//! fixed-sample and recursive estimated tracks, faded Monte Carlo tracks, and at the time
//! cursor the 1σ/2σ error ellipses (SVME, noise, total) with the Monte Carlo scatter.
//! Left: the whole picture in km; right: the neighbourhood of the cursor in m.

mod controls;
mod state;
mod ui;

pub use self::state::{ELLIPSES, Part, PlanSeries, PlanState};
pub use self::ui::ui;
