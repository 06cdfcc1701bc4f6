//! Preset scenarios (filled below).
