//! Design-space sweeps: one metric at the end of tracking over a grid of two scenario
//! parameters, from the exact curves (nothing is sampled).
//!
//! Conventions as everywhere: error = estimate − truth, RMS over the random SVME
//! amplitude (or process) and the white noise, position in `u` at the last sample,
//! velocity in `u/s`. Grid values are stored row by row: `values[iy * nx + ix]`.

use std::collections::BTreeMap;

use super::exact::{CurvePoint, exact_end_point, exact_end_points};
use super::information::{self, AugmentedGeometry};
use crate::estimate::EstimatorKind;
use crate::estimate::filter::Sym2;
use crate::model::scenario::number_text;
use crate::model::{Scenario, ScenarioError};

/// Largest number of points on one sweep axis.
pub const MAX_AXIS_POINTS: usize = 1000;

/// Largest number of grid cells of one sweep.
pub const MAX_CELLS: usize = 250_000;

/// A scenario parameter that a sweep can vary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum SweepParam {
    /// SVME correlation interval `Tn`, s (the first error source's, with several).
    Tn,
    /// RMS SVME amplitude `σ_am`, u (the first error source's, with several).
    SigmaAm,
    /// Measurement rate, Hz.
    Rate,
    /// White-noise RMS `σ_n`, u.
    Noise,
    /// Tracking time, s.
    TMax,
    /// Process-noise density `q`, u²/s³.
    Q,
    /// Memory limit of the memory-limited filter, samples.
    NMax,
    /// Calibration rate of the bias-augmented filter, Hz (turns calibration on).
    CalRate,
    /// Calibration noise RMS, u (turns calibration on).
    CalNoise,
}

impl SweepParam {
    /// Every parameter, in display order.
    pub const ALL: [Self; 9] = [
        Self::Tn,
        Self::SigmaAm,
        Self::Rate,
        Self::Noise,
        Self::TMax,
        Self::Q,
        Self::NMax,
        Self::CalRate,
        Self::CalNoise,
    ];

    /// Name as on the command line (`--x tn:…`), the same as the scenario option's flag.
    pub fn name(self) -> &'static str {
        match self {
            Self::Tn => "tn",
            Self::SigmaAm => "sigma-am",
            Self::Rate => "rate",
            Self::Noise => "noise",
            Self::TMax => "t-max",
            Self::Q => "q",
            Self::NMax => "n-max",
            Self::CalRate => "cal-rate",
            Self::CalNoise => "cal-noise",
        }
    }

    /// Parses a name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Symbol and unit for axis labels.
    pub fn label(self) -> &'static str {
        match self {
            Self::Tn => "Tn (s)",
            Self::SigmaAm => "σ_am (u)",
            Self::Rate => "rate (Hz)",
            Self::Noise => "σ_n (u)",
            Self::TMax => "tracking time (s)",
            Self::Q => "q (u²/s³)",
            Self::NMax => "n_max (samples)",
            Self::CalRate => "calibration rate (Hz)",
            Self::CalNoise => "calibration σ (u)",
        }
    }

    /// The parameter's value in a scenario (calibration off: the default calibration's).
    pub fn get(self, s: &Scenario) -> f64 {
        let cal = s.estimators.calibration.unwrap_or_default();
        match self {
            Self::Tn => s.tn_s,
            Self::SigmaAm => s.sigma_am,
            Self::Rate => s.rate_hz,
            Self::Noise => s.sigma_n,
            Self::TMax => s.t_max_s,
            Self::Q => s.estimators.q,
            Self::NMax => s.estimators.n_max as f64,
            Self::CalRate => cal.rate_hz,
            Self::CalNoise => cal.sigma,
        }
    }

    /// Sets the parameter. With `t_max_follows_tn`, setting `Tn` also sets the tracking
    /// time (the paper tracks over one `Tn`). `n_max` is rounded to a whole number.
    pub fn set(self, s: &mut Scenario, value: f64, t_max_follows_tn: bool) {
        let mut cal = s.estimators.calibration.unwrap_or_default();
        match self {
            Self::Tn => {
                s.tn_s = value;
                if t_max_follows_tn {
                    s.t_max_s = value;
                }
            }
            Self::SigmaAm => s.sigma_am = value,
            Self::Rate => s.rate_hz = value,
            Self::Noise => s.sigma_n = value,
            Self::TMax => s.t_max_s = value,
            Self::Q => s.estimators.q = value,
            // Saturating float-to-int cast; validation catches the out-of-range values.
            Self::NMax => s.estimators.n_max = value.round().max(0.0) as usize,
            Self::CalRate => {
                cal.rate_hz = value;
                s.estimators.calibration = Some(cal);
            }
            Self::CalNoise => {
                cal.sigma = value;
                s.estimators.calibration = Some(cal);
            }
        }
    }
}

/// How the points of an axis are spaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum AxisScale {
    /// Evenly spaced values.
    Linear,
    /// Evenly spaced logarithms (needs a positive range).
    Log,
}

/// One axis of a sweep: `n` values of `param` from `lo` to `hi` inclusive.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SweepAxis {
    /// The parameter.
    pub param: SweepParam,
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Spacing.
    pub scale: AxisScale,
    /// Number of values (2 … [`MAX_AXIS_POINTS`]).
    pub n: usize,
}

/// A sweep that cannot be run, with the part of its description that is wrong.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// An axis description is malformed or out of range.
    #[error("{axis}: {problem}")]
    Axis {
        /// Which axis (`x` or `y`) or the axis text.
        axis: String,
        /// What is wrong, with the valid form or range.
        problem: AxisProblem,
    },
    /// A grid point gives an invalid scenario.
    #[error("at {at}: {error}")]
    Cell {
        /// The grid point, e.g. `tn = 1e-4, rate = 10`.
        at: String,
        /// The scenario field that is out of range.
        error: ScenarioError,
    },
}

/// What is wrong with a sweep axis or grid. The texts (`Display`) give the valid form or
/// range; the app words them in its own language from the fields.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AxisProblem {
    /// The axis text is malformed (parsing only): the explanation.
    #[error("{0}")]
    Form(String),
    /// An end of the range is not a finite number.
    #[error("the range must be finite numbers")]
    NotFinite,
    /// `lo ≥ hi`.
    #[error("range {}..{}: lo must be below hi", number_text(*.lo), number_text(*.hi))]
    Reversed {
        /// Start of the range.
        lo: f64,
        /// End of the range.
        hi: f64,
    },
    /// A log axis that starts at or below zero.
    #[error("range {}..{}: a log axis needs lo > 0", number_text(*.lo), number_text(*.hi))]
    LogNonPositive {
        /// Start of the range.
        lo: f64,
        /// End of the range.
        hi: f64,
    },
    /// Too few or too many points on an axis.
    #[error("{n} points: must be between 2 and {max}")]
    Points {
        /// The points asked for.
        n: usize,
        /// The most allowed.
        max: usize,
    },
    /// Too many grid points in all.
    #[error("{nx} × {ny} points: at most {max} grid points")]
    TooManyCells {
        /// Points on x.
        nx: usize,
        /// Points on y.
        ny: usize,
        /// The most allowed.
        max: usize,
    },
    /// Both axes sweep the same parameter.
    #[error("sweeps {} like x: choose two different parameters", .0.name())]
    SameParam(SweepParam),
}

impl SweepAxis {
    /// Parses `name:lo..hi:scale:n`, e.g. `tn:10..600:log:40` (`scale` is `lin` or `log`).
    pub fn parse(spec: &str) -> Result<Self, SweepError> {
        let axis_text = format!("'{spec}'");
        let bad = |message: String| SweepError::Axis { axis: axis_text.clone(), problem: AxisProblem::Form(message) };
        let form = "expected name:lo..hi:lin|log:n, e.g. tn:10..600:log:40";
        let parts: Vec<&str> = spec.trim().split(':').collect();
        let [name, range, scale, n] = parts.as_slice() else {
            return Err(bad(form.to_owned()));
        };
        let names = SweepParam::ALL.map(SweepParam::name).join(", ");
        let param =
            SweepParam::from_name(name).ok_or_else(|| bad(format!("unknown parameter '{name}': one of {names}")))?;
        let (lo, hi) = range.split_once("..").ok_or_else(|| bad(format!("range '{range}': {form}")))?;
        let num = |t: &str| t.trim().parse::<f64>().map_err(|_| bad(format!("'{t}' is not a number")));
        let (lo, hi) = (num(lo)?, num(hi)?);
        let scale = match *scale {
            "lin" | "linear" => AxisScale::Linear,
            "log" => AxisScale::Log,
            other => return Err(bad(format!("scale '{other}': must be lin or log"))),
        };
        let n = n.trim().parse::<usize>().map_err(|_| bad(format!("point count '{n}' is not a whole number")))?;
        let axis = Self { param, lo, hi, scale, n };
        axis.check().map_err(|problem| SweepError::Axis { axis: axis_text.clone(), problem })?;
        Ok(axis)
    }

    /// Checks the range and count (not whether each value makes a valid scenario).
    pub fn check(&self) -> Result<(), AxisProblem> {
        let (lo, hi) = (self.lo, self.hi);
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(AxisProblem::NotFinite);
        }
        if lo >= hi {
            return Err(AxisProblem::Reversed { lo, hi });
        }
        if self.scale == AxisScale::Log && lo <= 0.0 {
            return Err(AxisProblem::LogNonPositive { lo, hi });
        }
        if self.n < 2 || self.n > MAX_AXIS_POINTS {
            return Err(AxisProblem::Points { n: self.n, max: MAX_AXIS_POINTS });
        }
        Ok(())
    }

    /// The axis values, `lo` first and `hi` last.
    pub fn values(&self) -> Vec<f64> {
        let last = (self.n.max(2) - 1) as f64;
        (0..self.n)
            .map(|i| {
                let f = i as f64 / last;
                if i + 1 == self.n {
                    return self.hi;
                }
                match self.scale {
                    AxisScale::Linear => self.lo + (self.hi - self.lo) * f,
                    AxisScale::Log => self.lo * libm::pow(self.hi / self.lo, f),
                }
            })
            .collect()
    }

    /// Plot coordinate of a value: the value itself, or its base-10 logarithm.
    pub fn coord(&self, value: f64) -> f64 {
        match self.scale {
            AxisScale::Linear => value,
            AxisScale::Log => libm::log10(value),
        }
    }

    /// The value at a plot coordinate (inverse of [`Self::coord`]).
    pub fn value_at(&self, coord: f64) -> f64 {
        match self.scale {
            AxisScale::Linear => coord,
            AxisScale::Log => libm::pow(10.0, coord),
        }
    }

    /// The axis text, as parsed by [`Self::parse`].
    pub fn spec(&self) -> String {
        let scale = if self.scale == AxisScale::Log { "log" } else { "lin" };
        format!("{}:{}..{}:{scale}:{}", self.param.name(), self.lo, self.hi, self.n)
    }
}

/// What a sweep measures at the end of tracking.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Metric {
    /// RMS position error from the SVME, u.
    SvmeRmsPos,
    /// RMS position error from the white noise, u.
    NoiseRmsPos,
    /// RMS total position error, u.
    TotalRmsPos,
    /// RMS velocity error from the SVME, u/s.
    SvmeRmsVel,
    /// RMS velocity error from the white noise, u/s.
    NoiseRmsVel,
    /// RMS total velocity error, u/s.
    TotalRmsVel,
    /// Total RMS position error of the plain Kalman filter ÷ that of the bias-augmented one.
    AugmentedGainPos,
    /// Total RMS velocity error of the plain Kalman filter ÷ that of the bias-augmented one.
    AugmentedGainVel,
    /// Mean NEES of the chosen estimator, `E[εᵀ P⁻¹ ε] = tr(P⁻¹ Σ)` over (position, velocity): 2 when honest.
    MeanNees,
    /// Share of source `i` (index in `Scenario::sources`) in the total position error
    /// variance, 0 … 1 (`share_pos:i`; not in [`Metric::ALL`], which lists the fixed metrics).
    SourceSharePos(u16),
    /// Share of source `i` in the total velocity error variance, 0 … 1 (`share_vel:i`).
    SourceShareVel(u16),
}

impl Metric {
    /// Every metric, in display order.
    pub const ALL: [Self; 9] = [
        Self::TotalRmsVel,
        Self::SvmeRmsVel,
        Self::NoiseRmsVel,
        Self::TotalRmsPos,
        Self::SvmeRmsPos,
        Self::NoiseRmsPos,
        Self::AugmentedGainVel,
        Self::AugmentedGainPos,
        Self::MeanNees,
    ];

    /// Name as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::SvmeRmsPos => "svme_rms_pos",
            Self::NoiseRmsPos => "noise_rms_pos",
            Self::TotalRmsPos => "total_rms_pos",
            Self::SvmeRmsVel => "svme_rms_vel",
            Self::NoiseRmsVel => "noise_rms_vel",
            Self::TotalRmsVel => "total_rms_vel",
            Self::AugmentedGainPos => "augmented_gain_pos",
            Self::AugmentedGainVel => "augmented_gain_vel",
            Self::MeanNees => "mean_nees",
            Self::SourceSharePos(_) => "share_pos",
            Self::SourceShareVel(_) => "share_vel",
        }
    }

    /// The full name, with a share metric's source index: `total_rms_vel`, `share_pos:2`.
    pub fn spec(self) -> String {
        match self {
            Self::SourceSharePos(i) | Self::SourceShareVel(i) => format!("{}:{i}", self.name()),
            _ => self.name().to_owned(),
        }
    }

    /// Parses a name: one of [`Metric::ALL`]'s, or `share_pos:I` / `share_vel:I` with a
    /// source index `I` (0 is the first source).
    pub fn from_name(name: &str) -> Option<Self> {
        if let Some((head, index)) = name.split_once(':') {
            let i: u16 = index.trim().parse().ok()?;
            return match head {
                "share_pos" => Some(Self::SourceSharePos(i)),
                "share_vel" => Some(Self::SourceShareVel(i)),
                _ => None,
            };
        }
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// The source a share metric is of.
    pub fn source_index(self) -> Option<usize> {
        match self {
            Self::SourceSharePos(i) | Self::SourceShareVel(i) => Some(usize::from(i)),
            _ => None,
        }
    }

    /// Description with unit, for the colour bar and the CSV header comment.
    pub fn label(self) -> &'static str {
        match self {
            Self::SvmeRmsPos => "RMS position error from the SVME (u)",
            Self::NoiseRmsPos => "RMS position error from the noise (u)",
            Self::TotalRmsPos => "RMS total position error (u)",
            Self::SvmeRmsVel => "RMS velocity error from the SVME (u/s)",
            Self::NoiseRmsVel => "RMS velocity error from the noise (u/s)",
            Self::TotalRmsVel => "RMS total velocity error (u/s)",
            Self::AugmentedGainPos => "position RMS: plain Kalman ÷ bias-augmented (×)",
            Self::AugmentedGainVel => "velocity RMS: plain Kalman ÷ bias-augmented (×)",
            Self::MeanNees => "mean NEES (2 = honest covariance)",
            Self::SourceSharePos(_) => "share of the source in the position error variance (fraction)",
            Self::SourceShareVel(_) => "share of the source in the velocity error variance (fraction)",
        }
    }

    /// Unit of the value.
    pub fn unit(self) -> &'static str {
        match self {
            Self::SvmeRmsPos | Self::NoiseRmsPos | Self::TotalRmsPos => "u",
            Self::SvmeRmsVel | Self::NoiseRmsVel | Self::TotalRmsVel => "u/s",
            Self::AugmentedGainPos | Self::AugmentedGainVel => "×",
            Self::MeanNees | Self::SourceSharePos(_) | Self::SourceShareVel(_) => "",
        }
    }

    /// Does the metric compare two fixed filters (so the chosen estimator does not matter)?
    pub fn is_comparison(self) -> bool {
        matches!(self, Self::AugmentedGainPos | Self::AugmentedGainVel)
    }

    /// The metric for a valid scenario and estimator, at the last sample. `NaN` where it
    /// is undefined (a zero-error denominator, a singular reported covariance).
    pub fn evaluate(self, s: &Scenario, kind: EstimatorKind) -> f64 {
        let end = |k| exact_end_point(s, k);
        match self {
            Self::AugmentedGainPos | Self::AugmentedGainVel => {
                let (Some(plain), Some(aug)) = (end(EstimatorKind::Kalman), end(EstimatorKind::Augmented)) else {
                    return f64::NAN;
                };
                self.of_comparison(&plain, &aug)
            }
            Self::SourceSharePos(i) => super::budget::source_share(s, kind, usize::from(i), false),
            Self::SourceShareVel(i) => super::budget::source_share(s, kind, usize::from(i), true),
            _ => end(kind).map_or(f64::NAN, |p| self.of_point(&p)),
        }
    }

    /// A comparison metric from the plain Kalman filter's and the bias-augmented filter's
    /// end points (`NaN` for the other metrics, or a zero-error denominator).
    pub fn of_comparison(self, plain: &CurvePoint, aug: &CurvePoint) -> f64 {
        let pick = |p: &CurvePoint| {
            let t = p.total_psin();
            match self {
                Self::AugmentedGainPos => t.p11,
                _ => t.p22,
            }
        };
        let (num, den) = (pick(plain), pick(aug));
        if self.is_comparison() && den > 0.0 { (num / den).sqrt() } else { f64::NAN }
    }

    /// The metric of one estimator's end point (not for the comparison metrics).
    pub fn of_point(self, p: &CurvePoint) -> f64 {
        let total = p.total_psin();
        match self {
            Self::SvmeRmsPos => p.svme_psin.p11.sqrt(),
            Self::NoiseRmsPos => p.noise_psin.p11.sqrt(),
            Self::TotalRmsPos => total.p11.sqrt(),
            Self::SvmeRmsVel => p.svme_psin.p22.sqrt(),
            Self::NoiseRmsVel => p.noise_psin.p22.sqrt(),
            Self::TotalRmsVel => total.p22.sqrt(),
            Self::MeanNees => mean_nees(&p.reported_psin, &total),
            // These need more than one estimator, or the per-source parts.
            Self::AugmentedGainPos | Self::AugmentedGainVel | Self::SourceSharePos(_) | Self::SourceShareVel(_) => {
                f64::NAN
            }
        }
    }
}

/// `tr(P⁻¹ Σ)`: the expected NEES of errors with covariance `Σ` judged by `P`; `NaN`
/// when `P` is not positive definite.
pub fn mean_nees(p: &Sym2, sigma: &Sym2) -> f64 {
    // Scale-free: both matrices divided by P's largest variance (tiny σ would underflow det).
    let k = p.p11.max(p.p22);
    if !(k > 0.0 && k.is_finite()) {
        return f64::NAN;
    }
    let (p, sigma) = (&p.scaled(1.0 / k), &sigma.scaled(1.0 / k));
    let det = p.p11 * p.p22 - p.p12 * p.p12;
    if !(det > 0.0 && p.p11 > 0.0) {
        return f64::NAN;
    }
    (p.p22 * sigma.p11 - 2.0 * p.p12 * sigma.p12 + p.p11 * sigma.p22) / det
}

/// A full sweep description.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SweepSpec {
    /// The scenario every grid point starts from.
    pub base: Scenario,
    /// Horizontal axis.
    pub x: SweepAxis,
    /// Vertical axis.
    pub y: SweepAxis,
    /// What is computed.
    pub metric: Metric,
    /// The estimator the metric is of (ignored by the comparison metrics).
    pub estimator: EstimatorKind,
    /// Sweeping `Tn` also sets the tracking time to `Tn` (the paper's setting).
    pub t_max_follows_tn: bool,
}

impl SweepSpec {
    /// The README's performance case for `estimator` (`cargo bench --bench core -- sweep`,
    /// `svme-lab bench`): 100 × 100 at 10 Hz, Tn 10…600 s (log, tracking time = Tn) × σ_n
    /// 0.01…10 u (log), the end-of-tracking total RMS velocity error.
    pub fn readme_case(estimator: EstimatorKind) -> Self {
        Self {
            base: Scenario::default(),
            x: SweepAxis { param: SweepParam::Tn, lo: 10.0, hi: 600.0, scale: AxisScale::Log, n: 100 },
            y: SweepAxis { param: SweepParam::Noise, lo: 0.01, hi: 10.0, scale: AxisScale::Log, n: 100 },
            metric: Metric::TotalRmsVel,
            estimator,
            t_max_follows_tn: true,
        }
    }

    /// The scenario at axis values `(x, y)`.
    pub fn scenario_at(&self, x: f64, y: f64) -> Scenario {
        let mut s = self.base.clone();
        // A tracking-time axis wins over "t_max follows Tn", whatever the order.
        let follows = self.t_max_follows_tn && self.x.param != SweepParam::TMax && self.y.param != SweepParam::TMax;
        self.x.param.set(&mut s, x, follows);
        self.y.param.set(&mut s, y, follows);
        s
    }

    /// Checks the axes, then every grid point's scenario; the first bad one is named.
    pub fn validate(&self) -> Result<(), SweepError> {
        self.check_grid()?;
        if self.x.param == self.y.param {
            return Err(SweepError::Axis { axis: "y".to_owned(), problem: AxisProblem::SameParam(self.y.param) });
        }
        let (xs, ys) = (self.x.values(), self.y.values());
        for &y in &ys {
            for &x in &xs {
                self.scenario_at(x, y).validate().map_err(|error| SweepError::Cell { at: self.at(x, y), error })?;
            }
        }
        Ok(())
    }

    /// Checks both axes and the grid size (not the scenarios at the grid points).
    pub fn check_grid(&self) -> Result<(), SweepError> {
        for (name, axis) in [("x", &self.x), ("y", &self.y)] {
            axis.check().map_err(|problem| SweepError::Axis { axis: name.to_owned(), problem })?;
        }
        if self.x.n * self.y.n > MAX_CELLS {
            return Err(SweepError::Axis {
                axis: "x × y".to_owned(),
                problem: AxisProblem::TooManyCells { nx: self.x.n, ny: self.y.n, max: MAX_CELLS },
            });
        }
        Ok(())
    }

    fn at(&self, x: f64, y: f64) -> String {
        format!("{} = {}, {} = {}", self.x.param.name(), number_text(x), self.y.param.name(), number_text(y))
    }

    /// The metric at one grid point; `NaN` if its scenario is invalid.
    pub fn value_at(&self, x: f64, y: f64) -> f64 {
        let s = self.scenario_at(x, y);
        if s.validate().is_err() {
            return f64::NAN;
        }
        self.metric.evaluate(&s, self.estimator)
    }

    /// The axes along which [`SweepJob`] computes one thing per line: a scaled end point,
    /// the bias-augmented filter's geometry (only across two different parameters).
    fn reused_axes(&self) -> (Option<ScaledAxis>, Option<InfoAxis>) {
        if self.x.param == self.y.param {
            return (None, None);
        }
        let info = InfoAxis::of(self);
        (ScaledAxis::of(self).or_else(|| info.and_then(|a| a.kalman_axis(self))), info)
    }

    /// Work of the grid, in samples propagated (for progress and cost estimates). Where
    /// [`SweepJob`] reuses one computation per line across an axis (a scaled end point, the
    /// bias-augmented filter's geometry), the line's samples count once and each cell
    /// [`CELL_COST`]; every other cell counts its own samples, once per filter it computes.
    pub fn cost(&self) -> f64 {
        let (xs, ys) = (self.x.values(), self.y.values());
        let (scaled, info) = self.reused_axes();
        let filters = if self.metric.is_comparison() { 2 } else { 1 };
        let on_x = scaled.map(|a| a.on_x).or(info.map(|a| a.on_x));
        let mut cost = 0.0;
        for (iy, &y) in ys.iter().enumerate() {
            for (ix, &x) in xs.iter().enumerate() {
                let s = self.scenario_at(x, y);
                let samples = (s.t_max_s * s.rate_hz).clamp(0.0, crate::model::scenario::MAX_SAMPLES as f64);
                // The information form serves the lines where it applies; the others recurse per cell.
                let by_info = info.is_some() && information::applies(&s);
                let per_line = (usize::from(scaled.is_some()) + usize::from(by_info)).min(filters);
                let per_cell = (filters - per_line) as f64;
                // A line's reused computation, counted at its first cell.
                let first_of_line = match on_x {
                    Some(true) => ix == 0,
                    Some(false) => iy == 0,
                    None => false,
                };
                cost += samples * per_cell + CELL_COST;
                if first_of_line {
                    cost += samples * per_line as f64;
                }
            }
        }
        cost
    }
}

/// The samples that one [`SweepJob::step`] propagates in lanes, over all its cells, before
/// it stops: two lane groups of the README sweep's longest cells (6,001 samples; ~2 ms in
/// the browser's four lanes, about what four cells took one by one before the lanes, so
/// that a browser frame waits no longer). Where one group is longer, a step computes that
/// one group (its cells in little more than one cell's time computed alone).
const STEP_SAMPLES: usize = 2 * crate::estimate::lane::LANES * 6_001;

/// What a cell costs beyond its samples, in samples propagated: the metric of an end point
/// scaled from its line's (a few hundred nanoseconds).
pub const CELL_COST: f64 = 4.0;

/// A computed grid.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepResult {
    /// The sweep.
    pub spec: SweepSpec,
    /// Horizontal axis values.
    pub xs: Vec<f64>,
    /// Vertical axis values.
    pub ys: Vec<f64>,
    /// Metric values, row by row (`values[iy * xs.len() + ix]`); `NaN` where undefined.
    pub values: Vec<f64>,
}

impl SweepResult {
    /// The value at grid indices.
    pub fn get(&self, ix: usize, iy: usize) -> f64 {
        self.values.get(iy * self.xs.len() + ix).copied().unwrap_or(f64::NAN)
    }

    /// Smallest and largest finite values (`None` if there are none).
    pub fn finite_range(&self) -> Option<(f64, f64)> {
        let mut it = self.values.iter().copied().filter(|v| v.is_finite());
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), v| (lo.min(v), hi.max(v))))
    }
}

/// A sweep axis along which every cell follows from one computed end point by scaling:
/// the estimator's gains do not depend on the parameter and the error components are
/// exact powers of it. `σ_am`: the SVME part is `σ_am²` times its value at `σ_am = 1`
/// for every estimator that does not model the SVME. `σ_n`: the noise part is `σ_n²`
/// and the reported covariance `r = σ_n²` (1 at `σ_n = 0`) times their values at
/// `σ_n = 1`, when the gains do not depend on `r` (the fixed sample, and the recursive
/// filters without process noise or an SVME model).
#[derive(Clone, Copy, Debug, PartialEq)]
struct ScaledAxis {
    param: SweepParam,
    /// The scaled parameter is on x (the reference points are then one per row).
    on_x: bool,
    /// The estimator whose end points are scaled: the sweep's own, or the plain Kalman
    /// filter of a comparison metric (see [`InfoAxis`]).
    kind: EstimatorKind,
}

/// The value at which the reference points of a scaled axis are computed.
const REFERENCE: f64 = 1.0;

/// Does the metric of `kind` scale exactly along `param`, whatever the other axis (`other`)?
fn scales_exactly(param: SweepParam, other: SweepParam, metric: Metric, kind: EstimatorKind, base: &Scenario) -> bool {
    use EstimatorKind as K;
    if metric.is_comparison() || metric.source_index().is_some() {
        return false;
    }
    match param {
        // σ_am is the first source's: the SVME part scales with it only when it is the only source.
        SweepParam::SigmaAm if !base.extra_sources.is_empty() => false,
        SweepParam::SigmaAm => matches!(kind, K::FixedSample | K::Recursive | K::MemoryLimited | K::Kalman),
        SweepParam::Noise => match kind {
            K::FixedSample | K::Recursive | K::MemoryLimited => true,
            // Process noise makes the gains depend on q / r.
            K::Kalman => base.estimators.q == 0.0 && other != SweepParam::Q,
            K::Augmented | K::Consider => false,
        },
        _ => false,
    }
}

impl ScaledAxis {
    fn of(spec: &SweepSpec) -> Option<Self> {
        let (x, y) = (spec.x.param, spec.y.param);
        let ok = |p, o| scales_exactly(p, o, spec.metric, spec.estimator, &spec.base);
        // Prefer scaling y: the reference points are then the first row's, computed up front.
        let kind = spec.estimator;
        if ok(y, x) {
            Some(Self { param: y, on_x: false, kind })
        } else if ok(x, y) {
            Some(Self { param: x, on_x: true, kind })
        } else {
            None
        }
    }

    /// The end point at `value` of the parameter from the one at [`REFERENCE`].
    fn scale(self, p: &CurvePoint, value: f64) -> CurvePoint {
        match self.param {
            SweepParam::SigmaAm => {
                let var = value * value;
                CurvePoint { svme_psi0: p.svme_psi0.scaled(var), svme_psin: p.svme_psin.scaled(var), ..*p }
            }
            SweepParam::Noise => {
                let design_r = if value > 0.0 { value * value } else { 1.0 };
                CurvePoint {
                    noise_psin: p.noise_psin.scaled(value * value),
                    reported_psin: p.reported_psin.scaled(design_r),
                    ..*p
                }
            }
            _ => *p,
        }
    }
}

/// A sweep axis along which the bias-augmented filter's cells share their geometry (the
/// sample times and the shape: `σ_n` and `σ_am` change neither), so that each line
/// across it needs one pass over its samples and every cell a few operations
/// (`super::information`). Where the information form does not apply (process noise,
/// calibrations, a Gauss–Markov SVME) a cell is computed on its own. For the comparison
/// metrics (plain Kalman ÷ augmented) the plain Kalman filter's end point comes from a
/// [`ScaledAxis`] of the same parameter where it scales (`q = 0`), else per cell.
#[derive(Clone, Copy, Debug, PartialEq)]
struct InfoAxis {
    /// The free parameter is on x (the geometries are then one per row).
    on_x: bool,
    /// The metric compares the plain Kalman filter with the augmented one.
    compare: bool,
}

impl InfoAxis {
    fn of(spec: &SweepSpec) -> Option<Self> {
        let free = |p| matches!(p, SweepParam::Noise | SweepParam::SigmaAm);
        let metric = spec.metric;
        let compare = metric.is_comparison();
        if (spec.estimator != EstimatorKind::Augmented && !compare) || metric.source_index().is_some() {
            return None;
        }
        if free(spec.y.param) {
            Some(Self { on_x: false, compare })
        } else if free(spec.x.param) {
            Some(Self { on_x: true, compare })
        } else {
            None
        }
    }

    /// The plain Kalman filter's scaled axis for a comparison metric, where it scales.
    fn kalman_axis(self, spec: &SweepSpec) -> Option<ScaledAxis> {
        let (param, other) = if self.on_x { (spec.x.param, spec.y.param) } else { (spec.y.param, spec.x.param) };
        // Any metric of one estimator's end point: they all scale alike.
        let scales = scales_exactly(param, other, Metric::TotalRmsVel, EstimatorKind::Kalman, &spec.base);
        (self.compare && scales).then_some(ScaledAxis { param, on_x: self.on_x, kind: EstimatorKind::Kalman })
    }
}

/// A sweep in progress: computed cell by cell (x fastest), serially in small steps or in
/// parallel batches, so that the app can show progress, stay responsive and cancel.
///
/// Where an axis scales exactly (see `ScaledAxis`: a `σ_am` axis for the filters that
/// do not model the SVME, a `σ_n` axis for those whose gains do not depend on it) only
/// one end point per value of the *other* axis is computed; every cell is that point
/// scaled, within rounding (≤ 1e-13 relative) of computing the cell on its own.
#[derive(Clone, Debug)]
pub struct SweepJob {
    spec: SweepSpec,
    xs: Vec<f64>,
    ys: Vec<f64>,
    values: Vec<f64>,
    scaled: Option<ScaledAxis>,
    /// Reference end points by index along the other axis (`None` until computed; the
    /// inner `None` where the scenario gives no point).
    refs: Vec<Option<Option<CurvePoint>>>,
    info: Option<InfoAxis>,
    /// The augmented filter's geometries by index along the other axis (`None` until
    /// computed; the inner `None` where the information form does not apply).
    geometries: Vec<Option<Option<AugmentedGeometry>>>,
    /// Cells that [`SweepJob::step`] computed in lanes before their turn, by index: the
    /// later cells of a lane group (along y, at most `4·LANES − 1` lines of the grid).
    ahead: BTreeMap<usize, f64>,
}

impl SweepJob {
    /// A job for a sweep whose axes are valid; grid points with an invalid scenario give `NaN`.
    pub fn new(spec: SweepSpec) -> Result<Self, SweepError> {
        spec.check_grid()?;
        let (xs, ys) = (spec.x.values(), spec.y.values());
        let values = Vec::with_capacity(xs.len() * ys.len());
        let (scaled, info) = spec.reused_axes();
        // One reference (or geometry) per line across the reused axis: per row when it is x.
        let lines = |on_x: bool| if on_x { ys.len() } else { xs.len() };
        let refs = vec![None; scaled.map_or(0, |a| lines(a.on_x))];
        let geometries = vec![None; info.map_or(0, |a| lines(a.on_x))];
        Ok(Self { spec, xs, ys, values, scaled, refs, info, geometries, ahead: BTreeMap::new() })
    }

    /// Grid points in all.
    pub fn cells(&self) -> usize {
        self.xs.len() * self.ys.len()
    }

    /// Grid points computed so far.
    pub fn cells_done(&self) -> usize {
        self.values.len()
    }

    /// Is every grid point computed?
    pub fn is_done(&self) -> bool {
        self.cells_done() >= self.cells()
    }

    /// Index of cell `i`'s reference along the other axis, when the reused axis is x (`on_x`) or y.
    fn ref_index(&self, on_x: bool, i: usize) -> usize {
        let nx = self.xs.len();
        if on_x { i / nx } else { i % nx }
    }

    /// The augmented filter's geometry at index `j` of the other axis.
    fn geometry(&self, info: InfoAxis, j: usize) -> Option<AugmentedGeometry> {
        // The line's cells differ only in σ_n or σ_am, which the geometry does not depend
        // on: any valid one of them (the reference value first) gives it. With none valid
        // every cell of the line is NaN anyway.
        let free = if info.on_x { &self.xs } else { &self.ys };
        std::iter::once(REFERENCE).chain(free.iter().copied()).find_map(|v| {
            let (x, y) = if info.on_x { (v, self.ys[j]) } else { (self.xs[j], v) };
            let s = self.spec.scenario_at(x, y);
            s.validate().ok()?;
            Some(AugmentedGeometry::of(&s))
        })?
    }

    /// The reference end point at index `j` of the other axis.
    fn reference(&self, scaled: ScaledAxis, j: usize) -> Option<CurvePoint> {
        let (x, y) = if scaled.on_x { (REFERENCE, self.ys[j]) } else { (self.xs[j], REFERENCE) };
        // The cell's own scenario is validated; the reference differs from it only in the
        // scaled parameter, which the estimator's gains do not depend on.
        exact_end_point(&self.spec.scenario_at(x, y), scaled.kind)
    }

    fn cell(&self, i: usize) -> f64 {
        let nx = self.xs.len();
        let (x, y) = (self.xs[i % nx], self.ys[i / nx]);
        if let Some(info) = self.info {
            if let Some(Some(Some(g))) = self.geometries.get(self.ref_index(info.on_x, i)) {
                return self.info_cell(info, g, i, (x, y));
            }
            if info.compare {
                // The scaled axis is the plain Kalman filter's, not the metric's.
                return self.spec.value_at(x, y);
            }
        }
        let Some(scaled) = self.scaled else {
            return self.spec.value_at(x, y);
        };
        if self.spec.scenario_at(x, y).validate().is_err() {
            return f64::NAN;
        }
        let value = if scaled.on_x { x } else { y };
        match self.refs.get(self.ref_index(scaled.on_x, i)) {
            Some(Some(Some(p))) => self.spec.metric.of_point(&scaled.scale(p, value)),
            Some(Some(None)) => f64::NAN,
            // Not prepared (not reached: callers prepare first): compute the cell directly.
            _ => self.spec.value_at(x, y),
        }
    }

    /// Cell `i` at `(x, y)` from its line's augmented geometry `g` (and, comparing, the
    /// plain Kalman filter's end point, scaled from the line's reference where it scales).
    fn info_cell(&self, info: InfoAxis, g: &AugmentedGeometry, i: usize, (x, y): (f64, f64)) -> f64 {
        let s = self.spec.scenario_at(x, y);
        if s.validate().is_err() {
            return f64::NAN;
        }
        let aug = g.end_point(&s);
        if !info.compare {
            return self.spec.metric.of_point(&aug);
        }
        let scaled_plain = self.scaled.and_then(|a| match self.refs.get(self.ref_index(a.on_x, i)) {
            Some(Some(p)) => Some(p.map(|p| a.scale(&p, if a.on_x { x } else { y }))),
            _ => None,
        });
        let plain = scaled_plain.unwrap_or_else(|| exact_end_point(&s, EstimatorKind::Kalman));
        plain.map_or(f64::NAN, |p| self.spec.metric.of_comparison(&p, &aug))
    }

    /// Computes the reference points (or geometries) the cells in `range` need and does not have yet.
    fn prepare(&mut self, range: std::ops::Range<usize>, parallel: bool) {
        if let Some(info) = self.info {
            let missing =
                self.missing(info.on_x, range.clone(), |j| self.geometries.get(j).is_some_and(Option::is_none));
            let found = self.map_indices(&missing, parallel, |job, j| job.geometry(info, j));
            for (j, g) in missing.into_iter().zip(found) {
                if let Some(slot) = self.geometries.get_mut(j) {
                    *slot = Some(g);
                }
            }
        }
        if let Some(scaled) = self.scaled {
            let missing = self.missing(scaled.on_x, range, |j| self.refs.get(j).is_some_and(Option::is_none));
            let points = self.map_indices(&missing, parallel, |job, j| job.reference(scaled, j));
            for (j, p) in missing.into_iter().zip(points) {
                if let Some(slot) = self.refs.get_mut(j) {
                    *slot = Some(p);
                }
            }
        }
    }

    /// The indices along the other axis that the cells in `range` use and that `lacking` says are not computed yet.
    fn missing(&self, on_x: bool, range: std::ops::Range<usize>, lacking: impl Fn(usize) -> bool) -> Vec<usize> {
        let mut idx: Vec<usize> = range.map(|i| self.ref_index(on_x, i)).collect();
        idx.sort_unstable();
        idx.dedup();
        idx.retain(|&j| lacking(j));
        idx
    }

    fn map_indices<T: Send>(&self, idx: &[usize], parallel: bool, f: impl Fn(&Self, usize) -> T + Sync) -> Vec<T> {
        #[cfg(not(target_arch = "wasm32"))]
        if parallel {
            use rayon::prelude::*;
            return idx.par_iter().map(|&j| f(self, j)).collect();
        }
        let _ = parallel;
        idx.iter().map(|&j| f(self, j)).collect()
    }

    /// Computes up to `max_cells` more grid points on this thread (at least one).
    ///
    /// Along a σ axis that is computed in lanes (the SVME-modelling filters') a cell is
    /// computed with the next cells of its line (the same values as one by one), and those
    /// wait in `ahead` for their turn: the browser's sweep then costs what a run on one
    /// core does. A step stops before a lane group that would take it past
    /// [`STEP_SAMPLES`], so that a browser frame never waits for many groups at once.
    pub fn step(&mut self, max_cells: usize) {
        let end = (self.cells_done().saturating_add(max_cells)).min(self.cells());
        let lanes = self.lane_axis();
        let mut samples_left = STEP_SAMPLES;
        for i in self.cells_done()..end {
            if let Some(v) = self.ahead.remove(&i) {
                self.values.push(v);
                continue;
            }
            let Some(on_x) = lanes else {
                self.prepare(i..i + 1, false);
                let v = self.cell(i);
                self.values.push(v);
                continue;
            };
            let nx = self.xs.len();
            let samples = self.spec.scenario_at(self.xs[i % nx], self.ys[i / nx]).n_samples().max(1);
            let group_samples = samples.saturating_mul(crate::estimate::lane::LANES);
            if samples_left < STEP_SAMPLES && group_samples > samples_left {
                return;
            }
            // Up to four groups (which then share the SVME's samples, as a batch of
            // `run_all` does) while they stay within the step's samples; at least one.
            let groups = (samples_left / group_samples).clamp(1, 4);
            let group = self.lane_group(i, on_x, groups);
            samples_left = samples_left.saturating_sub(group.len().saturating_mul(samples));
            let values = self.line_values(&group);
            for (&j, v) in group.iter().zip(values) {
                if j == i {
                    self.values.push(v);
                } else {
                    self.ahead.insert(j, v);
                }
            }
        }
    }

    /// Cell `i` and the next cells of its line along the σ axis (`on_x`) not computed yet
    /// (a later line's cells of an earlier group are), `groups` lane groups of them at most.
    fn lane_group(&self, i: usize, on_x: bool, groups: usize) -> Vec<usize> {
        let nx = self.xs.len();
        let (stride, line_end) = if on_x { (1, (i / nx + 1) * nx) } else { (nx, self.cells()) };
        (i..line_end)
            .step_by(stride)
            .filter(|j| *j == i || !self.ahead.contains_key(j))
            .take(groups * crate::estimate::lane::LANES)
            .collect()
    }

    /// Computes every remaining grid point (in parallel on native when `parallel`),
    /// calling `progress(cells_done)` after each batch of rows; returns `false` if
    /// `progress` asked to stop.
    pub fn run_all(&mut self, parallel: bool, mut progress: impl FnMut(usize) -> bool) -> bool {
        // Cells stepped ahead are computed again with their batch: the same values.
        self.ahead.clear();
        let rows_per_batch = if parallel { 4 * threads() } else { 1 };
        // Along a y axis of lanes a batch spans several groups of rows (which share the
        // SVME's samples).
        let rows_per_batch = if self.lane_axis() == Some(false) {
            rows_per_batch.max(4 * crate::estimate::lane::LANES)
        } else {
            rows_per_batch
        };
        while !self.is_done() {
            let first = self.cells_done();
            let last = (first + rows_per_batch * self.xs.len()).min(self.cells());
            self.prepare(first..last, parallel);
            let batch = self.cells_in(first..last, parallel);
            self.values.extend(batch);
            if !progress(self.cells_done()) {
                return false;
            }
        }
        true
    }

    fn cells_in(&self, range: std::ops::Range<usize>, parallel: bool) -> Vec<f64> {
        if let Some(on_x) = self.lane_axis() {
            return self.cells_in_lanes(range, on_x, parallel);
        }
        #[cfg(not(target_arch = "wasm32"))]
        if parallel {
            use rayon::prelude::*;
            // Cells, not rows, are the parallel unit: a row's cost varies along x (Tn, rate).
            return range.into_par_iter().with_min_len(2).map(|i| self.cell(i)).collect();
        }
        let _ = parallel;
        range.map(|i| self.cell(i)).collect()
    }

    /// The `σ_n`, `σ_am` or `q` axis (`Some(true)` for x) along which cells are computed
    /// several at a time ([`exact_end_points`]): only for the filters it takes (the
    /// SVME-modelling ones), where each cell is its own end point (no reuse applies) and
    /// the metric is of that point alone.
    fn lane_axis(&self) -> Option<bool> {
        let metric = self.spec.metric;
        let of_point = !metric.is_comparison() && metric.source_index().is_none();
        let in_lanes = matches!(self.spec.estimator, EstimatorKind::Augmented | EstimatorKind::Consider);
        if self.scaled.is_some() || self.info.is_some() || !of_point || !in_lanes {
            return None;
        }
        let sigma = |p: SweepParam| matches!(p, SweepParam::Noise | SweepParam::SigmaAm | SweepParam::Q);
        if sigma(self.spec.x.param) {
            Some(true)
        } else if sigma(self.spec.y.param) {
            Some(false)
        } else {
            None
        }
    }

    /// [`SweepJob::cells_in`] by lines along the σ axis (`on_x`): the cells of each line
    /// in `range` computed together, the same values as one by one.
    fn cells_in_lanes(&self, range: std::ops::Range<usize>, on_x: bool, parallel: bool) -> Vec<f64> {
        let nx = self.xs.len();
        let first = range.start;
        // Each line's cells in the range, in order along the σ axis.
        let mut lines: Vec<Vec<usize>> = Vec::new();
        if on_x {
            for row in (first / nx)..range.end.div_ceil(nx) {
                lines.push((row * nx..(row + 1) * nx).filter(|i| range.contains(i)).collect());
            }
        } else {
            lines = (0..nx).map(|ix| range.clone().filter(|i| i % nx == ix).collect()).collect();
        }
        let line_ids: Vec<usize> = (0..lines.len()).collect();
        let per_line = self.map_indices(&line_ids, parallel, |job, k| job.line_values(&lines[k]));
        let mut out = vec![f64::NAN; range.len()];
        for (idx, values) in lines.iter().zip(per_line) {
            for (&i, v) in idx.iter().zip(values) {
                out[i - first] = v;
            }
        }
        out
    }

    /// The values of the cells `idx` (in order along a σ axis), their end points computed
    /// together ([`exact_end_points`]): the same values as [`SweepJob::cell`] one by one.
    fn line_values(&self, idx: &[usize]) -> Vec<f64> {
        let nx = self.xs.len();
        let scenarios: Vec<Scenario> =
            idx.iter().map(|&i| self.spec.scenario_at(self.xs[i % nx], self.ys[i / nx])).collect();
        let valid: Vec<bool> = scenarios.iter().map(|s| s.validate().is_ok()).collect();
        let ok: Vec<Scenario> = scenarios.into_iter().zip(&valid).filter(|(_, v)| **v).map(|(s, _)| s).collect();
        let mut points = exact_end_points(&ok, self.spec.estimator).into_iter();
        valid
            .iter()
            .map(|&v| match v {
                true => points.next().flatten().map_or(f64::NAN, |p| self.spec.metric.of_point(&p)),
                false => f64::NAN,
            })
            .collect()
    }

    /// The grid (points not yet computed are `NaN`).
    pub fn result(&self) -> SweepResult {
        let mut values = self.values.clone();
        values.resize(self.cells(), f64::NAN);
        SweepResult { spec: self.spec.clone(), xs: self.xs.clone(), ys: self.ys.clone(), values }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn threads() -> usize {
    rayon::current_num_threads()
}

#[cfg(target_arch = "wasm32")]
fn threads() -> usize {
    1
}

/// Runs a whole sweep (in parallel on native).
pub fn sweep(spec: SweepSpec) -> Result<SweepResult, SweepError> {
    let mut job = SweepJob::new(spec)?;
    job.run_all(true, |_| true);
    Ok(job.result())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A step in lanes takes four lane groups of short cells and one group of long ones,
    /// consecutive along the σ axis, whichever axis that is, and stops before the next.
    #[test]
    fn a_step_takes_fewer_lane_groups_of_longer_cells() {
        use crate::estimate::lane::LANES;
        // More σ cells than four groups take.
        let n = 4 * LANES + 4;
        let noise = SweepAxis { param: SweepParam::Noise, lo: 0.1, hi: 1.0, scale: AxisScale::Linear, n };
        let tn = SweepAxis { param: SweepParam::Tn, lo: 10.0, hi: 60.0, scale: AxisScale::Linear, n: 3 };
        // 601 samples a cell: STEP_SAMPLES holds 19 groups of them; 60,001: not one.
        for (rate_hz, want) in [(10.0, 4 * LANES), (1000.0, LANES)] {
            let base = Scenario { rate_hz, tn_s: 60.0, t_max_s: 60.0, ..Scenario::default() };
            for (x, y) in [(noise, tn), (tn, noise)] {
                let spec = SweepSpec {
                    base: base.clone(),
                    x,
                    y,
                    metric: Metric::TotalRmsVel,
                    estimator: EstimatorKind::Consider,
                    t_max_follows_tn: false,
                };
                let mut job = SweepJob::new(spec.clone()).expect("valid");
                let on_x = job.lane_axis().expect("a σ axis in lanes");
                assert_eq!(on_x, x.param == SweepParam::Noise);
                job.step(1);
                // The first cell's group: itself, and the rest waiting for their turn.
                let stride = if on_x { 1 } else { job.xs.len() };
                let mut computed: Vec<usize> = job.ahead.keys().copied().collect();
                computed.extend(0..job.cells_done());
                computed.sort_unstable();
                assert_eq!(computed, (0..want).map(|k| k * stride).collect::<Vec<_>>(), "{rate_hz} Hz, σ on x: {on_x}");
                // A step of four cells: along x one group holds them; along y each starts
                // its own group, and at 1 kHz the step stops before the second.
                let mut job = SweepJob::new(spec).expect("valid");
                job.step(4);
                let long_along_y = rate_hz > 100.0 && !on_x;
                assert_eq!(job.cells_done(), if long_along_y { 1 } else { 4 }, "{rate_hz} Hz, σ on x: {on_x}");
            }
        }
    }
}
