//! A recompute too large for a frame, done in the background: on a worker thread on
//! native, a few thousand samples of one estimator a slice in the browser
//! ([`super::results::SLICE_POINTS`]). Meanwhile the last results stay on screen, marked
//! as updating, and every frame stays short.

use super::background::{Job, Runner};
use super::results::{Cores, Partial, Results, computed_kinds, live_scenario};
use super::settings::Settings;

/// Most sample × estimator steps (each source counted) a recompute does within the frame:
/// about 12 ms on one core here (the 1 kHz recompute, 300,000 steps, takes 71–75 ms).
/// A larger one goes to the background.
pub const FRAME_STEPS: usize = 50_000;

/// The sample × estimator steps of the recompute of `settings`: every sample (main and
/// calibration) of every source, for each estimator that is computed (a copy of another
/// costs nothing).
pub fn steps(settings: &Settings) -> usize {
    let (s, _) = live_scenario(settings);
    // A float-to-integer cast saturates: a huge product cannot wrap.
    let calibration = s.estimators.calibration.map_or(0, |c| (c.rate_hz * s.t_max_s) as usize);
    s.n_samples()
        .saturating_add(calibration)
        .saturating_mul(computed_kinds(&s, &settings.enabled_kinds()).len())
        .saturating_mul(s.n_sources().max(1))
}

/// Whether the recompute of `settings` is done within the frame ([`FRAME_STEPS`]).
pub fn fits_frame(settings: &Settings) -> bool {
    steps(settings) <= FRAME_STEPS
}

/// The recompute of some settings as background work.
pub struct RecomputeJob {
    settings: Settings,
    /// Its estimators to compute (copies of another not counted).
    estimators: usize,
    /// `None` until the first slice (the tracks are simulated there, not in the frame
    /// that starts the job).
    partial: Option<Partial>,
}

impl RecomputeJob {
    /// The recompute of `settings` (the same results as [`super::results::compute`]).
    pub fn new(settings: &Settings) -> Self {
        let (s, _) = live_scenario(settings);
        let estimators = computed_kinds(&s, &settings.enabled_kinds()).len();
        Self { settings: settings.clone(), estimators, partial: None }
    }

    fn partial(&mut self) -> &mut Partial {
        self.partial.get_or_insert_with(|| Partial::new(&self.settings))
    }
}

impl Job for RecomputeJob {
    type Output = Results;

    /// The tracks, then each estimator (an estimator takes one slice or more).
    fn total(&self) -> usize {
        1 + self.estimators
    }

    fn done(&self) -> usize {
        self.partial.as_ref().map_or(0, |p| 1 + p.progress().0)
    }

    fn is_done(&self) -> bool {
        self.partial.as_ref().is_some_and(Partial::is_done)
    }

    fn step(&mut self) {
        match &mut self.partial {
            None => {
                self.partial();
            }
            Some(p) => p.step(),
        }
    }

    fn run_all(&mut self, progress: &mut dyn FnMut(usize) -> bool) -> bool {
        self.partial();
        if !progress(1) {
            return false;
        }
        let total = self.total();
        // The frames keep a core of their own: on two cores a recompute on both made a
        // drag's frames wait (the longest 49–118 ms against 26–29 ms, at 1 kHz × 60 s).
        self.partial().run_all(Cores::BesideFrames);
        progress(total)
    }

    fn output(self) -> Results {
        let Self { settings, partial, .. } = self;
        partial.unwrap_or_else(|| Partial::new(&settings)).finish()
    }
}

/// A recompute in progress.
pub type RecomputeRunner = Runner<RecomputeJob>;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::results::compute_on;
    use crate::estimate::EstimatorSet;

    /// However it is stepped, the job gives the results of the recompute in the frame.
    #[test]
    fn the_job_gives_the_frame_results() {
        let mut settings = Settings { enabled: EstimatorSet::ALL, ..Settings::default() };
        settings.scenario.rate_hz = 30.0;
        settings.scenario.sigma_n = 0.3;
        let want = compute_on(&settings, Cores::One);
        let mut stepped = RecomputeJob::new(&settings);
        // Six estimators, the Kalman filter at q = 0 a copy of the growing-memory one.
        assert_eq!(stepped.total(), 1 + 5);
        // The first slice sets up, then one simulates each track, then each estimator
        // (of fewer samples than a slice) takes one, and the fixed sample one more for
        // each track it fits.
        let mut slices = 0;
        while !stepped.is_done() {
            assert!(stepped.done() <= stepped.total());
            stepped.step();
            slices += 1;
        }
        assert_eq!(stepped.done(), stepped.total());
        let tracks = 1 + crate::app::results::FADED_TRACKS;
        assert_eq!(slices, 1 + tracks + 5 + tracks);
        let mut whole = RecomputeJob::new(&settings);
        assert!(whole.run_all(&mut |_| true));
        for got in [stepped.output(), whole.output()] {
            assert_eq!(got.curves.len(), want.curves.len());
            for (a, b) in got.curves.iter().zip(&want.curves) {
                assert_eq!((a.kind, &a.points), (b.kind, &b.points));
            }
            for (a, b) in got.conditioning.iter().zip(&want.conditioning) {
                assert_eq!((&a.sensitivity, &a.summary), (&b.sensitivity, &b.summary));
            }
            let values = |r: &Results| -> Vec<Vec<[f64; 2]>> {
                r.estimates.iter().chain(r.faded.iter().flatten()).map(|e| e.values.clone()).collect()
            };
            assert_eq!(values(&got), values(&want));
            assert_eq!((&got.track.z, &got.scenario), (&want.track.z, &want.scenario));
            assert_eq!(got.notices, want.notices);
        }
    }

    /// The steps count what is computed: the samples of every source and calibration, for
    /// each estimator not a copy of another.
    #[test]
    fn the_steps_count_what_is_computed() {
        let mut settings = Settings { enabled: EstimatorSet::ALL, ..Settings::default() };
        settings.scenario.rate_hz = 10.0;
        settings.scenario.t_max_s = 60.0;
        let n = settings.scenario.n_samples();
        assert_eq!(n, 601);
        assert_eq!(steps(&settings), 5 * n);
        settings.scenario.estimators.q = 1e-3;
        assert_eq!(steps(&settings), 6 * n);
        settings.scenario.estimators.calibration = Some(crate::model::Calibration { rate_hz: 0.5, sigma: 0.1 });
        assert_eq!(steps(&settings), 6 * (n + 30));
        settings.scenario.rate_hz = 1000.0;
        assert!(!fits_frame(&settings));
        assert!(fits_frame(&Settings::default()));
    }
}
