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
use crate::model::Scenario;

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
}

impl Monitor {
    /// The sensitivity of point `a` given the same point `b` of the filter designed at
    /// `r·(1 + PERTURBATION)`: the largest relative change over the total covariance at the
    /// current time, its SVME and noise parts, the SVME response and the reported
    /// covariance, divided by the perturbation.
    pub fn sensitivity(&mut self, s: &Scenario, a: &CurvePoint, b: &CurvePoint) -> f64 {
        let decay = if self.t_prev_s > 0.0 && a.t_s > self.t_prev_s { (self.t_prev_s / a.t_s).powi(4) } else { 1.0 };
        self.svme = [(self.svme[0] * decay).max(a.svme_psin.p11), (self.svme[1] * decay).max(a.svme_psin.p22)];
        self.t_prev_s = a.t_s;
        let t = a.total_psin();
        let total_scale = if s.sigma_n > 0.0 { diag(&t) } else { self.svme };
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
        let roots: [f64; 8] = std::array::from_fn(|i| scales[i].sqrt());
        let mut num = [0.0; TERMS];
        let mut den = [0.0; TERMS];
        for (c, (e, x, y)) in pairs.iter().enumerate() {
            num[3 * c] = y.p11 - x.p11;
            num[3 * c + 1] = y.p22 - x.p22;
            num[3 * c + 2] = y.p12 - x.p12;
            den[3 * c] = e[0];
            den[3 * c + 1] = e[1];
            den[3 * c + 2] = roots[2 * c] * roots[2 * c + 1];
        }
        // The signed response of a single shape source (several sources give RMS values
        // only), against the SVME envelope's square roots.
        if s.svme.is_shape() && s.is_single_source() {
            let sigma = s.sigma_am;
            num[12] = (b.en - a.en) * sigma;
            num[13] = (b.v - a.v) * sigma;
            den[12] = roots[2];
            den[13] = roots[3];
        }
        let worst = largest_change(&num, &den);
        (worst / PERTURBATION).min(f64::MAX)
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
    /// Sensitivity of each point.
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
/// valid scenario: what a sweep cell's value depends on.
pub fn end_sensitivity(s: &Scenario, kind: EstimatorKind) -> f64 {
    // The fixed sample's weights do not depend on any ratio: every point's sensitivity is
    // 0 (see the module's docs), so there is no curve to compute.
    if kind == EstimatorKind::FixedSample {
        return 0.0;
    }
    CurveStream::monitored(s, kind).last().map_or(0.0, |p| p.sensitivity)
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
    use super::{Monitor, PERTURBATION};
    use crate::analysis::exact::{CurvePoint, CurveStream};
    use crate::estimate::EstimatorKind;
    use crate::estimate::filter::Sym2;
    use crate::model::{Scenario, Source, SourceModel, SvmeModel};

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
                    let (x, y) = (m1.sensitivity(s, pa, pb), term_by_term(&mut m2, s, pa, pb));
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
                let (x, y) = (m1.sensitivity(s, &pa, &pb), term_by_term(&mut m2, s, &pa, &pb));
                assert_eq!(x.to_bits(), y.to_bits(), "{pa:?} {pb:?}: {x} vs {y}");
                compared += 1;
            }
        }
        assert!(compared > 80_000, "{compared}");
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
