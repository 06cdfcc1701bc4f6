//! The conditioning monitor: how much an estimator's exact curves depend on rounding and
//! on tiny changes of the inputs (`docs/conditioning.md` derives it).
//!
//! Every recursive filter's gains depend on the scenario only through the ratios of
//! `σ_am²`, `q` and `σ_cal²` to its design variance `r` (`σ_n²`). The monitor designs the
//! same filter a second time at `r·(1 + δ)` ([`PERTURBATION`]) and propagates its curves
//! beside the first, with every input of the propagation (the true noise variance, the
//! SVME response at the start) also times `1 + δ`, so that rounding amplified in either
//! the design or the propagation shows; the sensitivity of a point is the largest change of its total error
//! covariance (and of the SVME response, and of the filter's reported covariance), each
//! relative to the scale of that covariance, divided by `δ`. A well-conditioned filter
//! has a sensitivity of order 1 (its gains depend smoothly on the ratio); a recursion that
//! amplifies perturbations (the consider filter when `σ_am ≫ σ_n`) has one of 1e6 and
//! more, and then its curve is decided by rounding. The fixed sample's weights do not
//! depend on any ratio: its sensitivity is 0.

use super::exact::{CurvePoint, CurveStream};
use crate::estimate::EstimatorKind;
use crate::estimate::filter::Sym2;
use crate::model::{SampleShapes, Scenario};

/// Relative change `δ` of the design variance in the monitor's second computation. It is
/// the issue's own test size: a curve is reliable when a relative input change of 1e-11
/// moves it by at most ~1e-9. Rounding noise `ε` of either computation shows as a
/// sensitivity `ε/δ`, so a curve that rounding moves by more than `5·δ = 5e-11` is
/// flagged too; a well-conditioned curve's rounding (~1e-14) shows as ~1e-3.
pub const PERTURBATION: f64 = 1e-11;

/// Largest sensitivity of a point still marked reliable. A relative input change `ε`
/// (`σ_n → σ_n·(1 + ε)`, which moves `r` by `2ε`) then changes the point by at most
/// about `2·(SENSITIVITY_LIMIT + 1)·ε` (below 1e-9 for `ε = 1e-11`); the legitimate
/// dependence of a well-conditioned curve on `r` is of order 1 (measured: ≤ 2).
pub const SENSITIVITY_LIMIT: f64 = 5.0;

/// True when a point with this sensitivity is reliable.
pub fn is_reliable(sensitivity: f64) -> bool {
    sensitivity <= SENSITIVITY_LIMIT
}

/// Number of relative changes a point's sensitivity takes the largest of: three entries
/// of each of four covariances and the two entries of the signed response, padded to
/// whole SIMD pairs.
const TERMS: usize = 16;

/// The largest of the relative changes `|numᵢ| / denᵢ` whose scale `denᵢ` is positive and
/// finite (a NaN ratio counts as infinite), 0 when there is none. Branch-free and reduced
/// as a tree (`maxpd`), for a short dependency chain: the term-by-term maximum was a chain
/// of 14. (LLVM keeps the divisions scalar here.) The terms are
/// non-negative and never NaN, so their maximum does not depend on the order it is taken
/// in: the same result as term by term.
fn largest_change(num: &[f64; TERMS], den: &[f64; TERMS]) -> f64 {
    let mut w: [f64; TERMS] = std::array::from_fn(|i| {
        let r = num[i].abs() / den[i];
        let counts = den[i] > 0.0 && den[i].is_finite();
        if !counts {
            0.0
        } else if r.is_nan() {
            f64::INFINITY
        } else {
            r
        }
    });
    let mut len = TERMS;
    while len > 1 {
        len /= 2;
        for i in 0..len {
            w[i] = if w[i + len] > w[i] { w[i + len] } else { w[i] };
        }
    }
    w[0]
}

fn diag(p: &Sym2) -> [f64; 2] {
    [p.p11, p.p22]
}

/// The monitor's state along one curve: the envelope of the SVME part, the largest value
/// over the past discounted by `(t'/t)⁴`. The SVME part of a shape model is a rank-one
/// `σ_am²·e·eᵀ` whose entries cross zero, where a change relative to the entry itself means
/// nothing; the envelope bridges those crossings and follows the curve down (the discount
/// is faster than any error variance here decays: position ∝ 1/t, velocity ∝ 1/t³). The
/// noise part, the total (with noise) and the reported covariance are positive definite
/// and are measured against their own diagonal.
#[derive(Clone, Copy, Debug, Default)]
pub struct Monitor {
    t_prev_s: f64,
    svme: [f64; 2],
    /// The largest sensitivity returned so far along the curve.
    worst: f64,
}

/// A screening bound and the counting scales it is compared with must lie in
/// `[SCREEN_LO, SCREEN_HI]` ([`Monitor::all_within`]): then every product of the
/// comparison is a normal number (no overflow, no underflow), within a few ulps of its
/// true value.
const SCREEN_LO: f64 = 1e-60;
const SCREEN_HI: f64 = 1e60;

/// One point's relative changes before their divisions: the changes `num` and the eight
/// scales (the two diagonal entries of each of the four covariances' scales).
/// `num[3c]`, `num[3c + 1]` are measured against `scales[2c]`, `scales[2c + 1]`, and
/// `num[3c + 2]` against `√scales[2c]·√scales[2c + 1]`; `num[12]`, `num[13]` (the signed
/// response, when `response`) against `√scales[2]`, `√scales[3]`, the SVME envelope's
/// square roots.
struct Terms {
    num: [f64; TERMS],
    scales: [f64; 8],
    response: bool,
}

impl Terms {
    /// The sensitivity: the largest relative change, divided by the perturbation.
    fn exact(&self) -> f64 {
        let roots: [f64; 8] = std::array::from_fn(|i| self.scales[i].sqrt());
        let mut den = [0.0; TERMS];
        for c in 0..4 {
            den[3 * c] = self.scales[2 * c];
            den[3 * c + 1] = self.scales[2 * c + 1];
            den[3 * c + 2] = roots[2 * c] * roots[2 * c + 1];
        }
        if self.response {
            den[12] = roots[2];
            den[13] = roots[3];
        }
        let worst = largest_change(&self.num, &den);
        (worst / PERTURBATION).min(f64::MAX)
    }
}

/// How [`Monitor::all_within`] takes a scale `e`: `(inside, zero)`, whether it lies in
/// `[SCREEN_LO, SCREEN_HI]`, and whether it is zero (a change against a zero scale is no
/// change). A scale that is neither leaves the point undecided. Plain comparisons: a
/// test for "positive and finite" compiles to integer bit tests here, several times slower.
#[inline(always)]
// The non-short-circuit `&` on purpose: with `RangeInclusive::contains` here and in
// `all_within`, the monitored stream was 20–40 % slower (measured).
#[allow(clippy::manual_range_contains)]
fn screen_scale(e: f64) -> (bool, bool) {
    ((e >= SCREEN_LO) & (e <= SCREEN_HI), e == 0.0)
}

/// One covariance's changes `y − x` (the same differences as [`Monitor::terms`]) all at
/// most `c` relative to the scale `e` where they count: `|Δ₁₁| ≤ c·e₁`, `|Δ₂₂| ≤ c·e₂`,
/// `Δ₁₂² ≤ c²·e₁·e₂`; false where a scale is neither zero nor in range.
#[inline(always)]
fn cov_within(c: f64, c2: f64, e: [f64; 2], x: &Sym2, y: &Sym2) -> bool {
    let ((in1, zero1), (in2, zero2)) = (screen_scale(e[0]), screen_scale(e[1]));
    let (d11, d22, d12) = (y.p11 - x.p11, y.p22 - x.p22, y.p12 - x.p12);
    (zero1 | (in1 & (d11.abs() <= c * e[0])))
        & (zero2 | (in2 & (d22.abs() <= c * e[1])))
        & (zero1 | zero2 | (in1 & in2 & (d12 * d12 <= c2 * (e[0] * e[1]))))
}

impl Monitor {
    /// The sensitivity of point `a` given the same point `b` of the filter designed at
    /// `r·(1 + PERTURBATION)`: the largest relative change over the total covariance at the
    /// current time, its SVME and noise parts, the SVME response and the reported
    /// covariance, divided by the perturbation. Always the exact value.
    pub fn exact_sensitivity(&mut self, s: &Scenario, a: &CurvePoint, b: &CurvePoint) -> f64 {
        self.advance_envelope(a);
        let x = self.terms(s, a, b).exact();
        self.worst = self.worst.max(x);
        x
    }

    /// The sensitivity of point `a` ([`Monitor::exact_sensitivity`]) where it can matter;
    /// elsewhere a bound of it. A point whose sensitivity is at most the largest one
    /// returned so far and at most [`SENSITIVITY_LIMIT`] neither raises the curve's largest
    /// sensitivity nor is unreliable. Such a point is found by comparing products
    /// instead of dividing ([`Monitor::all_within`]), and the smaller of those two values
    /// is returned for it: an upper bound of its sensitivity. So a [`ConditioningSummary`]
    /// and every point's [`is_reliable`] are those of the exact values, for a summary
    /// that takes every point of the curve in order, as all of this crate's do (one that
    /// skipped points could see a bound above its own largest value).
    pub fn sensitivity(&mut self, s: &Scenario, a: &CurvePoint, b: &CurvePoint) -> f64 {
        self.advance_envelope(a);
        let bound = self.worst.min(SENSITIVITY_LIMIT);
        // The margin (1e-9 relative) is far wider than the products' rounding, so a
        // screened point's exact value is below `bound`, never equal to it.
        if bound > 0.0 && self.all_within(s, a, b, bound * PERTURBATION * (1.0 - 1e-9)) {
            return bound;
        }
        let x = self.terms(s, a, b).exact();
        self.worst = self.worst.max(x);
        x
    }

    /// The SVME envelope at point `a`.
    #[inline(always)]
    pub(crate) fn advance_envelope(&mut self, a: &CurvePoint) {
        self.advance_envelope_to(a.t_s, &a.svme_psin);
    }

    /// The SVME envelope at a point at `t_s` whose SVME part is `svme` (its `svme_psin`).
    #[inline(always)]
    pub(crate) fn advance_envelope_to(&mut self, t_s: f64, svme: &Sym2) {
        let decay = if self.t_prev_s > 0.0 && t_s > self.t_prev_s { (self.t_prev_s / t_s).powi(4) } else { 1.0 };
        self.svme = [(self.svme[0] * decay).max(svme.p11), (self.svme[1] * decay).max(svme.p22)];
        self.t_prev_s = t_s;
    }

    /// The total covariance of `a` and its scale.
    #[inline(always)]
    fn total(&self, s: &Scenario, a: &CurvePoint) -> (Sym2, [f64; 2]) {
        let t = a.total_psin();
        let scale = if s.sigma_n > 0.0 { diag(&t) } else { self.svme };
        (t, scale)
    }

    /// True when every relative change of `b` against `a` that counts (its scale
    /// nonzero) is at most `c`, decided without a division or a square root: `|n| ≤ c·e`
    /// on the diagonals, `n² ≤ c²·e₁·e₂` off them and `n² ≤ c²·e` for the response, with
    /// the same changes and scales as [`Monitor::terms`]. Undecided (false) where `c` or a
    /// nonzero scale lies outside `[SCREEN_LO, SCREEN_HI]` (negative, tiny, huge, infinite
    /// or NaN), or a change is NaN: the exact value decides those points. Without
    /// branches, and direct from the points' fields (gathered into the arrays of [`Terms`]
    /// first, the screen cost more than it saved).
    #[inline(always)]
    #[allow(clippy::manual_range_contains)]
    fn all_within(&self, s: &Scenario, a: &CurvePoint, b: &CurvePoint, c: f64) -> bool {
        if !((c >= SCREEN_LO) & (c <= SCREEN_HI)) {
            return false;
        }
        let c2 = c * c;
        let (t, total_scale) = self.total(s, a);
        let mut all = cov_within(c, c2, total_scale, &t, &b.total_psin())
            & cov_within(c, c2, self.svme, &a.svme_psin, &b.svme_psin)
            & cov_within(c, c2, diag(&a.noise_psin), &a.noise_psin, &b.noise_psin)
            & cov_within(c, c2, diag(&a.reported_psin), &a.reported_psin, &b.reported_psin);
        if s.svme.is_shape() && s.is_single_source() {
            let sigma = s.sigma_am;
            let (n1, n2) = ((b.en - a.en) * sigma, (b.v - a.v) * sigma);
            let ((in1, zero1), (in2, zero2)) = (screen_scale(self.svme[0]), screen_scale(self.svme[1]));
            all &= (zero1 | (in1 & (n1 * n1 <= c2 * self.svme[0]))) & (zero2 | (in2 & (n2 * n2 <= c2 * self.svme[1])));
        }
        all
    }

    /// Point `a`'s changes and scales (after [`Monitor::advance_envelope`]).
    #[inline(always)]
    fn terms(&self, s: &Scenario, a: &CurvePoint, b: &CurvePoint) -> Terms {
        let (t, total_scale) = self.total(s, a);
        // Each covariance's entries against `√(Eᵢᵢ·Eⱼⱼ)` of its scale `E`: the total at the
        // current time, the SVME part against its envelope, the noise part and the
        // reported covariance against their own diagonals.
        let pairs = [
            (total_scale, t, b.total_psin()),
            (self.svme, a.svme_psin, b.svme_psin),
            (diag(&a.noise_psin), a.noise_psin, b.noise_psin),
            (diag(&a.reported_psin), a.reported_psin, b.reported_psin),
        ];
        let scales: [f64; 8] = std::array::from_fn(|i| pairs[i / 2].0[i % 2]);
        let mut num = [0.0; TERMS];
        for (c, (_, x, y)) in pairs.iter().enumerate() {
            num[3 * c] = y.p11 - x.p11;
            num[3 * c + 1] = y.p22 - x.p22;
            num[3 * c + 2] = y.p12 - x.p12;
        }
        // The signed response of a single shape source (several sources give RMS values
        // only), against the SVME envelope's square roots.
        let response = s.svme.is_shape() && s.is_single_source();
        if response {
            let sigma = s.sigma_am;
            num[12] = (b.en - a.en) * sigma;
            num[13] = (b.v - a.v) * sigma;
        }
        Terms { num, scales, response }
    }
}

/// What the monitor found over one estimator's curve.
#[derive(Clone, Debug, PartialEq)]
pub struct ConditioningSummary {
    /// The estimator.
    pub kind: EstimatorKind,
    /// Points checked (one per sample from the second on).
    pub points: usize,
    /// Points whose sensitivity exceeds [`SENSITIVITY_LIMIT`].
    pub unreliable: usize,
    /// Time of the first unreliable point, s.
    pub first_unreliable_s: Option<f64>,
    /// Time of the last unreliable point, s.
    pub last_unreliable_s: Option<f64>,
    /// The largest sensitivity over the curve.
    pub worst_sensitivity: f64,
    /// Time of the largest sensitivity, s.
    pub worst_at_s: f64,
    /// The scenario's largest `σ_am / σ_n` over its sources (infinite when `σ_n = 0` and `σ_am > 0`, 0 when both are 0).
    pub svme_to_noise: f64,
}

impl ConditioningSummary {
    /// An empty summary for `kind` in scenario `s`.
    pub fn new(s: &Scenario, kind: EstimatorKind) -> Self {
        // With several sources, the largest σ_am decides the conditioning.
        let sigma_am = s.max_sigma_am();
        let svme_to_noise = if s.sigma_n > 0.0 {
            sigma_am / s.sigma_n
        } else if sigma_am > 0.0 {
            f64::INFINITY
        } else {
            0.0
        };
        Self {
            kind,
            points: 0,
            unreliable: 0,
            first_unreliable_s: None,
            last_unreliable_s: None,
            worst_sensitivity: 0.0,
            worst_at_s: 0.0,
            svme_to_noise,
        }
    }

    /// Adds one point.
    pub fn add(&mut self, t_s: f64, sensitivity: f64) {
        self.points += 1;
        if sensitivity > self.worst_sensitivity {
            self.worst_sensitivity = sensitivity;
            self.worst_at_s = t_s;
        }
        if !is_reliable(sensitivity) {
            self.unreliable += 1;
            self.first_unreliable_s.get_or_insert(t_s);
            self.last_unreliable_s = Some(t_s);
        }
    }

    /// True when every point is reliable.
    pub fn is_reliable(&self) -> bool {
        self.unreliable == 0
    }

    /// `σ_am/σ_n` in short form (`233`, `1e6`, `∞` when σ_n = 0).
    pub fn ratio_text(&self) -> String {
        short_number(self.svme_to_noise)
    }

    /// The one-line warning for a command line (contains "unstable"), `None` when reliable.
    pub fn warning(&self) -> Option<String> {
        let (first, last) = (self.first_unreliable_s?, self.last_unreliable_s?);
        Some(format!(
            "warning: {} is unstable here: rounding decides its curve from t = {} s to {} s ({} of {} points; \
             σ_am/σ_n = {}; sensitivity up to {} > {}); those rows have reliable = 0",
            self.kind.label(),
            short_number(first),
            short_number(last),
            self.unreliable,
            self.points,
            self.ratio_text(),
            short_number(self.worst_sensitivity),
            short_number(SENSITIVITY_LIMIT),
        ))
    }

    /// The app's caption for a shaded stretch: "rounding decides this part of the consider
    /// filter's curve (σ_am/σ_n = 233)"; `None` when reliable.
    pub fn caption(&self) -> Option<String> {
        self.first_unreliable_s?;
        let name = match self.kind {
            EstimatorKind::FixedSample => "fixed sample's",
            EstimatorKind::Recursive => "growing-memory filter's",
            EstimatorKind::MemoryLimited => "memory-limited filter's",
            EstimatorKind::Kalman => "Kalman filter's",
            EstimatorKind::Augmented => "bias-augmented filter's",
            EstimatorKind::Consider => "consider filter's",
        };
        Some(format!("rounding decides this part of the {name} curve (σ_am/σ_n = {})", self.ratio_text()))
    }
}

/// The monitor over a whole curve: a sensitivity per point and the summary.
#[derive(Clone, Debug)]
pub struct Conditioning {
    /// Time of each point, s (the same times as [`super::exact::exact_curves`]).
    pub t_s: Vec<f64>,
    /// Sensitivity of each point: exact where it matters, an upper bound of it at a point
    /// that is reliable and not a new largest ([`Monitor::sensitivity`]).
    pub sensitivity: Vec<f64>,
    /// The summary.
    pub summary: ConditioningSummary,
}

impl Conditioning {
    /// An empty monitor of `kind` in `s`, with room for `points` points.
    pub fn with_capacity(s: &Scenario, kind: EstimatorKind, points: usize) -> Self {
        Self {
            t_s: Vec::with_capacity(points),
            sensitivity: Vec::with_capacity(points),
            summary: ConditioningSummary::new(s, kind),
        }
    }

    /// Adds the next point.
    pub fn add(&mut self, t_s: f64, sensitivity: f64) {
        self.summary.add(t_s, sensitivity);
        self.t_s.push(t_s);
        self.sensitivity.push(sensitivity);
    }

    /// The unreliable stretches as `(from, to)` times, s (for shading a plot).
    pub fn unreliable_spans(&self) -> Vec<(f64, f64)> {
        let mut spans: Vec<(f64, f64)> = Vec::new();
        let mut open: Option<f64> = None;
        let mut prev = 0.0;
        for (&t, &k) in self.t_s.iter().zip(&self.sensitivity) {
            match (is_reliable(k), open) {
                (false, None) => open = Some(t),
                (true, Some(from)) => {
                    spans.push((from, prev));
                    open = None;
                }
                _ => {}
            }
            prev = t;
        }
        if let Some(from) = open {
            spans.push((from, prev));
        }
        spans
    }
}

/// Runs the monitor over the curve of `kind` for a valid scenario (constant memory apart
/// from the result: two designs stepped side by side).
pub fn conditioning(s: &Scenario, kind: EstimatorKind) -> Conditioning {
    let stream = CurveStream::monitored(s, kind);
    let mut out = Conditioning::with_capacity(s, kind, stream.len_points());
    for p in stream {
        out.add(p.point.t_s, p.sensitivity);
    }
    out
}

/// The sensitivity of the last point of the curve of `kind` (the end of tracking), for a
/// valid scenario: what a sweep cell's value depends on. Exact for a single source
/// ([`CurveStream::end_sensitivity`]: the other points' sensitivities are not computed);
/// for several sources the last point's value of the monitored stream, exact when the
/// point is unreliable or the largest of its curve, else an upper bound within the limit
/// ([`Monitor::sensitivity`]). Either way its [`is_reliable`] is the exact value's.
pub fn end_sensitivity(s: &Scenario, kind: EstimatorKind) -> f64 {
    end_sensitivity_with(s, kind, None)
}

/// [`end_sensitivity`] reading the SVME shape at the main samples from `shapes` (of the
/// same samples, [`SampleShapes::of`]) instead of evaluating it: the same value.
pub fn end_sensitivity_with(s: &Scenario, kind: EstimatorKind, shapes: Option<&SampleShapes>) -> f64 {
    // The fixed sample's weights do not depend on any ratio: every point's sensitivity is
    // 0 (see the module's docs), so there is no curve to compute.
    if kind == EstimatorKind::FixedSample {
        return 0.0;
    }
    let stream = || {
        let st = CurveStream::monitored(s, kind);
        match shapes {
            Some(sh) => st.with_shapes(sh),
            None => st,
        }
    };
    stream().end_sensitivity().unwrap_or_else(|| stream().last().map_or(0.0, |p| p.sensitivity))
}

/// A summary collected while curves are streamed, with the command line's warning.
#[derive(Clone, Debug)]
pub struct CurvesMonitor {
    summary: ConditioningSummary,
}

impl CurvesMonitor {
    /// An empty monitor of `kind` in `s`.
    pub fn new(s: &Scenario, kind: EstimatorKind) -> Self {
        Self { summary: ConditioningSummary::new(s, kind) }
    }

    /// Adds one point.
    pub fn add(&mut self, t_s: f64, sensitivity: f64) {
        self.summary.add(t_s, sensitivity);
    }

    /// The summary so far.
    pub fn summary(&self) -> &ConditioningSummary {
        &self.summary
    }

    /// Writes the one-line warning to stderr when some point was unreliable.
    pub fn warn(&self) {
        if let Some(w) = self.summary.warning() {
            eprintln!("{w}");
        }
    }
}

/// A number in short form for messages: up to 4 significant digits, exponent form outside
/// 1e-3 … 1e6 (`1e-300`, `2.5e12`, `233`, `0.3`), `∞` for infinity.
pub fn short_number(x: f64) -> String {
    if x.is_nan() {
        return "NaN".to_owned();
    }
    if x.is_infinite() {
        return if x > 0.0 { "∞".to_owned() } else { "−∞".to_owned() };
    }
    if x == 0.0 {
        return "0".to_owned();
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let digits = 4usize.saturating_sub((a.log10().floor() as i64 + 1).max(0) as usize);
        let text = format!("{x:.digits$}");
        let trimmed =
            if text.contains('.') { text.trim_end_matches('0').trim_end_matches('.').to_owned() } else { text };
        return trimmed;
    }
    let text = format!("{x:.3e}");
    // "1.000e-300" → "1e-300".
    match text.split_once('e') {
        Some((m, e)) => {
            let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
            format!("{m}e{e}")
        }
        None => text,
    }
}

#[cfg(test)]
mod tests {
    use super::short_number;
    use super::{ConditioningSummary, Monitor, PERTURBATION, SENSITIVITY_LIMIT, is_reliable};
    use crate::analysis::exact::{CurvePoint, CurveStream};
    use crate::estimate::EstimatorKind;
    use crate::estimate::filter::Sym2;
    use crate::model::{Scenario, Source, SourceModel, SvmeModel};

    /// Scenarios of every kind for the monitor's tests, and their base: the four SVME
    /// models, σ_n = 0, σ_am ≫ σ_n and two sources.
    fn monitor_cases() -> (Scenario, Vec<Scenario>) {
        let base = Scenario { rate_hz: 5.0, t_max_s: 40.0, tn_s: 30.0, sigma_n: 0.4, ..Scenario::default() };
        let mut cases: Vec<Scenario> =
            [SvmeModel::Sine, SvmeModel::Linear, SvmeModel::GaussMarkov, SvmeModel::Constant]
                .into_iter()
                .map(|svme| Scenario { svme, ..base.clone() })
                .collect();
        cases.push(Scenario { sigma_n: 0.0, ..base.clone() });
        cases.push(Scenario { sigma_am: 1e7, sigma_n: 1e-3, ..base.clone() });
        let mut two = base.clone();
        two.extra_sources.push(Source {
            name: "b".to_owned(),
            model: SourceModel::Sine,
            tn_s: 7.0,
            sigma_am: 0.5,
            modelled: true,
        });
        cases.push(two);
        (base, cases)
    }

    /// The sensitivity as it was computed one term at a time (until issue 17, stop 26):
    /// the oracle of [`Monitor::sensitivity`]'s branch-free form.
    fn term_by_term(m: &mut Monitor, s: &Scenario, a: &CurvePoint, b: &CurvePoint) -> f64 {
        fn cov_change(e: [f64; 2], a: &Sym2, b: &Sym2) -> f64 {
            let (s1, s2) = (e[0].sqrt(), e[1].sqrt());
            let mut worst: f64 = 0.0;
            for (d, scale) in [(b.p11 - a.p11, e[0]), (b.p22 - a.p22, e[1]), (b.p12 - a.p12, s1 * s2)] {
                if scale > 0.0 && scale.is_finite() {
                    let r = d.abs() / scale;
                    worst = worst.max(if r.is_nan() { f64::INFINITY } else { r });
                }
            }
            worst
        }
        let diag = |p: &Sym2| [p.p11, p.p22];
        let decay = if m.t_prev_s > 0.0 && a.t_s > m.t_prev_s { (m.t_prev_s / a.t_s).powi(4) } else { 1.0 };
        m.svme = [(m.svme[0] * decay).max(a.svme_psin.p11), (m.svme[1] * decay).max(a.svme_psin.p22)];
        m.t_prev_s = a.t_s;
        let t = a.total_psin();
        let total_scale = if s.sigma_n > 0.0 { diag(&t) } else { m.svme };
        let mut worst = cov_change(total_scale, &t, &b.total_psin())
            .max(cov_change(m.svme, &a.svme_psin, &b.svme_psin))
            .max(cov_change(diag(&a.noise_psin), &a.noise_psin, &b.noise_psin))
            .max(cov_change(diag(&a.reported_psin), &a.reported_psin, &b.reported_psin));
        if s.svme.is_shape() && s.is_single_source() {
            let sigma = s.sigma_am;
            for (d, var) in [(b.en - a.en, m.svme[0]), (b.v - a.v, m.svme[1])] {
                if var > 0.0 && var.is_finite() {
                    let r = (d * sigma).abs() / var.sqrt();
                    worst = worst.max(if r.is_nan() { f64::INFINITY } else { r });
                }
            }
        }
        (worst / PERTURBATION).min(f64::MAX)
    }

    /// The branch-free sensitivity is the term-by-term one bit for bit: along the monitored
    /// curves of every estimator in scenarios of every kind (shape and Gauss–Markov SVME,
    /// σ_n = 0, σ_am ≫ σ_n, two sources), and on points whose entries are zeros, negative,
    /// subnormal, huge, infinite or NaN.
    #[test]
    fn the_branch_free_sensitivity_is_the_term_by_term_one() {
        let (_, cases) = monitor_cases();
        let mut compared = 0;
        for s in &cases {
            for kind in EstimatorKind::ALL {
                let a: Vec<CurvePoint> = CurveStream::new(s, kind).map(|p| p.point).collect();
                let mut shifted = s.clone();
                shifted.sigma_n *= 1.0 + 1e-9;
                shifted.sigma_am *= 1.0 - 3e-10;
                let b: Vec<CurvePoint> = CurveStream::new(&shifted, kind).map(|p| p.point).collect();
                let (mut m1, mut m2) = (Monitor::default(), Monitor::default());
                for (pa, pb) in a.iter().zip(&b) {
                    let (x, y) = (m1.exact_sensitivity(s, pa, pb), term_by_term(&mut m2, s, pa, pb));
                    assert_eq!(x.to_bits(), y.to_bits(), "{kind:?} {s:?} at {}: {x} vs {y}", pa.t_s);
                    compared += 1;
                }
            }
        }
        // Entries of every kind, in pseudo-random combinations (a fixed LCG).
        let specials =
            [0.0, -0.0, 1.0, -2.5, 1e-310, -1e-310, 1e300, f64::MAX, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 3e-5];
        let mut state: u64 = 0x2545_f491_4f6c_dd1d;
        let mut pick = || {
            state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            let i = (state >> 33) as usize;
            if i % 3 == 0 { specials[(i / 3) % specials.len()] } else { ((i % 20_000) as f64 - 9_000.0) * 1.37e-3 }
        };
        let sym = |pick: &mut dyn FnMut() -> f64| Sym2 { p11: pick(), p12: pick(), p22: pick() };
        for s in [&cases[0], &cases[2], &cases[4], &cases[6]] {
            let mut m1 = Monitor::default();
            let mut m2 = Monitor::default();
            for k in 0..20_000 {
                let point = |pick: &mut dyn FnMut() -> f64| CurvePoint {
                    t_s: 0.1 * (k + 1) as f64,
                    e0: pick(),
                    v: pick(),
                    en: pick(),
                    svme_psi0: sym(pick),
                    svme_psin: sym(pick),
                    noise_psin: sym(pick),
                    reported_psin: sym(pick),
                };
                let (pa, pb) = (point(&mut pick), point(&mut pick));
                let (x, y) = (m1.exact_sensitivity(s, &pa, &pb), term_by_term(&mut m2, s, &pa, &pb));
                assert_eq!(x.to_bits(), y.to_bits(), "{pa:?} {pb:?}: {x} vs {y}");
                compared += 1;
            }
        }
        assert!(compared > 80_000, "{compared}");
    }

    /// One pair of points through both monitors: the screened value is the exact one or
    /// an upper bound of it that is neither above the limit nor a new largest, so the
    /// reliability flag is the exact value's. Returns both values.
    fn screened_agrees(
        s: &Scenario,
        exact: &mut Monitor,
        screened: &mut Monitor,
        a: &CurvePoint,
        b: &CurvePoint,
    ) -> (f64, f64) {
        let worst_before = exact.worst;
        let (x, y) = (exact.exact_sensitivity(s, a, b), screened.sensitivity(s, a, b));
        assert!(!x.is_nan() && !y.is_nan(), "{a:?} {b:?}");
        assert_eq!(is_reliable(x), is_reliable(y), "{x} vs {y} at {}", a.t_s);
        assert_eq!(exact.worst.to_bits(), screened.worst.to_bits(), "at {}", a.t_s);
        if x.to_bits() != y.to_bits() {
            assert!(x < y && y <= SENSITIVITY_LIMIT && y <= worst_before, "{x} vs {y} (largest before {worst_before})");
        }
        (x, y)
    }

    /// The screened sensitivity, which the streams use, against the exact one point by
    /// point (see [`screened_agrees`]), and the summaries of the two, along the monitored
    /// curves of every estimator in scenarios of every kind; it screens most points of
    /// the well-conditioned curves (else it would save nothing).
    #[test]
    fn screened_points_give_the_exact_flags_and_summary() {
        let (base, mut cases) = monitor_cases();
        cases.push(Scenario { rate_hz: 100.0, t_max_s: 60.0, tn_s: 60.0, ..base.clone() });
        cases.push(Scenario { sigma_am: 0.0, ..base.clone() });
        cases.push(Scenario { sigma_n: 1e-150, sigma_am: 1e-148, ..base });
        let (mut points, mut screened) = (0, 0);
        for s in &cases {
            for kind in EstimatorKind::ALL {
                let a: Vec<CurvePoint> = CurveStream::new(s, kind).map(|p| p.point).collect();
                let mut shifted = s.clone();
                shifted.sigma_n *= 1.0 + PERTURBATION;
                shifted.sigma_am *= 1.0 - 0.3 * PERTURBATION;
                let b: Vec<CurvePoint> = CurveStream::new(&shifted, kind).map(|p| p.point).collect();
                let (mut m1, mut m2) = (Monitor::default(), Monitor::default());
                let (mut sum1, mut sum2) = (ConditioningSummary::new(s, kind), ConditioningSummary::new(s, kind));
                let mut here = 0;
                for (pa, pb) in a.iter().zip(&b) {
                    let (x, y) = screened_agrees(s, &mut m1, &mut m2, pa, pb);
                    here += usize::from(x.to_bits() != y.to_bits());
                    sum1.add(pa.t_s, x);
                    sum2.add(pa.t_s, y);
                }
                assert_eq!(sum1, sum2, "{kind:?} {s:?}");
                // The well-conditioned cases: one source, σ_n > 0, σ_am ~ σ_n.
                let well = s.is_single_source() && s.sigma_n > 0.0 && s.sigma_am > 0.0 && s.sigma_am < 10.0 * s.sigma_n;
                if well && kind != EstimatorKind::FixedSample {
                    points += a.len();
                    screened += here;
                }
            }
        }
        assert!(screened * 10 > points * 9, "{screened} of {points} points screened");
    }

    /// Points made to straddle the screening bound, one term at a time (the off-diagonal
    /// entries, the response, the diagonal ones), just below and just above the largest
    /// sensitivity so far and the limit: [`screened_agrees`] holds for each (none at or
    /// above the bound is screened), and at ordinary scales every point more than 1e-8
    /// below it is screened. The same points with every covariance times 1e-200 or 1e200,
    /// or after a largest sensitivity of 1e-95 (whose products would underflow or
    /// overflow), are all decided exactly.
    #[test]
    fn points_at_the_screening_bound_are_decided_exactly() {
        let s = Scenario { sigma_n: 0.4, sigma_am: 0.7, ..Scenario::default() };
        type Nudge = fn(&mut CurvePoint, f64);
        let nudges: [(&str, Nudge); 8] = [
            ("noise p12", |p, r| p.noise_psin.p12 += r * p.noise_psin.p11.sqrt() * p.noise_psin.p22.sqrt()),
            ("svme p12", |p, r| p.svme_psin.p12 += r * p.svme_psin.p11.sqrt() * p.svme_psin.p22.sqrt()),
            ("reported p12", |p, r| p.reported_psin.p12 += r * p.reported_psin.p11.sqrt() * p.reported_psin.p22.sqrt()),
            ("response en", |p, r| p.en += r * p.svme_psin.p11.sqrt() / 0.7),
            ("response v", |p, r| p.v += r * p.svme_psin.p22.sqrt() / 0.7),
            ("noise p11", |p, r| p.noise_psin.p11 += r * p.noise_psin.p11),
            ("reported p22", |p, r| p.reported_psin.p22 += r * p.reported_psin.p22),
            ("svme p22", |p, r| p.svme_psin.p22 += r * p.svme_psin.p22),
        ];
        let factors =
            [0.5, 1.0 - 1e-6, 1.0 - 1e-8, 1.0 - 1e-9, 1.0 - 1e-10, 1.0, 1.0 + 1e-10, 1.0 + 1e-9, 1.0 + 1e-6, 1.5];
        let mut screened = 0;
        for k in [1.0, 1e-200, 1e200, 1e-55] {
            let sym = |p11: f64, p22: f64| Sym2 { p11: p11 * k, p12: 0.0, p22: p22 * k };
            let base = CurvePoint {
                t_s: 1.0,
                e0: 0.3 * k.sqrt(),
                v: -0.2 * k.sqrt(),
                en: 0.0,
                svme_psi0: sym(1.0, 1.0),
                svme_psin: sym(4.0, 2.0),
                noise_psin: sym(3.0, 1.5),
                reported_psin: sym(2.5, 1.25),
            };
            // Largest sensitivities so far below the limit (the bound is that largest) and above it.
            for primed in [2.0, 0.01, 100.0, 1e-95] {
                for (name, nudge) in &nudges {
                    for f in factors {
                        let (mut m1, mut m2) = (Monitor::default(), Monitor::default());
                        let mut b0 = base;
                        nudges[0].1(&mut b0, primed * PERTURBATION);
                        screened_agrees(&s, &mut m1, &mut m2, &base, &b0);
                        let bound = m1.worst.min(SENSITIVITY_LIMIT);
                        let a = CurvePoint { t_s: 1.1, ..base };
                        let mut b = a;
                        nudge(&mut b, f * bound * PERTURBATION);
                        // (The nudged entry is rounded, so `x` is near `f·bound`, not at it.)
                        let (x, y) = screened_agrees(&s, &mut m1, &mut m2, &a, &b);
                        // Only ordinary scales and bounds are screened.
                        let ordinary = (k == 1.0 || k == 1e-55) && primed > 1e-90;
                        if x.to_bits() != y.to_bits() {
                            assert!(ordinary, "{name} ×{f} screened at scale {k}, bound {bound}: exact {x}");
                            screened += 1;
                        } else if ordinary {
                            assert!(x >= bound * (1.0 - 1e-8), "{name} ×{f} not screened: exact {x}, bound {bound}");
                        }
                    }
                }
            }
        }
        assert!(screened >= 3 * 8 * 2, "{screened}");
    }

    #[test]
    fn the_fixed_sample_end_sensitivity_is_its_monitored_streams() {
        use super::end_sensitivity;
        let mut two = Scenario { sigma_n: 0.2, ..Scenario::default() };
        two.extra_sources.push(Source {
            name: "b".to_owned(),
            model: SourceModel::Linear,
            tn_s: 30.0,
            sigma_am: 0.5,
            modelled: true,
        });
        for s in [
            Scenario::default(),
            Scenario { svme: SvmeModel::GaussMarkov, sigma_n: 0.3, ..Scenario::default() },
            Scenario { sigma_n: 1e-6, sigma_am: 1e3, ..Scenario::default() },
            two,
        ] {
            let kind = EstimatorKind::FixedSample;
            let streamed = CurveStream::monitored(&s, kind).last().map_or(f64::NAN, |p| p.sensitivity);
            assert_eq!(end_sensitivity(&s, kind).to_bits(), streamed.to_bits(), "{s:?}");
        }
    }

    #[test]
    fn short_numbers() {
        assert_eq!(short_number(1e-300), "1e-300");
        assert_eq!(short_number(233.333), "233.3");
        assert_eq!(short_number(0.3), "0.3");
        assert_eq!(short_number(60.0), "60");
        assert_eq!(short_number(2.5e12), "2.5e12");
        assert_eq!(short_number(-1.5e-7), "-1.5e-7");
        assert_eq!(short_number(f64::INFINITY), "∞");
    }
}
