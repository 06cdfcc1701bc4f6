//! The tracks view's state: plot-ready series of the highlighted run, the faded Monte
//! Carlo tracks and the error bands, rebuilt only when the results change; and the
//! playing cursor.

use egui_plot::PlotPoint;

use crate::app::results::{Results, TrackEstimates};
use crate::app::style;
use crate::estimate::EstimatorKind;

/// Most points of a plotted line: the points the faded tracks are held at.
const MAX_LINE_POINTS: usize = crate::app::results::FADED_POINTS;

/// Every `stride(n)`-th of `n` points keeps a line under [`MAX_LINE_POINTS`].
fn stride(n: usize) -> usize {
    crate::app::results::line_stride(n, MAX_LINE_POINTS)
}

/// One estimator on the highlighted run.
#[derive(Clone, Debug, Default)]
pub struct EstimateSeries {
    /// The estimator.
    pub kind: Option<EstimatorKind>,
    /// `[t, Û]` (decimated), with the sample index of each point, for drawing up to the cursor.
    pub positions: Vec<PlotPoint>,
    /// Sample index of each point of `positions`.
    pub samples: Vec<usize>,
    /// Where its markers go along `positions` (drawn up to the cursor).
    pub position_markers: Vec<PlotPoint>,
    /// Where its markers go along `errors`.
    pub error_markers: Vec<PlotPoint>,
    /// Position error `Û − U` (decimated), u.
    pub errors: Vec<PlotPoint>,
    /// Time axis of the bands, s.
    pub band_t: Vec<f64>,
    /// ±1σ of the exact total covariance, u.
    pub sd1: [Vec<f64>; 2],
    /// ±2σ.
    pub sd2: [Vec<f64>; 2],
}

/// Series of the tracks view.
#[derive(Clone, Debug, Default)]
pub struct TrackSeries {
    /// True coordinate.
    pub truth: Vec<PlotPoint>,
    /// Truth + SVME.
    pub biased: Vec<PlotPoint>,
    /// Measurements (decimated).
    pub measurements: Vec<PlotPoint>,
    /// SVME alone (for the error plot).
    pub svme: Vec<PlotPoint>,
    /// Each enabled estimator on the highlighted run.
    pub estimates: Vec<EstimateSeries>,
    /// Faded Monte Carlo tracks: `(estimator, [t, Û])`.
    pub faded: Vec<(EstimatorKind, Vec<PlotPoint>)>,
}

/// `[t, Û]` of an estimator's run (decimated), with each point's sample index. A faded
/// track held thinned ([`TrackEstimates::thin_to`]) gives the points of its whole run.
fn positions(t_s: &[f64], est: &TrackEstimates) -> (Vec<PlotPoint>, Vec<usize>) {
    let step = stride(est.values.len());
    est.values
        .iter()
        .enumerate()
        .step_by(step)
        .filter_map(|(i, v)| {
            let k = est.sample_of(i);
            Some((PlotPoint::new(*t_s.get(k)?, v[0]), k))
        })
        .unzip()
}

/// The sample at or before the cursor (estimates exist from sample 1); a cursor past a
/// shortened track reads at its end.
pub fn cursor_sample(results: &Results, cursor_s: f64) -> usize {
    let n = results.track.t_s.len();
    let t_end = results.track.t_s.last().copied().unwrap_or(0.0);
    let cursor_s = cursor_s.clamp(0.0, t_end);
    ((cursor_s * results.scenario.rate_hz + 1e-9).floor() as usize).clamp(1, n.saturating_sub(1).max(1))
}

/// Builds the series of the results' highlighted run.
pub fn track_series(results: &Results) -> TrackSeries {
    let tr = &results.track;
    let step = stride(tr.t_s.len());
    let mut ts = TrackSeries::default();
    for i in (0..tr.t_s.len()).step_by(step) {
        let t = tr.t_s[i];
        ts.truth.push(PlotPoint::new(t, tr.truth[i]));
        ts.biased.push(PlotPoint::new(t, tr.truth[i] + tr.svme[i]));
        ts.svme.push(PlotPoint::new(t, tr.svme[i]));
        ts.measurements.push(PlotPoint::new(t, tr.z[i]));
    }
    for (est, curves) in results.estimates.iter().zip(&results.curves) {
        let (pos, samples) = positions(&tr.t_s, est);
        let mut e = EstimateSeries { kind: Some(est.kind), positions: pos, samples, ..EstimateSeries::default() };
        let step = stride(curves.points.len());
        for p in curves.points.iter().step_by(step) {
            let sd = p.total_psin().p11.max(0.0).sqrt();
            e.band_t.push(p.t_s);
            e.sd1[0].push(-sd);
            e.sd1[1].push(sd);
            e.sd2[0].push(-2.0 * sd);
            e.sd2[1].push(2.0 * sd);
        }
        let step = stride(est.values.len());
        e.errors = est
            .values
            .iter()
            .enumerate()
            .step_by(step)
            .filter_map(|(i, v)| {
                let k = est.sample_of(i);
                Some(PlotPoint::new(*tr.t_s.get(k)?, v[0] - tr.truth.get(k)?))
            })
            .collect();
        e.position_markers = style::marker_points(est.kind, &e.positions);
        e.error_markers = style::marker_points(est.kind, &e.errors);
        ts.estimates.push(e);
    }
    for faded in &results.faded {
        for est in faded {
            ts.faded.push((est.kind, positions(&tr.t_s, est).0));
        }
    }
    ts
}

/// The tracks view's state.
#[derive(Default)]
pub struct TracksState {
    /// The plotted series.
    pub series: TrackSeries,
    /// The cursor is playing forward.
    pub playing: bool,
    /// Results generation the series are of.
    built_for: Option<u64>,
    /// Counts rebuilds: the plots refit when it changes.
    generation: u64,
}

impl TracksState {
    /// Rebuilds the series when the results changed (`results_generation` counts them).
    pub fn update(&mut self, results: &Results, results_generation: u64) {
        if self.built_for != Some(results_generation) {
            self.series = track_series(results);
            self.built_for = Some(results_generation);
            self.generation += 1;
        }
    }

    /// Counts the series built (the plots refit when it changes).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Moves a playing cursor by `dt_s` (the whole track in 12 s); returns the new cursor,
    /// and stops at the end.
    pub fn advance(&mut self, cursor_s: f64, dt_s: f64, t_end_s: f64) -> f64 {
        if !self.playing {
            return cursor_s;
        }
        let next = (cursor_s + dt_s * t_end_s / 12.0).min(t_end_s);
        if next >= t_end_s {
            self.playing = false;
        }
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::results::{FADED_POINTS, compute, estimate_track};
    use crate::app::settings::Settings;
    use crate::estimate::EstimatorSet;
    use crate::estimate::filter::FilterDesign;
    use crate::model::SampleShapes;
    use crate::model::track::{TrackShapes, simulate_with};

    /// A faded track is held thinned, yet the tracks view draws it as it would the whole
    /// run: the same points as the estimates at every sample, computed again on the same
    /// run; each value held is the whole run's at its sample. Tracks longer and shorter
    /// than the line limit, every estimator (the Kalman filter at q = 0 a copy).
    #[test]
    fn faded_tracks_held_thinned_draw_their_whole_runs() {
        for (rate_hz, t_max_s) in [(100.0, 60.0), (7.0, 60.0), (1000.0, 13.7)] {
            let mut settings = Settings { enabled: EstimatorSet::ALL, ..Settings::default() };
            settings.scenario.rate_hz = rate_hz;
            settings.scenario.t_max_s = t_max_s;
            settings.scenario.sigma_n = 0.3;
            settings.highlighted_run = 5;
            let results = compute(&settings);
            let s = &results.scenario;
            let n = results.track.t_s.len();
            assert_eq!(n, s.n_samples());
            let shapes = SampleShapes::of(s);
            let series = track_series(&results);
            assert_eq!(series.faded.len(), results.faded.iter().map(Vec::len).sum::<usize>());
            let mut drawn = series.faded.iter();
            for (f, faded) in results.faded.iter().enumerate() {
                let track = simulate_with(s, 6 + f as u64, TrackShapes::with_first(s, shapes.clone()));
                assert_eq!(track.t_s, results.track.t_s);
                assert_eq!(faded.len(), results.curves.len());
                for est in faded {
                    let full = estimate_track(est.kind, FilterDesign::new(s, est.kind).as_ref(), &track);
                    assert_eq!(full.values.len(), n - 1);
                    assert!(est.values.len() <= FADED_POINTS, "{} held at {rate_hz} Hz", est.values.len());
                    assert_eq!(est.every, (n - 1).div_ceil(FADED_POINTS));
                    for k in 1..n {
                        match est.at_sample(k) {
                            Some(v) => assert_eq!(v, full.values[k - 1], "{:?} sample {k}", est.kind),
                            None => assert_ne!((k - 1) % est.every, 0, "{:?} sample {k} dropped", est.kind),
                        }
                    }
                    let (want, _) = positions(&results.track.t_s, &full);
                    let (kind, got) = drawn.next().expect("a drawn line per estimator and track");
                    assert_eq!(*kind, est.kind);
                    assert_eq!(got, &want, "{:?} at {rate_hz} Hz", est.kind);
                }
            }
        }
    }
}
