//! The paper itself: its equations as printed and as corrected, in both of the app's
//! languages. One source for the app's Paper view and for `docs/errata.md`, whose
//! equation section is generated from it (`svme-lab errata`) and checked by a test.

pub mod diff;
pub mod errata;
pub mod stability;
