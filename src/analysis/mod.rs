//! Error curves: the paper's closed forms, exact discrete curves, Monte Carlo.

pub mod closed_form;
pub mod conclusions;
pub mod csv;
pub mod exact;
pub mod monte_carlo;
pub mod stats;
