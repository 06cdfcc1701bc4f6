//! One estimator's results computed a slice of samples at a time: the browser's recompute
//! (no threads there) steps it between frames, so that no frame waits for a whole
//! estimator (~35 ms for the costliest at 1 kHz × 60 s). Slices of any size give the same
//! bits as one pass ([`super::kind_results`] is this run to the end).

use super::{FADED_POINTS, KindResults, TrackEstimates, estimate_track, line_stride, measurements};
use crate::analysis::exact::{Collection, CurveStream, ErrorCurves};
use crate::estimate::EstimatorKind;
use crate::estimate::filter::{PausedRunner, TrackRunner};
use crate::model::track::Track;
use crate::model::{SampleShapes, Scenario};

/// A single-source estimator's curves, monitor and track estimates, part computed.
#[derive(Debug)]
pub struct KindInProgress {
    kind: EstimatorKind,
    stream: CurveStream,
    /// The tracks run through the events as they are computed; `None` for the fixed
    /// sample, which shows no events (its tracks are fitted at the end).
    runner: Option<PausedRunner>,
    /// Per track, the runner keeps every `keep_every`-th estimate: 1 for the highlighted
    /// (first) track, and for the faded ones the stride of their thinning to
    /// [`FADED_POINTS`] (what `TrackEstimates::thin_to` would leave of them), so that the
    /// estimates nobody draws are never stored.
    keep_every: Vec<usize>,
    collected: Collection,
    /// Every point is computed.
    points_done: bool,
    /// The fixed sample's tracks fitted so far, one a slice after its points.
    fitted: Vec<TrackEstimates>,
}

impl KindInProgress {
    /// `kind` in `s` (a single source), nothing computed yet, with `tracks` to run and
    /// `shapes` the scenario's [`SampleShapes`].
    pub fn new(s: &Scenario, kind: EstimatorKind, tracks: &[&Track], shapes: &SampleShapes) -> Self {
        let stream = CurveStream::monitored(s, kind).with_shapes(shapes);
        let streams = measurements(tracks);
        let n = s.n_samples();
        // The tracks are the scenario's, whole: each gives an estimate at every sample
        // from the second on, `n − 1` of them, which `thin_to` would thin by this stride.
        let faded = line_stride(n.saturating_sub(1), FADED_POINTS);
        let keep_every: Vec<usize> = (0..streams.len()).map(|i| if i == 0 { 1 } else { faded }).collect();
        let runner =
            stream.shows_events().then(|| TrackRunner::keeping_every(s.dt_s(), n, &streams, &keep_every).pause());
        let collected = stream.collection(kind);
        Self { kind, stream, runner, keep_every, collected, points_done: false, fitted: Vec::new() }
    }

    /// Computes at most `max_points` more points, or (the fixed sample, once its points
    /// are computed) fits the next track; `tracks` are the same as at the start. True
    /// when everything is computed.
    pub fn advance(&mut self, tracks: &[&Track], max_points: usize) -> bool {
        if !self.points_done {
            let streams = measurements(tracks);
            let mut runner = self.runner.take().map(|p| TrackRunner::resume(p, &streams));
            self.points_done = self.stream.collect_some(&mut runner, &mut self.collected, max_points);
            self.runner = runner.map(TrackRunner::pause);
            // A recursive filter ran its tracks with its points.
            return self.points_done && self.runner.is_some();
        }
        if self.runner.is_none()
            && let Some(tr) = tracks.get(self.fitted.len())
        {
            self.fitted.push(estimate_track(self.kind, None, tr));
        }
        self.runner.is_some() || self.fitted.len() >= tracks.len()
    }

    /// The results, once [`advance`](Self::advance) has said everything is computed.
    pub fn finish(self, tracks: &[&Track]) -> KindResults {
        let Self { kind, runner, keep_every, collected: Collection { points, cond }, mut fitted, .. } = self;
        let estimates = match runner {
            Some(r) => r
                .finish()
                .into_iter()
                .zip(keep_every)
                .map(|(values, every)| TrackEstimates { kind, values, every })
                .collect(),
            None => {
                // Any track not fitted yet (none when `advance` said so).
                let rest = tracks.get(fitted.len()..).unwrap_or_default();
                fitted.extend(rest.iter().map(|tr| estimate_track(kind, None, tr)));
                fitted
            }
        };
        // A single source: its part is the curve's SVME part.
        (ErrorCurves { kind, points }, cond, estimates, Vec::new())
    }
}
