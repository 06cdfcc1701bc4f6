//! The error budget: for the chosen estimators at the end of tracking (or at the tracks
//! view's cursor), each error source's share of the position and velocity error variance,
//! the noise's share and the total, as sorted horizontal bars and a table.

mod chart;
mod settings;
mod state;
mod table;
mod ui;

pub(crate) use self::chart::row_label;
pub use self::settings::BudgetSettings;
pub use self::state::{BudgetState, Chart, cursor_time};
pub use self::ui::ui;
