//! The parameters of one simulated tracking experiment, and their validation.
//!
//! Units: time in seconds, rate in hertz, the coordinate `U` in an arbitrary unit `u`
//! (metres for range, milliradians for an angle…), its rate in `u/s`.

use serde::{Deserialize, Serialize};

use super::ranges;
use super::source::{self, DEFAULT_SOURCE_NAME, MAX_SOURCES, Source, SourceModel};
use super::svme::SvmeModel;

/// Largest number of samples a single track may have (keeps exact curves and a
/// Monte Carlo run within memory and within seconds).
pub const MAX_SAMPLES: usize = 2_000_000;

/// Largest ratio `σ_am / σ_n` (with `σ_n` taken as 1 when it is 0). The filters'
/// square-root (`U·D·Uᵀ`) covariances keep their small entries up to here (measured against
/// 90-digit references: the curves within 1e-5 up to 1e12, where the plain form is off by
/// 1e8); past it `σ_am²/σ_n²` exceeds 1e24 and `D` spans more than double precision.
/// Points that rounding decides are flagged by `analysis::conditioning`.
pub const MAX_SVME_TO_NOISE: f64 = 1e12;

/// Smallest non-zero `σ_am`, `σ_n` or calibration σ: its square, 1e-200, and the
/// variances derived from it stay far above double precision's underflow (1e-308).
pub const MIN_SIGMA: f64 = 1e-100;

/// Largest Monte Carlo workload, in run × sample steps (a few seconds on one core).
pub const MAX_RUN_SAMPLES: f64 = 2.0e10;

/// Estimator settings shared by the whole scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EstimatorSettings {
    /// Memory limit of the memory-limited recursive filter: after this many samples its
    /// gains stay fixed at the values they had at the `n_max`-th sample.
    pub n_max: usize,
    /// White-acceleration spectral density of the Kalman filter with process noise, `u²/s³`.
    pub q: f64,
    /// Calibration measurements of the SVME itself, fed to the bias-augmented filter.
    pub calibration: Option<Calibration>,
}

impl Default for EstimatorSettings {
    fn default() -> Self {
        Self { n_max: 100, q: 0.0, calibration: None }
    }
}

/// A reference target of known position measured at its own rate: each calibration
/// measurement sees the SVME plus its own white noise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Calibration {
    /// Calibration measurement rate, Hz.
    pub rate_hz: f64,
    /// RMS white noise of a calibration measurement, `u` (must be > 0).
    pub sigma: f64,
}

impl Default for Calibration {
    fn default() -> Self {
        Self { rate_hz: 0.1, sigma: 0.2 }
    }
}

/// One tracking experiment: a straight trajectory, its error sources and noise, the
/// estimators' settings.
///
/// The fields `svme`, `tn_s` and `sigma_am` (with `source_name`, `random_phase` and
/// `modelled`) are the first error source; `extra_sources` the others (see
/// [`super::source`] and [`Scenario::sources`]).
///
/// In JSON a scenario is the flat object it always was; one with more than one source,
/// or whose only source has a name, a random phase or `modelled: false`, also carries
/// `sources: [{name, model, tn_s, sigma_am, modelled}, …]`, which when present defines
/// every source (its first entry replacing `svme`, `tn_s` and `sigma_am`, which are
/// written too, mirroring it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ScenarioFile", into = "ScenarioFile")]
pub struct Scenario {
    /// SVME correlation interval `Tn`, s (the paper sets it equal to the tracking interval).
    pub tn_s: f64,
    /// RMS of the SVME amplitude `σ_am`, `u` (RMS of the process for Gauss–Markov).
    pub sigma_am: f64,
    /// Measurement (revisit) rate, Hz; samples at `t_i = i / rate_hz`.
    pub rate_hz: f64,
    /// RMS of the white measurement noise `σ_n`, `u`.
    pub sigma_n: f64,
    /// Tracking time: the last sample is at or before `t_max_s`, s.
    pub t_max_s: f64,
    /// True coordinate at `t = 0`, `u`.
    pub u0: f64,
    /// True rate of the coordinate, `u/s`.
    pub u_dot: f64,
    /// The SVME model.
    pub svme: SvmeModel,
    /// Estimator settings.
    pub estimators: EstimatorSettings,
    /// Seed of the Monte Carlo random stream.
    pub seed: u64,
    /// Name of the first source.
    pub source_name: String,
    /// The first source's sine has a random phase ([`SourceModel::SinePhase`]; only with
    /// `svme = Sine`, ignored otherwise).
    pub random_phase: bool,
    /// The bias-augmented filter models the first source (the consider filter considers it).
    pub modelled: bool,
    /// The error sources after the first (empty: the one-source scenario).
    pub extra_sources: Vec<Source>,
}

/// A scenario as saved: the flat legacy fields, and `sources` when one source does not say it all.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct ScenarioFile {
    tn_s: f64,
    sigma_am: f64,
    rate_hz: f64,
    sigma_n: f64,
    t_max_s: f64,
    u0: f64,
    u_dot: f64,
    svme: SvmeModel,
    estimators: EstimatorSettings,
    seed: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    sources: Option<Vec<Source>>,
}

impl Default for ScenarioFile {
    fn default() -> Self {
        Scenario::default().into()
    }
}

impl TryFrom<ScenarioFile> for Scenario {
    type Error = String;

    fn try_from(f: ScenarioFile) -> Result<Self, String> {
        let mut s = Self {
            tn_s: f.tn_s,
            sigma_am: f.sigma_am,
            rate_hz: f.rate_hz,
            sigma_n: f.sigma_n,
            t_max_s: f.t_max_s,
            u0: f.u0,
            u_dot: f.u_dot,
            svme: f.svme,
            estimators: f.estimators,
            seed: f.seed,
            ..Self::default()
        };
        if let Some(list) = f.sources {
            if list.is_empty() {
                return Err("sources: must list at least one error source".to_owned());
            }
            s.set_sources(list);
        }
        Ok(s)
    }
}

impl From<Scenario> for ScenarioFile {
    fn from(s: Scenario) -> Self {
        let sources = (!s.is_plain_single()).then(|| s.sources());
        Self {
            tn_s: s.tn_s,
            sigma_am: s.sigma_am,
            rate_hz: s.rate_hz,
            sigma_n: s.sigma_n,
            t_max_s: s.t_max_s,
            u0: s.u0,
            u_dot: s.u_dot,
            svme: s.svme,
            estimators: s.estimators,
            seed: s.seed,
            sources,
        }
    }
}

impl Default for Scenario {
    /// The paper's setting: sinusoidal SVME, `Tn` = 60 s tracked over one `Tn`, 10 Hz, no white noise.
    fn default() -> Self {
        Self {
            tn_s: 60.0,
            sigma_am: 1.0,
            rate_hz: 10.0,
            sigma_n: 0.0,
            t_max_s: 60.0,
            u0: 10_000.0,
            u_dot: -150.0,
            svme: SvmeModel::Sine,
            estimators: EstimatorSettings::default(),
            seed: 1,
            source_name: DEFAULT_SOURCE_NAME.to_owned(),
            random_phase: false,
            modelled: true,
            extra_sources: Vec::new(),
        }
    }
}

/// A scenario parameter out of its valid range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field} = {value}: {range}")]
pub struct ScenarioError {
    /// The parameter's name as in a saved scenario (`tn_s`, `rate_hz`, …).
    pub field: &'static str,
    /// The offending value, as text.
    pub value: String,
    /// The valid range, in words with units.
    pub range: &'static str,
}

/// A number for a message, exactly as parsed but never long: Rust's shortest round-trip
/// form when that is short (`0.3`, `1000000`), its exponent form otherwise (`1e-300`,
/// `1.5e300`, not 300 digits).
pub fn number_text(value: f64) -> String {
    let plain = format!("{value}");
    if plain.len() <= 18 { plain } else { format!("{value:e}") }
}

/// Which size limits [`Scenario::validate_with`] applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SizeCheck {
    /// Everything, with the memory caps of a track held in memory ([`MAX_SAMPLES`]): the
    /// app, the Monte Carlo, the sweep, the plan.
    Stored,
    /// Exact curves streamed one sample at a time: at least two samples, no cap.
    Streamed,
    /// The closed forms: no sample-count condition at all (they need no sample rate).
    ClosedForm,
}

/// A field name made at run time (a source's, `sources[2] "thermal drift".tn_s`) as the
/// `&'static str` of a [`ScenarioError`]: each distinct name is stored once, at most
/// [`MAX_FIELD_NAMES`] of them; past that the message names the source by index only.
fn field_name(text: String, fallback: &'static str) -> &'static str {
    use std::collections::HashSet;
    use std::sync::Mutex;
    static NAMES: Mutex<Option<HashSet<&'static str>>> = Mutex::new(None);
    let Ok(mut guard) = NAMES.lock() else { return fallback };
    let set = guard.get_or_insert_with(HashSet::new);
    if let Some(&known) = set.get(text.as_str()) {
        return known;
    }
    if set.len() >= MAX_FIELD_NAMES {
        return fallback;
    }
    let leaked: &'static str = Box::leak(text.into_boxed_str());
    set.insert(leaked);
    leaked
}

/// Most distinct run-time field names kept for messages (see `field_name`).
pub const MAX_FIELD_NAMES: usize = 4096;

/// The field name of source `index`'s `field` (`tn_s`, `sigma_am`, `name`) in messages:
/// `sources[2] "thermal drift".tn_s`.
pub fn source_field(index: usize, name: &str, field: &str) -> &'static str {
    let fallback = match field {
        "tn_s" => "sources[].tn_s",
        "sigma_am" => "sources[].sigma_am",
        "name" => "sources[].name",
        _ => "sources[]",
    };
    let quoted = ranges::quote(name);
    field_name(format!("sources[{index}] \"{quoted}\".{field}"), fallback)
}

impl Scenario {
    /// Every error source, the first from the scenario's own fields.
    pub fn sources(&self) -> Vec<Source> {
        let mut out = Vec::with_capacity(1 + self.extra_sources.len());
        out.push(self.first_source());
        out.extend(self.extra_sources.iter().cloned());
        out
    }

    /// The first source, from `svme`, `tn_s`, `sigma_am`, `source_name`, `random_phase`, `modelled`.
    pub fn first_source(&self) -> Source {
        Source {
            name: self.source_name.clone(),
            model: self.first_model(),
            tn_s: self.tn_s,
            sigma_am: self.sigma_am,
            modelled: self.modelled,
        }
    }

    /// The first source's model.
    pub fn first_model(&self) -> SourceModel {
        if self.random_phase && self.svme == SvmeModel::Sine {
            SourceModel::SinePhase
        } else {
            SourceModel::from_svme(self.svme)
        }
    }

    /// Number of error sources.
    pub fn n_sources(&self) -> usize {
        1 + self.extra_sources.len()
    }

    /// Replaces every source: the first goes to the scenario's own fields, the rest to
    /// `extra_sources`. An empty list leaves the scenario as it is.
    pub fn set_sources(&mut self, sources: Vec<Source>) {
        let mut it = sources.into_iter();
        let Some(first) = it.next() else { return };
        let (svme, random_phase) = first.model.to_svme();
        self.svme = svme;
        self.random_phase = random_phase;
        self.tn_s = first.tn_s;
        self.sigma_am = first.sigma_am;
        self.source_name = first.name;
        self.modelled = first.modelled;
        self.extra_sources = it.collect();
    }

    /// The scenario with source `index` removed (its `σ_am` set to 0 when it is the only one).
    pub fn without_source(&self, index: usize) -> Self {
        let mut list = self.sources();
        let mut s = self.clone();
        if list.len() <= 1 {
            s.sigma_am = 0.0;
        } else if index < list.len() {
            list.remove(index);
            s.set_sources(list);
        }
        s
    }

    /// One source, with its defaults otherwise: saved in the flat form of before the lists.
    pub fn is_plain_single(&self) -> bool {
        self.is_single_source() && self.source_name == DEFAULT_SOURCE_NAME
    }

    /// One source whose model is one of [`SvmeModel`]'s, modelled by the augmented filter:
    /// the scenario of before there were lists, computed by exactly the same code (the
    /// name does not matter to the numbers).
    pub fn is_single_source(&self) -> bool {
        self.extra_sources.is_empty() && self.modelled && self.first_model() != SourceModel::SinePhase
    }

    /// Largest `σ_am` of any source, u.
    pub fn max_sigma_am(&self) -> f64 {
        self.extra_sources.iter().map(|s| s.sigma_am).fold(self.sigma_am, f64::max)
    }

    /// Checks the sources after the first one (and the names of all): every `Tn` and
    /// `σ_am` through the range table, an error naming the source.
    fn validate_sources(&self) -> Result<(), ScenarioError> {
        if self.is_plain_single() {
            return Ok(());
        }
        if self.n_sources() > MAX_SOURCES {
            return Err(ScenarioError {
                field: "sources",
                value: format!("{} sources", self.n_sources()),
                range: "at most 16 error sources",
            });
        }
        let list = self.sources();
        let noise_floor = if self.sigma_n > 0.0 { self.sigma_n } else { 1.0 };
        for (i, src) in list.iter().enumerate() {
            if let Some(problem) = source::name_problem(&src.name) {
                return Err(ScenarioError {
                    field: source_field(i, &src.name, "name"),
                    value: ranges::quote(&src.name),
                    range: problem,
                });
            }
            if list[..i].iter().any(|o| o.name == src.name) {
                return Err(ScenarioError {
                    field: source_field(i, &src.name, "name"),
                    value: ranges::quote(&src.name),
                    range: "each source needs its own name",
                });
            }
            if i == 0 {
                continue; // the scenario's own fields, checked as `tn_s`, `sigma_am`
            }
            for (range, value) in [(&ranges::TN_S, src.tn_s), (&ranges::SIGMA_AM, src.sigma_am)] {
                if !range.contains(value) {
                    return Err(ScenarioError { field: source_field(i, &src.name, range.field), ..range.error(value) });
                }
            }
            if src.sigma_am > MAX_SVME_TO_NOISE * noise_floor {
                return Err(ScenarioError {
                    field: source_field(i, &src.name, "sigma_am"),
                    value: number_text(src.sigma_am),
                    range: "must be ≤ 1e12 × sigma_n (≤ 1e12 when sigma_n = 0): beyond that the filters' square-root covariances exceed double precision",
                });
            }
        }
        Ok(())
    }

    /// Checks every parameter; the first bad one is reported with its valid range.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        self.validate_with(SizeCheck::Stored)
    }

    /// [`Scenario::validate`] with the size limits of one use.
    pub fn validate_with(&self, size: SizeCheck) -> Result<(), ScenarioError> {
        ranges::TN_S.check(self.tn_s)?;
        ranges::SIGMA_AM.check(self.sigma_am)?;
        ranges::RATE_HZ.check(self.rate_hz)?;
        ranges::SIGMA_N.check(self.sigma_n)?;
        ranges::T_MAX_S.check(self.t_max_s)?;
        ranges::U0.check(self.u0)?;
        ranges::U_DOT.check(self.u_dot)?;
        let samples = self.t_max_s * self.rate_hz;
        if size != SizeCheck::ClosedForm && samples < 1.0 - 1e-9 {
            return Err(ScenarioError {
                field: "t_max_s",
                value: number_text(self.t_max_s),
                range: "must span at least two samples (t_max_s ≥ 1 / rate_hz)",
            });
        }
        if size == SizeCheck::Stored && samples + 1.0 > MAX_SAMPLES as f64 {
            return Err(ScenarioError {
                field: "t_max_s",
                value: number_text(self.t_max_s),
                range: "t_max_s × rate_hz must be below 2,000,000 samples",
            });
        }
        // The SVME-aware filters carry σ_am² and σ_n² in one covariance; their square-root
        // form keeps the small entries up to a ratio of 1e12 (see MAX_SVME_TO_NOISE).
        let noise_floor = if self.sigma_n > 0.0 { self.sigma_n } else { 1.0 };
        if self.sigma_am > MAX_SVME_TO_NOISE * noise_floor {
            return Err(ScenarioError {
                field: "sigma_am",
                value: number_text(self.sigma_am),
                range: "must be ≤ 1e12 × sigma_n (≤ 1e12 when sigma_n = 0): beyond that the filters' square-root covariances exceed double precision",
            });
        }
        self.validate_sources()?;
        let e = &self.estimators;
        ranges::N_MAX.check(e.n_max as f64)?;
        // The filters work with q/σ_n² and σ_cal/σ_n (see `estimate::filter::DesignSteps`).
        let sd = if self.sigma_n > 0.0 { self.sigma_n } else { 1.0 };
        ranges::Q.check(e.q)?;
        if e.q / sd / sd > 1e100 {
            return Err(ranges::Q.error(e.q));
        }
        if let Some(cal) = &e.calibration {
            ranges::CAL_RATE_HZ.check(cal.rate_hz)?;
            ranges::CAL_SIGMA.check(cal.sigma)?;
            if cal.sigma * MAX_SVME_TO_NOISE < self.max_sigma_am() || cal.sigma / sd > 1e100 {
                return Err(ranges::CAL_SIGMA.error(cal.sigma));
            }
            if size == SizeCheck::Stored && cal.rate_hz * self.t_max_s > MAX_SAMPLES as f64 {
                return Err(ScenarioError {
                    field: "calibration.rate_hz",
                    value: number_text(cal.rate_hz),
                    range: "calibration.rate_hz × t_max_s must be below 2,000,000 measurements",
                });
            }
        }
        Ok(())
    }

    /// Number of samples `n` with `t_i = i / rate_hz ≤ t_max_s`, `i = 0 … n − 1`.
    pub fn n_samples(&self) -> usize {
        // The small tolerance keeps `t_max = k / rate` from losing its last sample to rounding.
        (self.t_max_s * self.rate_hz * (1.0 + 1e-12) + 1e-9).floor() as usize + 1
    }

    /// Sample interval, s.
    pub fn dt_s(&self) -> f64 {
        1.0 / self.rate_hz
    }

    /// Time of sample `i`, s.
    pub fn t_s(&self, i: usize) -> f64 {
        i as f64 / self.rate_hz
    }

    /// Design variance of a measurement for the filters: `σ_n²`, or 1 when `σ_n = 0`
    /// (the gains of a filter with process noise are undefined for noise-free data).
    pub fn design_r(&self) -> f64 {
        if self.sigma_n > 0.0 { self.sigma_n * self.sigma_n } else { 1.0 }
    }

    /// Number of [`Scenario::calibration_times`], without collecting them.
    pub fn calibration_count(&self) -> usize {
        self.calibration_iter().count()
    }

    fn calibration_iter(&self) -> impl Iterator<Item = f64> {
        let (t_start, t_end) = (self.t_s(1), self.t_s(self.n_samples().saturating_sub(1)));
        let (rate_hz, count) = self
            .estimators
            .calibration
            .map_or((1.0, 0), |cal| (cal.rate_hz, (t_end * cal.rate_hz + 1e-9).floor() as usize));
        (1..=count).map(move |j| j as f64 / rate_hz).filter(move |&t| t > t_start && t <= t_end)
    }

    /// Calibration measurement times, s: `j / rate` for `j ≥ 1`, after the second
    /// main sample (the filters start from the first two samples) and up to `t_max_s`.
    pub fn calibration_times(&self) -> Vec<f64> {
        self.calibration_iter().collect()
    }
}

/// Why a saved scenario could not be loaded.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// The text is not a scenario: malformed JSON, an unknown field or a wrong type.
    #[error("{field}: {message}")]
    Format {
        /// Path of the offending field (`estimators.q`), or `(file)` for the file as a whole.
        field: String,
        /// What was wrong.
        message: String,
    },
    /// A field is out of its valid range.
    #[error(transparent)]
    Range(#[from] ScenarioError),
}

impl Scenario {
    /// Parses and validates a scenario saved as JSON. Missing fields take their defaults.
    pub fn from_json(text: &str) -> Result<Self, LoadError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let s: Self = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let field = if path == "." || path == "?" || path.is_empty() { "(file)".to_owned() } else { path };
            LoadError::Format { field, message: e.inner().to_string() }
        })?;
        s.validate()?;
        Ok(s)
    }

    /// The scenario as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
