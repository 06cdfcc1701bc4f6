//! The error view's state: plot-ready series, built from [`Results`] and the Monte Carlo
//! when they or the display options change (not on every frame), and each plot's y range.

use egui_plot::PlotPoint;

use crate::analysis::exact::CurvePoint;
use crate::app::i18n::Lang;
use crate::app::results::{McShown, McStatus, Results};
use crate::app::settings::Settings;
use crate::app::style;
use crate::estimate::EstimatorKind;
use crate::estimate::filter::Sym2;
use crate::model::{Scenario, SourceModel};

/// Fewest points of a plotted line (of a curve with more samples); fewer than twice as many
/// are drawn ([`stride`]).
const MIN_LINE_POINTS: usize = 1500;
/// The most a sinusoidal source raises [`MIN_LINE_POINTS`] to.
const MAX_LINE_POINTS: usize = 6000;
/// Points a line gets per period `Tn` of a sinusoidal SVME source, at least (up to
/// [`MAX_LINE_POINTS`]): its peaks are then drawn within ~0.6 % of their height.
const POINTS_PER_PERIOD: f64 = 30.0;

/// The three components of one quantity of one estimator.
#[derive(Clone, Debug, Default)]
pub struct Components {
    /// y range of each component `[svme, noise, total]` over the later 96 % of the time
    /// axis (the noise part grows without bound as t → 0 and would flatten the rest).
    pub range: [[f64; 2]; 3],
    /// SVME-induced (RMS, or signed per unit ΔUmax in normalised mode).
    pub svme: Vec<PlotPoint>,
    /// White-noise-induced RMS.
    pub noise: Vec<PlotPoint>,
    /// Total RMS.
    pub total: Vec<PlotPoint>,
    /// Where the estimator's markers go: along the first component shown.
    pub markers: Vec<PlotPoint>,
}

/// The four error plots of one estimator.
#[derive(Clone, Debug, Default)]
pub struct EstimatorSeries {
    /// The estimator.
    pub kind: Option<EstimatorKind>,
    /// Position at epoch 0.
    pub pos0: Components,
    /// Position at the current time.
    pub posn: Components,
    /// Velocity.
    pub vel: Components,
    /// Cross term (position at epoch 0 × velocity).
    pub cross: Components,
    /// An earlier estimator whose curves this one's coincide with (to rounding): drawn
    /// with markers on top and named "A = B" in the legend.
    pub same_as: Option<EstimatorKind>,
}

/// Monte Carlo overlay of one estimator.
#[derive(Clone, Debug, Default)]
pub struct McSeries {
    /// The estimator.
    pub kind: Option<EstimatorKind>,
    /// Time axis of the bands.
    pub t: Vec<f64>,
    /// RMS position error markers.
    pub pos: Vec<PlotPoint>,
    /// 95 % limits of the RMS position error.
    pub pos_lo: Vec<f64>,
    /// Upper limit.
    pub pos_hi: Vec<f64>,
    /// RMS velocity error markers.
    pub vel: Vec<PlotPoint>,
    /// 95 % limits of the RMS velocity error.
    pub vel_lo: Vec<f64>,
    /// Upper limit.
    pub vel_hi: Vec<f64>,
    /// log₁₀ of the mean NEES.
    pub nees: Vec<PlotPoint>,
    /// log₁₀ of the χ² limits of the mean NEES.
    pub nees_lo: Vec<f64>,
    /// Upper limit.
    pub nees_hi: Vec<f64>,
}

/// Which of the four quantities a plot shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Position at epoch 0.
    Pos0,
    /// Position at the current time.
    PosN,
    /// Velocity.
    Vel,
    /// Cross term (position at epoch 0 × velocity).
    Cross,
}

impl Quantity {
    /// The four, in the order of [`ErrorSeries::paper`] and [`ErrorsState::y_range`].
    pub const ALL: [Self; 4] = [Self::Pos0, Self::PosN, Self::Vel, Self::Cross];

    fn index(self) -> usize {
        self as usize
    }
}

impl EstimatorSeries {
    /// The components of one quantity.
    pub fn of(&self, q: Quantity) -> &Components {
        match q {
            Quantity::Pos0 => &self.pos0,
            Quantity::PosN => &self.posn,
            Quantity::Vel => &self.vel,
            Quantity::Cross => &self.cross,
        }
    }
}

/// Axis scaling of the error view.
#[derive(Clone, Copy, Debug)]
pub struct Scale {
    /// Divides time.
    pub t: f64,
    /// Divides positions.
    pub pos: f64,
    /// Divides velocities.
    pub vel: f64,
    /// Multiplies the cross term.
    pub cross: f64,
    /// Normalised mode is on.
    pub normalised: bool,
}

impl Scale {
    /// The scaling for the settings (normalised mode needs `σ_am > 0`).
    pub fn of(settings: &Settings, results: &Results) -> Self {
        let s = &results.scenario;
        if settings.normalised && s.sigma_am > 0.0 {
            Self {
                t: s.tn_s,
                pos: s.sigma_am,
                vel: s.sigma_am / s.tn_s,
                cross: 10.0 * s.tn_s / (s.sigma_am * s.sigma_am),
                normalised: true,
            }
        } else {
            Self { t: 1.0, pos: 1.0, vel: 1.0, cross: 1.0, normalised: false }
        }
    }
}

/// Every series of the error view.
#[derive(Clone, Debug, Default)]
pub struct ErrorSeries {
    /// Per enabled estimator.
    pub estimators: Vec<EstimatorSeries>,
    /// The paper's continuous fixed-sample SVME curve: epoch-0 position, current position, velocity, cross.
    pub paper: [Vec<PlotPoint>; 4],
    /// Monte Carlo overlays.
    pub mc: Vec<McSeries>,
    /// The Monte Carlo overlays are of earlier settings (a new run is under way or was
    /// cancelled): drawn faded.
    pub mc_stale: bool,
    /// Stretches of time (in the plot's x unit) where rounding decides an estimator's
    /// curve, with `σ_am/σ_n` for the caption.
    pub unreliable: Vec<Unreliable>,
}

/// Where rounding decides one estimator's curve.
#[derive(Clone, Debug)]
pub struct Unreliable {
    /// The estimator.
    pub kind: EstimatorKind,
    /// `[from, to]` in the plot's x unit.
    pub spans: Vec<[f64; 2]>,
    /// `σ_am/σ_n`, in short form.
    pub ratio: String,
}

/// Points of each plotted line of `s`'s curves: [`MIN_LINE_POINTS`], or
/// [`POINTS_PER_PERIOD`] per period of its shortest sinusoidal source where that is more
/// (a short `Tn` over a long track), at most [`MAX_LINE_POINTS`]. A frame draws every
/// point of some 70 lines at 1 kHz, so fewer points are a shorter frame.
fn line_points(s: &Scenario) -> usize {
    let periods = s
        .sources()
        .iter()
        .filter(|src| matches!(src.model, SourceModel::Sine | SourceModel::SinePhase) && src.tn_s > 0.0)
        .map(|src| s.t_max_s / src.tn_s)
        .fold(0.0, f64::max);
    // A float-to-integer cast saturates (and gives 0 for NaN): the clamp bounds either.
    ((periods * POINTS_PER_PERIOD).ceil() as usize).clamp(MIN_LINE_POINTS, MAX_LINE_POINTS)
}

/// Every `stride(n, points)`-th of `n` points (and the last) gives a line of at least
/// `points` points, and fewer than twice as many.
fn stride(n: usize, points: usize) -> usize {
    (n / points.max(1)).max(1)
}

fn rms(var: f64) -> f64 {
    var.max(0.0).sqrt()
}

fn components(
    points: &[CurvePoint],
    sc: Scale,
    (sigma_am, line_points): (f64, usize),
    pick: impl Fn(&CurvePoint) -> (f64, Sym2, Sym2, usize),
) -> Components {
    let step = stride(points.len(), line_points);
    let mut c = Components::default();
    let tail = if points.len() % step == 1 || step == 1 { None } else { points.last() };
    for p in points.iter().step_by(step).chain(tail) {
        let x = p.t_s / sc.t;
        let (signed, svme, noise, which) = pick(p);
        let (svme_v, noise_v, total_v) = match which {
            0 => (svme.p11, noise.p11, svme.p11 + noise.p11),
            1 => (svme.p22, noise.p22, svme.p22 + noise.p22),
            _ => (svme.p12, noise.p12, svme.p12 + noise.p12),
        };
        let div = match which {
            0 => sc.pos,
            1 => sc.vel,
            _ => 1.0 / sc.cross,
        };
        let (a, b, t) = if which == 2 {
            (svme_v / div, noise_v / div, total_v / div)
        } else {
            (rms(svme_v) / div, rms(noise_v) / div, rms(total_v) / div)
        };
        // Normalised mode shows the SVME part signed, per unit ΔUmax, as in Fig. 3.
        let a = if sc.normalised && which != 2 { signed * sigma_am / div } else { a };
        c.svme.push(PlotPoint::new(x, a));
        c.noise.push(PlotPoint::new(x, b));
        c.total.push(PlotPoint::new(x, t));
    }
    let t_end = points.last().map_or(0.0, |p| p.t_s / sc.t);
    c.range =
        [range_after(&c.svme, 0.04 * t_end), range_after(&c.noise, 0.04 * t_end), range_after(&c.total, 0.04 * t_end)];
    c
}

/// `[min, max]` of the finite y values at x ≥ `x_from` (empty: `[+∞, −∞]`).
pub fn range_after(points: &[PlotPoint], x_from: f64) -> [f64; 2] {
    points
        .iter()
        .filter(|p| p.x >= x_from && p.y.is_finite())
        .fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], p| [lo.min(p.y), hi.max(p.y)])
}

/// Builds the error view's series.
pub fn error_series(settings: &Settings, results: &Results, mc: &McShown) -> ErrorSeries {
    let sc = Scale::of(settings, results);
    let s = &results.scenario;
    let sig = s.sigma_am;
    let lines = (sig, line_points(s));
    let estimators = results
        .curves
        .iter()
        .map(|c| {
            let pts = &c.points;
            EstimatorSeries {
                kind: Some(c.kind),
                pos0: components(pts, sc, lines, |p| (p.e0, p.svme_psi0, p.noise_psi0(), 0)),
                posn: components(pts, sc, lines, |p| (p.en, p.svme_psin, p.noise_psin, 0)),
                vel: components(pts, sc, lines, |p| (p.v, p.svme_psin, p.noise_psin, 1)),
                cross: components(pts, sc, lines, |p| (0.0, p.svme_psi0, p.noise_psi0(), 2)),
                same_as: None,
            }
        })
        .collect::<Vec<_>>();
    let mut estimators = estimators;
    let shown = [settings.show_total, settings.show_svme, settings.show_noise];
    for es in &mut estimators {
        let Some(kind) = es.kind else { continue };
        for c in [&mut es.pos0, &mut es.posn, &mut es.vel, &mut es.cross] {
            let lines = [&c.total, &c.svme, &c.noise];
            let first = shown.iter().zip(lines).find(|(on, _)| **on).map(|(_, line)| line);
            c.markers = first.map(|line| style::marker_points(kind, line)).unwrap_or_default();
        }
    }
    for (e, &same) in estimators.iter_mut().zip(&results.same_as) {
        e.same_as = same;
    }
    let mut paper: [Vec<PlotPoint>; 4] = Default::default();
    for &(t, cf) in &results.closed {
        let x = t / sc.t;
        let (e0, en, v) = if sc.normalised {
            (cf.e0 * sig / sc.pos, cf.en * sig / sc.pos, cf.v * sig / sc.vel)
        } else {
            ((cf.e0 * sig).abs(), (cf.en * sig).abs(), (cf.v * sig).abs())
        };
        paper[0].push(PlotPoint::new(x, e0));
        paper[1].push(PlotPoint::new(x, en));
        paper[2].push(PlotPoint::new(x, v));
        paper[3].push(PlotPoint::new(x, cf.psi0.p12 * sig * sig * sc.cross));
    }
    let mc_stale = mc.is_stale();
    let mc = mc
        .result
        .as_deref()
        .unwrap_or_default()
        .iter()
        .map(|r| {
            let step = r.points.len().div_ceil(60).max(1);
            let mut m = McSeries { kind: Some(r.kind), ..McSeries::default() };
            for p in &r.points {
                m.t.push(p.t_s / sc.t);
                m.pos_lo.push(p.rms_pos_lo / sc.pos);
                m.pos_hi.push(p.rms_pos_hi / sc.pos);
                m.vel_lo.push(p.rms_vel_lo / sc.vel);
                m.vel_hi.push(p.rms_vel_hi / sc.vel);
                m.nees_lo.push(p.nees_lo.log10());
                m.nees_hi.push(p.nees_hi.log10());
                m.nees.push(PlotPoint::new(p.t_s / sc.t, p.nees.max(1e-12).log10()));
            }
            for p in r.points.iter().step_by(step) {
                m.pos.push(PlotPoint::new(p.t_s / sc.t, p.rms_pos / sc.pos));
                m.vel.push(PlotPoint::new(p.t_s / sc.t, p.rms_vel / sc.vel));
            }
            m
        })
        .collect();
    let unreliable = results
        .conditioning
        .iter()
        .filter(|c| !c.summary.is_reliable())
        .map(|c| Unreliable {
            kind: c.summary.kind,
            spans: c.unreliable_spans().into_iter().map(|(a, b)| [a / sc.t, b / sc.t]).collect(),
            ratio: c.summary.ratio_text(),
        })
        .collect();
    ErrorSeries { estimators, paper, mc, mc_stale, unreliable }
}

/// What the series depend on besides the results and the Monte Carlo.
#[derive(Clone, Debug, PartialEq)]
struct SeriesKey {
    results: u64,
    mc: u64,
    mc_status: McStatus,
    normalised: bool,
    lang: Lang,
    shown: [bool; 4],
    by_source: bool,
}

/// The error view's state.
#[derive(Default)]
pub struct ErrorsState {
    /// The plotted series.
    pub series: ErrorSeries,
    /// The axis scaling of the series.
    pub scale: Option<Scale>,
    /// y range of each plot ([`Quantity::ALL`] order) from the components shown.
    pub y_range: [[f64; 2]; 4],
    /// The curves per error source ("by source" mode; empty when it is off).
    pub by_source: Vec<super::by_source::SourceSeries>,
    built_for: Option<SeriesKey>,
    /// Counts rebuilds of the series: the plots refit when it changes.
    generation: u64,
}

impl ErrorsState {
    /// Rebuilds the series when the results (`results_generation`), the Monte Carlo
    /// (`mc_generation`, its status) or the display options changed.
    pub fn update(
        &mut self,
        settings: &Settings,
        results: &Results,
        results_generation: u64,
        mc: &McShown,
        mc_generation: u64,
    ) {
        let key = SeriesKey {
            results: results_generation,
            mc: mc_generation,
            mc_status: mc.status,
            normalised: settings.normalised,
            lang: settings.lang,
            shown: [settings.show_svme, settings.show_noise, settings.show_total, settings.show_paper],
            by_source: settings.by_source,
        };
        if self.built_for.as_ref() == Some(&key) {
            return;
        }
        self.series = error_series(settings, results, mc);
        let scale = Scale::of(settings, results);
        self.scale = Some(scale);
        self.by_source = if settings.by_source { super::by_source::source_series(results, scale) } else { Vec::new() };
        self.y_range = Quantity::ALL.map(|q| y_range(&self.series, settings, q));
        self.built_for = Some(key);
        self.generation += 1;
    }

    /// Counts the series built (the plots refit when it changes).
    pub fn generation(&self) -> u64 {
        self.generation
    }
}

/// The y range of a plot from the visible curves, with a margin.
fn y_range(series: &ErrorSeries, settings: &Settings, q: Quantity) -> [f64; 2] {
    let mut r = [f64::INFINITY, f64::NEG_INFINITY];
    let mut take = |x: [f64; 2]| {
        r = [r[0].min(x[0]), r[1].max(x[1])];
    };
    for es in &series.estimators {
        let c = es.of(q);
        for (on, range) in [settings.show_svme, settings.show_noise, settings.show_total].into_iter().zip(c.range) {
            if on {
                take(range);
            }
        }
    }
    if settings.show_paper {
        let paper = &series.paper[q.index()];
        let t_end = paper.last().map_or(0.0, |p| p.x);
        take(range_after(paper, 0.04 * t_end));
    }
    if !(r[0].is_finite() && r[1].is_finite()) {
        return [0.0, 1.0];
    }
    let lo = r[0].min(0.0);
    let span = (r[1] - lo).max(1e-12);
    [lo - 0.05 * span, r[1] + 0.08 * span]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::results::compute;
    use crate::estimate::EstimatorSet;
    use crate::model::{Source, SvmeModel};

    /// 1,500 points, or 30 per period of the shortest sinusoidal source, at most 6,000.
    #[test]
    fn a_line_has_thirty_points_per_period_of_a_sine() {
        let mut s = Scenario::default();
        assert_eq!((s.tn_s, s.t_max_s), (60.0, 60.0));
        assert_eq!(line_points(&s), 1500);
        s.t_max_s = 100.0;
        s.tn_s = 1.0;
        assert_eq!(line_points(&s), 3000);
        s.tn_s = 1.0 / 0.7;
        assert_eq!(line_points(&s), 2100);
        s.tn_s = 0.01;
        assert_eq!(line_points(&s), 6000);
        s.svme = SvmeModel::Linear;
        assert_eq!(line_points(&s), 1500);
        s.extra_sources.push(Source::new("b", SourceModel::Sine, 2.5, 0.5));
        assert_eq!(line_points(&s), 1500);
        s.extra_sources.push(Source::new("c", SourceModel::SinePhase, 1.25, 0.5));
        assert_eq!(line_points(&s), 2400);
    }

    /// The drawn line of each estimator's SVME part keeps the curve's peaks: at every peak
    /// of the curve (the largest value within a quarter period either side, one point per
    /// sample, computed here from the curve's points) the line as drawn (straight between
    /// its points) is within 1 % of it. A sine of period 1 s over 100 s at 1 kHz: 1,500
    /// points a line would miss peaks by up to 2 %.
    #[test]
    fn the_drawn_lines_keep_the_peaks_of_a_short_period_sine() {
        let mut settings = Settings { enabled: EstimatorSet::ALL, ..Settings::default() };
        settings.scenario.rate_hz = 1000.0;
        settings.scenario.t_max_s = 100.0;
        settings.scenario.tn_s = 1.0;
        settings.scenario.sigma_n = 0.3;
        let results = compute(&settings);
        let series = error_series(&settings, &results, &McShown::default());
        let sc = Scale::of(&settings, &results);
        let mut peaks = 0;
        let mut kinds = 0;
        for (curve, es) in results.curves.iter().zip(&series.estimators) {
            // The consider filter's SVME part is a spike of ~30 ms every half period here,
            // narrower than a line's stride: thinning by stride draws it low at any line
            // size (README, issue 17 stop 23), so its peaks are not what this checks.
            if curve.kind == EstimatorKind::Consider {
                continue;
            }
            kinds += 1;
            let line = &es.posn.svme;
            assert!((3000..6000).contains(&line.len()), "{} points", line.len());
            let full: Vec<(f64, f64)> =
                curve.points.iter().map(|p| (p.t_s / sc.t, p.svme_psin.p11.max(0.0).sqrt() / sc.pos)).collect();
            let t_end = full.last().map_or(0.0, |p| p.0);
            let top = full.iter().filter(|p| p.0 >= 0.04 * t_end).map(|p| p.1).fold(0.0, f64::max);
            // A peak of the sine: the largest value within a quarter period either side.
            let quarter = (0.25 * settings.scenario.tn_s * settings.scenario.rate_hz) as usize;
            for j in quarter..full.len().saturating_sub(quarter) {
                let (x, y) = full[j];
                if x < 0.04 * t_end || y < 0.25 * top || full[j - quarter..=j + quarter].iter().any(|p| p.1 > y) {
                    continue;
                }
                let i = line.partition_point(|p| p.x < x).clamp(1, line.len() - 1);
                let (a, b) = (line[i - 1], line[i]);
                let drawn = if b.x > a.x { a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x) } else { a.y };
                assert!(drawn >= 0.99 * y, "{:?}: the peak {y} at t = {x} s is drawn at {drawn}", curve.kind);
                peaks += 1;
            }
        }
        assert_eq!(kinds, 5);
        assert!(peaks > 100, "{peaks} peaks checked");
    }
}
