//! The error view's plots as figures, from the exact discrete curves: for each estimator
//! the RMS total error (solid), its SVME part (dashed) and its white-noise part (dotted),
//! in the estimator's colour, as the app draws them.

use crate::EstimatorKind;
use crate::analysis::exact::{CurvePoint, exact_curves};
use crate::model::Scenario;

use super::{Figure, Pattern, Series};

/// The most points a curve keeps (every n-th sample and the last beyond that).
pub const MAX_CURVE_POINTS: usize = 2_000;

/// Which error the figure shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorPlot {
    /// Velocity, u/s.
    Velocity,
    /// Position at the last sample, u.
    PositionNow,
    /// Position at epoch 0, u.
    PositionEpoch0,
}

impl ErrorPlot {
    /// Every plot, in the error view's order.
    pub const ALL: [Self; 3] = [Self::PositionEpoch0, Self::PositionNow, Self::Velocity];

    /// The command-line name: `velocity`, `position`, `position0`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Velocity => "velocity",
            Self::PositionNow => "position",
            Self::PositionEpoch0 => "position0",
        }
    }

    /// The plot of a command-line name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Title and y-axis title (with its unit), in English.
    fn titles(self) -> (&'static str, &'static str) {
        match self {
            Self::Velocity => ("Velocity error, RMS", "RMS velocity error (u/s)"),
            Self::PositionNow => ("Position error now, RMS", "RMS position error (u)"),
            Self::PositionEpoch0 => ("Position error at epoch 0, RMS", "RMS position error at epoch 0 (u)"),
        }
    }

    /// `(SVME, noise)` variances of a point.
    fn variances(self, p: &CurvePoint) -> (f64, f64) {
        match self {
            Self::Velocity => (p.svme_psin.p22, p.noise_psin.p22),
            Self::PositionNow => (p.svme_psin.p11, p.noise_psin.p11),
            Self::PositionEpoch0 => (p.svme_psi0.p11, p.noise_psi0().p11),
        }
    }
}

/// An estimator's colour (the Okabe–Ito palette): the app's too, `app::style::colour` reads it.
pub fn estimator_colour(kind: EstimatorKind) -> [u8; 3] {
    match kind {
        EstimatorKind::FixedSample => [0x00, 0x72, 0xb2],
        EstimatorKind::Recursive => [0xe6, 0x9f, 0x00],
        EstimatorKind::MemoryLimited => [0x00, 0x9e, 0x73],
        EstimatorKind::Kalman => [0xd5, 0x5e, 0x00],
        EstimatorKind::Augmented => [0xcc, 0x79, 0xa7],
        EstimatorKind::Consider => [0x56, 0xb4, 0xe9],
    }
}

/// As the app fits its error plots: x over `[0, t_end]`, y from 0 to 5 % above the
/// largest value after the first 4 % of the time (the start's transient runs off the top).
fn fitted_bounds(fig: &Figure) -> Option<[f64; 4]> {
    let t_end = fig.series.iter().flat_map(|s| s.points.iter().map(|p| p[0])).fold(0.0, f64::max);
    let y_max = fig
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p[0] >= 0.04 * t_end && p[1].is_finite())
        .fold(0.0, |m: f64, p| m.max(p[1]));
    (t_end > 0.0 && y_max > 0.0).then_some([0.0, t_end, 0.0, 1.05 * y_max])
}

/// Ink of the legend's pattern key.
const KEY: [u8; 3] = [0x44, 0x44, 0x44];

/// The figure of `plot` for `kinds` in scenario `s`: per estimator the RMS total (solid,
/// 2 px), SVME part (dashed) and noise part (dotted), one legend entry per estimator
/// (its label) and a key of the three patterns.
pub fn error_figure(s: &Scenario, plot: ErrorPlot, kinds: &[EstimatorKind]) -> Figure {
    let (title, y_label) = plot.titles();
    let mut fig = Figure::new(title, "time t (s)", y_label);
    let rms = |v: f64| v.max(0.0).sqrt();
    for &kind in kinds {
        let curves = exact_curves(s, kind);
        let pts = &curves.points;
        let step = pts.len().div_ceil(MAX_CURVE_POINTS).max(1);
        let tail = pts.last().filter(|_| (pts.len() - 1) % step != 0);
        let (mut total, mut svme, mut noise) = (Vec::new(), Vec::new(), Vec::new());
        for p in pts.iter().step_by(step).chain(tail) {
            let (a, b) = plot.variances(p);
            total.push([p.t_s, rms(a + b)]);
            svme.push([p.t_s, rms(a)]);
            noise.push([p.t_s, rms(b)]);
        }
        let colour = estimator_colour(kind);
        let name = kind.label();
        fig.series.push(Series::line(name, colour, 2.0, Pattern::Solid, total));
        fig.series.push(Series::line(name, colour, 1.5, Pattern::Dashed, svme).hidden_from_legend());
        fig.series.push(Series::line(name, colour, 1.5, Pattern::Dotted, noise).hidden_from_legend());
    }
    fig.bounds = fitted_bounds(&fig);
    for (name, width, pattern) in
        [("total", 2.0, Pattern::Solid), ("SVME part", 1.5, Pattern::Dashed), ("noise part", 1.5, Pattern::Dotted)]
    {
        fig.series.push(Series::line(name, KEY, width, pattern, Vec::new()));
    }
    fig
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_velocity_figure_has_three_curves_per_estimator_and_total_is_the_root_sum() {
        let s = Scenario { sigma_n: 0.5, ..Scenario::default() };
        let kinds = [EstimatorKind::FixedSample, EstimatorKind::Kalman];
        let fig = error_figure(&s, ErrorPlot::Velocity, &kinds);
        assert_eq!(fig.series.len(), 3 * kinds.len() + 3);
        let names: Vec<&str> = fig.legend_entries().iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, [kinds[0].label(), kinds[1].label(), "total", "SVME part", "noise part"]);
        for k in 0..kinds.len() {
            let (t, a, b) = (&fig.series[3 * k], &fig.series[3 * k + 1], &fig.series[3 * k + 2]);
            assert!(!t.points.is_empty() && t.points.len() <= MAX_CURVE_POINTS + 1);
            for ((pt, pa), pb) in t.points.iter().zip(&a.points).zip(&b.points) {
                assert!((pt[1] - pa[1].hypot(pb[1])).abs() <= 1e-12 * pt[1].max(1.0));
            }
        }
        // Fitted as the app fits: from t = 0 and y = 0, the start's noise transient off the top.
        let [x0, x1, y0, y1] = fig.bounds.expect("bounds");
        assert_eq!((x0, y0), (0.0, 0.0));
        assert!(x1 >= s.t_max_s * 0.99 && y1 > 0.0 && y1 < fig.series[0].points[0][1]);
        for p in ErrorPlot::ALL {
            assert_eq!(ErrorPlot::from_name(p.name()), Some(p));
        }
    }
}
