//! Error curves: the paper's closed forms, exact discrete curves (in total and per error
//! source), the error budget, Monte Carlo.

pub mod budget;
pub mod closed_form;
pub mod conclusions;
pub mod conditioning;
pub mod contour;
pub mod csv;
pub mod digest;
pub mod exact;
pub mod information;
pub mod monte_carlo;
pub mod sources;
pub mod stats;
pub mod sweep;
pub mod table;
