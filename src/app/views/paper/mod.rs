//! The Paper view: the paper's equations as printed and as corrected (from
//! `paper::errata`, the source of `docs/errata.md` too), its Fig. 3 with the conclusion's
//! figures computed live for the current `Tn` and sample rate, and the note on when
//! rounding decides a curve.

mod state;
mod ui;

pub use self::state::{Fig3, PaperState, fig3_scenario};
pub use self::ui::{CURVE_NAMES, ui};
