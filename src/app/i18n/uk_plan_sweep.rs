//! Ukrainian translations: see `super` for how the tables are used.

/// (English, Ukrainian) pairs.
pub static UK: &[(&str, &str)] = &[];
