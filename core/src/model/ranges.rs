//! The one table of every scenario parameter's valid range.
//!
//! Validation ([`super::Scenario::validate`]), the app's sliders and typed fields, the URL
//! fragment, the saved settings and scenario files all ask this table, so a value is either
//! valid everywhere or refused everywhere with the same field name and range.

use super::scenario::ScenarioError;

/// A parameter's valid range, its unit and the span its slider covers in the app.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamRange {
    /// The parameter's name as in a saved scenario (`tn_s`, `calibration.rate_hz`, …).
    pub field: &'static str,
    /// Smallest valid value.
    pub lo: f64,
    /// Largest valid value.
    pub hi: f64,
    /// `lo` itself is not valid (a strict lower bound, e.g. `t_max_s > 0`).
    pub lo_open: bool,
    /// Only whole numbers are valid.
    pub integer: bool,
    /// Values between 0 and this are refused (their squares would underflow); 0 itself is
    /// valid when `lo` is 0.
    pub tiny: f64,
    /// The valid range in words with units (also the key of its translation).
    pub text: &'static str,
    /// The unit, as shown beside a value.
    pub unit: &'static str,
    /// The span the app's slider covers (typed values may go anywhere in `lo … hi`).
    pub slider: [f64; 2],
    /// The slider is logarithmic (the range spans decades).
    pub log: bool,
}

impl ParamRange {
    /// Whether `value` is valid.
    pub fn contains(&self, value: f64) -> bool {
        value.is_finite()
            && (if self.lo_open { value > self.lo } else { value >= self.lo })
            && value <= self.hi
            && (value == 0.0 || value.abs() >= self.tiny)
            && (!self.integer || value.fract() == 0.0)
    }

    /// `Ok` for a valid value, else the error naming the field and its range.
    pub fn check(&self, value: f64) -> Result<(), ScenarioError> {
        if self.contains(value) { Ok(()) } else { Err(self.error(value)) }
    }

    /// The error for a refused value.
    pub fn error(&self, value: f64) -> ScenarioError {
        ScenarioError { field: self.field, value: short_number(value), range: self.text }
    }

    /// `value` limited to the slider's span (for drawing the handle only).
    pub fn slider_span(&self) -> std::ops::RangeInclusive<f64> {
        self.slider[0]..=self.slider[1]
    }
}

/// A number in short form for messages: `1e-300`, not 300 digits.
pub fn short_number(v: f64) -> String {
    super::scenario::number_text(v)
}

/// SVME correlation interval `Tn`, s.
pub const TN_S: ParamRange = ParamRange {
    field: "tn_s",
    lo: 1e-3,
    hi: 1e7,
    lo_open: false,
    integer: false,
    tiny: 0.0,
    text: "must be between 0.001 s and 1e7 s",
    unit: "s",
    slider: [1.0, 36_000.0],
    log: true,
};

/// RMS of the SVME amplitude `σ_am`, u.
pub const SIGMA_AM: ParamRange = ParamRange {
    field: "sigma_am",
    lo: 0.0,
    hi: 1e9,
    lo_open: false,
    integer: false,
    tiny: 1e-100,
    text: "must be 0 or between 1e-100 and 1e9 u (smaller σ² underflow double precision)",
    unit: "u",
    slider: [0.0, 100.0],
    log: true,
};

/// Measurement rate, Hz.
pub const RATE_HZ: ParamRange = ParamRange {
    field: "rate_hz",
    lo: 1e-3,
    hi: 1e5,
    lo_open: false,
    integer: false,
    tiny: 0.0,
    text: "must be between 0.001 Hz and 1e5 Hz",
    unit: "Hz",
    slider: [0.1, 1000.0],
    log: true,
};

/// RMS of the white measurement noise `σ_n`, u.
pub const SIGMA_N: ParamRange = ParamRange {
    field: "sigma_n",
    lo: 0.0,
    hi: 1e9,
    lo_open: false,
    integer: false,
    tiny: 1e-100,
    text: "must be 0 or between 1e-100 and 1e9 u (smaller σ² underflow double precision)",
    unit: "u",
    slider: [0.0, 100.0],
    log: true,
};

/// Tracking time, s.
pub const T_MAX_S: ParamRange = ParamRange {
    field: "t_max_s",
    lo: 0.0,
    hi: 1e8,
    lo_open: true,
    integer: false,
    tiny: 0.0,
    text: "must be > 0 s and ≤ 1e8 s",
    unit: "s",
    slider: [0.1, 36_000.0],
    log: true,
};

/// True coordinate at `t = 0`, u.
pub const U0: ParamRange = ParamRange {
    field: "u0",
    lo: -1e12,
    hi: 1e12,
    lo_open: false,
    integer: false,
    tiny: 0.0,
    text: "must be a finite number with |u0| ≤ 1e12 u",
    unit: "u",
    slider: [-1e6, 1e6],
    log: false,
};

/// True rate of the coordinate, u/s.
pub const U_DOT: ParamRange = ParamRange {
    field: "u_dot",
    lo: -1e9,
    hi: 1e9,
    lo_open: false,
    integer: false,
    tiny: 0.0,
    text: "must be a finite number with |u_dot| ≤ 1e9 u/s",
    unit: "u/s",
    slider: [-1e4, 1e4],
    log: false,
};

/// Memory limit of the memory-limited filter, samples.
pub const N_MAX: ParamRange = ParamRange {
    field: "n_max",
    lo: 2.0,
    hi: 1e9,
    lo_open: false,
    integer: true,
    tiny: 0.0,
    text: "must be a whole number between 2 and 1e9 samples",
    unit: "samples",
    slider: [2.0, 10_000.0],
    log: true,
};

/// White-acceleration density of the Kalman filters, u²/s³.
pub const Q: ParamRange = ParamRange {
    field: "q",
    lo: 0.0,
    hi: 1e12,
    lo_open: false,
    integer: false,
    tiny: 0.0,
    text: "must be between 0 and 1e12 u²/s³ and ≤ 1e100 × sigma_n²",
    unit: "u²/s³",
    slider: [0.0, 100.0],
    log: true,
};

/// Calibration measurement rate, Hz.
pub const CAL_RATE_HZ: ParamRange = ParamRange {
    field: "calibration.rate_hz",
    lo: 1e-4,
    hi: 1e5,
    lo_open: false,
    integer: false,
    tiny: 0.0,
    text: "must be between 0.0001 Hz and 1e5 Hz",
    unit: "Hz",
    slider: [0.001, 10.0],
    log: true,
};

/// RMS noise of a calibration measurement, u (the ratios to `σ_am` and `σ_n` are checked
/// separately).
pub const CAL_SIGMA: ParamRange = ParamRange {
    field: "calibration.sigma",
    lo: 1e-100,
    hi: 1e9,
    lo_open: false,
    integer: false,
    tiny: 0.0,
    text: "must be between 1e-100 and 1e9 u, ≥ sigma_am / 1e12 and ≤ 1e100 × sigma_n",
    unit: "u",
    slider: [0.001, 10.0],
    log: true,
};

/// Monte Carlo runs of the app and of a link (the CLI's `mc` takes up to 1,000,000).
pub const MC_RUNS: ParamRange = ParamRange {
    field: "mc_runs",
    lo: 0.0,
    hi: 10_000.0,
    lo_open: false,
    integer: true,
    tiny: 0.0,
    text: "must be a whole number between 0 and 10,000",
    unit: "runs",
    slider: [0.0, 10_000.0],
    log: true,
};

/// The run shown in the tracks view.
pub const HIGHLIGHTED_RUN: ParamRange = ParamRange {
    field: "highlighted_run",
    lo: 0.0,
    hi: 1e6,
    lo_open: false,
    integer: true,
    tiny: 0.0,
    text: "must be a whole number between 0 and 1,000,000",
    unit: "",
    slider: [0.0, 1e6],
    log: false,
};

/// Width of an exported figure, px (the app's and the CLI's `figure --size`).
pub const FIGURE_WIDTH_PX: ParamRange = ParamRange {
    field: "figure.width_px",
    lo: 16.0,
    hi: 16_384.0,
    lo_open: false,
    integer: true,
    tiny: 0.0,
    text: "must be a whole number between 16 and 16,384 px",
    unit: "px",
    slider: [200.0, 4000.0],
    log: true,
};

/// Height of an exported figure, px.
pub const FIGURE_HEIGHT_PX: ParamRange = ParamRange { field: "figure.height_px", ..FIGURE_WIDTH_PX };

/// Every range of the table, for tests and documentation.
pub const ALL: [&ParamRange; 15] = [
    &TN_S,
    &SIGMA_AM,
    &RATE_HZ,
    &SIGMA_N,
    &T_MAX_S,
    &U0,
    &U_DOT,
    &N_MAX,
    &Q,
    &CAL_RATE_HZ,
    &CAL_SIGMA,
    &MC_RUNS,
    &HIGHLIGHTED_RUN,
    &FIGURE_WIDTH_PX,
    &FIGURE_HEIGHT_PX,
];

/// The range of a field by its saved name.
pub fn by_field(field: &str) -> Option<&'static ParamRange> {
    ALL.into_iter().find(|r| r.field == field)
}

/// A whole number typed or saved as text, range-checked as what it is (never through a
/// wrapping cast): `"4294967298"` stays 4294967298 on every target and is refused by range.
pub fn parse_whole(range: &ParamRange, text: &str) -> Result<u64, ScenarioError> {
    let refused = || ScenarioError { field: range.field, value: quote(text), range: range.text };
    let v: u64 = text.trim().parse().map_err(|_| refused())?;
    // Exact for every u64 the table admits (≤ 2^53); larger ones fall outside anyway.
    if range.contains(v as f64) { Ok(v) } else { Err(refused()) }
}

/// A user-supplied text quoted in a message: at most 40 characters, so a 100 kB value
/// cannot push the status bar off the screen.
pub fn quote(text: &str) -> String {
    const MAX: usize = 40;
    if text.chars().count() <= MAX {
        text.to_owned()
    } else {
        let head: String = text.chars().take(MAX).collect();
        format!("{head}…")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_are_in_or_out_as_stated() {
        assert!(TN_S.contains(1e-3) && TN_S.contains(1e7) && !TN_S.contains(9.99e-4) && !TN_S.contains(1.0001e7));
        assert!(!T_MAX_S.contains(0.0) && T_MAX_S.contains(1e-300));
        assert!(N_MAX.contains(2.0) && !N_MAX.contains(2.5) && !N_MAX.contains(1.0));
        assert!(!SIGMA_AM.contains(f64::NAN) && !SIGMA_AM.contains(f64::INFINITY) && !SIGMA_AM.contains(-0.1));
        for r in ALL {
            assert!(r.contains(r.slider[0].max(r.lo)) || r.lo_open, "{}: slider start valid", r.field);
            assert!(r.contains(r.slider[1]), "{}: slider end valid", r.field);
        }
    }

    #[test]
    fn whole_numbers_do_not_wrap() {
        assert_eq!(parse_whole(&N_MAX, "100"), Ok(100));
        for bad in ["4294967298", "4294967297", "1e9", "-3", "1", "18446744073709551616", "abc"] {
            let e = parse_whole(&N_MAX, bad).expect_err(bad);
            assert_eq!(e.field, "n_max");
        }
        assert_eq!(parse_whole(&N_MAX, "1000000000"), Ok(1_000_000_000));
    }

    #[test]
    fn numbers_and_quotes_stay_short() {
        assert_eq!(short_number(1e-300), "1e-300");
        assert_eq!(short_number(3.009e-15), "3.009e-15");
        assert_eq!(short_number(60.0), "60");
        assert!(SIGMA_N.contains(0.0) && !SIGMA_N.contains(1e-162) && SIGMA_N.contains(1e-100));
        assert_eq!(quote(&"x".repeat(100_000)).chars().count(), 41);
    }
}
