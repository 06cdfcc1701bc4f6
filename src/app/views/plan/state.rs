//! The plan view's state: the plan of the current radar settings and its plot points
//! (km for the overview, m from the ellipses' centre for the zoom), recomputed only when
//! the radar settings change.

use egui_plot::PlotPoint;

use crate::app::i18n::{fill, scenario_error};
use crate::estimate::EstimatorKind;
use crate::estimate::filter::Sym2;
use crate::model::ScenarioError;
use crate::radar::plan::{Plan, ellipse, plan};
use crate::study::PlanSettings;

/// Most Monte Carlo run × revisit steps of the scatter computed in one frame.
const MAX_PLAN_STEPS: usize = 2_000_000;
/// Most revisits the plan view computes (the CLI computes any size).
const MAX_PLAN_REVISITS: usize = 20_000;

/// Why the plan was not computed (put into words when drawn, in the current language).
pub enum PlanError {
    /// A radar parameter is out of range.
    Invalid(ScenarioError),
    /// More revisits than the view computes.
    TooManyRevisits(usize),
}

/// The plan computed for the current radar settings.
#[derive(Default)]
pub struct PlanState {
    computed_for: Option<PlanSettings>,
    plan: Option<Plan>,
    /// Mean and sample covariance of the plan's Monte Carlo scatter, m and m².
    pub scatter_stats: Option<([f64; 2], Sym2)>,
    /// Why the plan was not computed.
    pub error: Option<PlanError>,
    /// The scatter was capped: the runs computed and the revisits of each.
    pub capped: Option<(usize, usize)>,
    /// The plan's plot points.
    pub series: PlanSeries,
    /// Counts new plans: the plots refit when it changes.
    generation: u64,
}

/// The ellipses of the zoom, in drawing order: (legend name, which covariance, k σ).
pub const ELLIPSES: [(&str, Part, f64); 6] = [
    ("total 1σ", Part::Total, 1.0),
    ("total 2σ", Part::Total, 2.0),
    ("SVME 1σ", Part::Svme, 1.0),
    ("SVME 2σ", Part::Svme, 2.0),
    ("noise 1σ", Part::Noise, 1.0),
    ("noise 2σ", Part::Noise, 2.0),
];

/// Which part of the error an ellipse shows.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// SVME and noise.
    Total,
    /// The SVME-induced part.
    Svme,
    /// The noise-induced part.
    Noise,
}

/// The plan's plot points, built once per plan: km for the overview, m from the
/// ellipses' centre for the zoom.
#[derive(Default)]
pub struct PlanSeries {
    /// The true track, km.
    pub truth: Vec<PlotPoint>,
    /// The measured plots, km.
    pub plots: Vec<PlotPoint>,
    /// Faded Monte Carlo tracks, km.
    pub faded: Vec<Vec<PlotPoint>>,
    /// The estimated tracks, km.
    pub tracks: Vec<(EstimatorKind, Vec<PlotPoint>)>,
    /// The truth at the cursor, km.
    pub cursor: Vec<PlotPoint>,
    /// The Monte Carlo estimates at the cursor, m from the ellipses' centre.
    pub scatter: Vec<PlotPoint>,
    /// The truth at the cursor, m from the centre.
    pub truth_from_centre: Vec<PlotPoint>,
    /// In [`ELLIPSES`] order, m from the centre.
    pub ellipses: Vec<Vec<PlotPoint>>,
    /// The overview's bounds `[x0, x1, y0, y1]`, km: the track, not the empty space
    /// between it and a distant radar.
    pub overview_bounds: [f64; 4],
    /// Half the zoom's side, m: around the ellipses, and wide enough that the truth (off
    /// the centre by the dynamic error) is always inside.
    pub zoom_half: f64,
}

impl PlanSeries {
    fn of(p: &Plan) -> Self {
        let km = |q: &[[f64; 2]]| q.iter().map(|q| PlotPoint::new(q[0] / 1e3, q[1] / 1e3)).collect::<Vec<_>>();
        let e = &p.ellipse;
        let rel = |q: &[f64; 2]| PlotPoint::new(q[0] - e.centre[0], q[1] - e.centre[1]);
        let ellipses = ELLIPSES
            .iter()
            .map(|&(_, part, k)| {
                let cov = match part {
                    Part::Total => &e.total,
                    Part::Svme => &e.svme,
                    Part::Noise => &e.noise,
                };
                ellipse([0.0, 0.0], cov, k, 96).into_iter().map(|q| PlotPoint::new(q[0], q[1])).collect()
            })
            .collect();
        let truth = km(&p.truth);
        let plots = km(&p.plots);
        let tracks: Vec<(EstimatorKind, Vec<PlotPoint>)> = p.tracks.iter().map(|(k, tr)| (*k, km(tr))).collect();
        let overview_bounds = bounds_of(truth.iter().chain(&plots).chain(tracks.iter().flat_map(|(_, t)| t)));
        let (sx, sy, _) = sd(&e.total);
        let truth_from_centre = rel(&e.truth);
        let truth_off = truth_from_centre.x.abs().max(truth_from_centre.y.abs());
        Self {
            truth,
            plots,
            faded: p.faded.iter().map(|f| km(f)).collect(),
            tracks,
            cursor: km(&[e.truth]),
            scatter: p.scatter.iter().map(rel).collect(),
            truth_from_centre: vec![truth_from_centre],
            ellipses,
            overview_bounds,
            zoom_half: (3.0 * sx.max(sy)).max(1.15 * truth_off).max(1e-3),
        }
    }
}

impl PlanState {
    /// Counts the plans computed (the plots refit when it changes).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Recomputes when the radar settings changed; an invalid scenario keeps the last plan.
    pub fn update(&mut self, rs: &PlanSettings) {
        if self.computed_for.as_ref() == Some(rs) {
            return;
        }
        self.computed_for = Some(rs.clone());
        if let Err(e) = rs.scenario.validate() {
            self.error = Some(PlanError::Invalid(e));
            return;
        }
        let n = rs.scenario.n_samples();
        if n > MAX_PLAN_REVISITS {
            self.error = Some(PlanError::TooManyRevisits(n));
            return;
        }
        self.error = None;
        let runs = rs.runs.min(MAX_PLAN_STEPS / n.max(1));
        self.capped = (runs < rs.runs).then_some((runs, n));
        let kinds = [EstimatorKind::FixedSample, EstimatorKind::Recursive];
        let cursor_s = rs.cursor_s.unwrap_or(rs.scenario.t_max_s);
        let p = plan(&rs.scenario, &kinds, rs.estimator, cursor_s, rs.tracks, runs);
        self.scatter_stats = sample_cov(&p.scatter);
        self.series = PlanSeries::of(&p);
        self.generation += 1;
        self.plan = Some(p);
    }

    /// The last plan computed.
    pub fn plan(&self) -> Option<&Plan> {
        self.plan.as_ref()
    }
}

impl PlanError {
    /// The reason in the current language.
    pub fn text(&self) -> String {
        match self {
            Self::Invalid(e) => scenario_error(e),
            Self::TooManyRevisits(n) => fill(
                "rate_hz × t_max_s = {n} revisits: the plan view computes at most {max} (svme-lab plan computes any size)",
                &[("n", n), ("max", &MAX_PLAN_REVISITS)],
            ),
        }
    }
}

/// `(σx, σy, ρ)` of a covariance.
pub fn sd(p: &Sym2) -> (f64, f64, f64) {
    let (sx, sy) = (p.p11.max(0.0).sqrt(), p.p22.max(0.0).sqrt());
    (sx, sy, if sx > 0.0 && sy > 0.0 { p.p12 / (sx * sy) } else { 0.0 })
}

/// Mean and sample covariance of points.
fn sample_cov(pts: &[[f64; 2]]) -> Option<([f64; 2], Sym2)> {
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let m = [pts.iter().map(|p| p[0]).sum::<f64>() / n, pts.iter().map(|p| p[1]).sum::<f64>() / n];
    let mut c = Sym2::default();
    for p in pts {
        let (dx, dy) = (p[0] - m[0], p[1] - m[1]);
        c.p11 += dx * dx / (n - 1.0);
        c.p12 += dx * dy / (n - 1.0);
        c.p22 += dy * dy / (n - 1.0);
    }
    Some((m, c))
}

/// `[x_min, x_max, y_min, y_max]` of the points with an 8 % margin (a unit square if none).
fn bounds_of<'a>(points: impl Iterator<Item = &'a PlotPoint>) -> [f64; 4] {
    let mut b = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
    for p in points.filter(|p| p.x.is_finite() && p.y.is_finite()) {
        b = [b[0].min(p.x), b[1].max(p.x), b[2].min(p.y), b[3].max(p.y)];
    }
    if !b.iter().all(|v| v.is_finite()) {
        return [-1.0, 1.0, -1.0, 1.0];
    }
    let m = 0.08 * (b[1] - b[0]).max(b[3] - b[2]).max(1e-3);
    [b[0] - m, b[1] + m, b[2] - m, b[3] + m]
}
