//! Everything the views draw, computed from the settings when a parameter changes
//! (never inside drawing code). No egui here.

use web_time::Instant;

use super::settings::Settings;
use crate::analysis::closed_form::{self, ClosedForm};
use crate::analysis::exact::{ErrorCurves, exact_curves_with};
use crate::analysis::monte_carlo::McResult;
use crate::estimate::filter::FilterDesign;
use crate::estimate::{EstimatorKind, fixed_sample};
use crate::model::track::{Track, simulate};
use crate::model::{Scenario, SvmeModel};

/// Most samples the live views compute; beyond it the rate is reduced, with a notice.
pub const LIVE_MAX_SAMPLES: usize = 100_000;
/// Most Monte Carlo run × sample steps computed in the same frame; more goes to the background.
pub const SYNC_MC_STEPS: f64 = 400_000.0;
/// Most Monte Carlo run × sample steps the app starts at all.
pub const APP_MAX_MC_STEPS: f64 = 2.0e9;
/// Faded Monte Carlo tracks drawn in the tracks view.
pub const FADED_TRACKS: usize = 8;
/// Points of the paper's continuous curve.
const CLOSED_POINTS: usize = 400;

/// An estimator's estimates along one track: `[U, U̇]` from sample 1 on.
#[derive(Clone, Debug)]
pub struct TrackEstimates {
    /// The estimator.
    pub kind: EstimatorKind,
    /// `[U, U̇]` after each sample from the second.
    pub values: Vec<[f64; 2]>,
}

/// Results for the current settings.
#[derive(Clone, Debug)]
pub struct Results {
    /// The scenario as computed (after any cap).
    pub scenario: Scenario,
    /// Exact curves of each enabled estimator.
    pub curves: Vec<ErrorCurves>,
    /// The paper's continuous curve (fixed sample), where a closed form exists.
    pub closed: Vec<(f64, ClosedForm)>,
    /// The highlighted run.
    pub track: Track,
    /// Each enabled estimator on the highlighted run.
    pub estimates: Vec<TrackEstimates>,
    /// Faded Monte Carlo tracks: position estimates of each enabled estimator.
    pub faded: Vec<Vec<TrackEstimates>>,
    /// Monte Carlo results computed in the same frame (small runs), else `None`.
    pub mc: Option<Vec<McResult>>,
    /// Time the computation took, ms.
    pub compute_ms: f64,
    /// Caps applied, for the status bar.
    pub notices: Vec<String>,
}

/// The scenario the live views use: the settings' one, with the rate capped so that
/// the track has at most [`LIVE_MAX_SAMPLES`] samples.
pub fn live_scenario(settings: &Settings) -> (Scenario, Option<String>) {
    let mut s = settings.scenario.clone();
    if s.n_samples() > LIVE_MAX_SAMPLES {
        let rate = ((LIVE_MAX_SAMPLES - 1) as f64 / s.t_max_s).max(1e-3);
        let note = format!(
            "{:.4} Hz × {:.0} s would be {} samples: live views use {:.4} Hz (CLI computes any size)",
            s.rate_hz,
            s.t_max_s,
            s.n_samples(),
            rate
        );
        s.rate_hz = rate;
        return (s, Some(note));
    }
    (s, None)
}

/// Runs an estimator (its gains computed once: `design`, `None` for the fixed sample) on one track.
pub fn estimate_track(kind: EstimatorKind, design: Option<&FilterDesign>, tr: &Track) -> TrackEstimates {
    let values = match design {
        Some(d) => d.run(&tr.z, &tr.z_cal),
        None => fixed_sample::run(&tr.t_s, &tr.z),
    };
    TrackEstimates { kind, values }
}

/// The paper's continuous fixed-sample curve for this SVME model, if it has one.
pub fn closed_form_of(svme: SvmeModel) -> Option<fn(f64, f64) -> ClosedForm> {
    match svme {
        SvmeModel::Sine => Some(closed_form::sine_corrected),
        SvmeModel::Linear => Some(closed_form::linear_corrected),
        SvmeModel::Constant => Some(closed_form::constant),
        SvmeModel::GaussMarkov => None,
    }
}

/// Run × sample steps of a Monte Carlo of the enabled estimators.
pub fn mc_steps(s: &Scenario, settings: &Settings) -> f64 {
    settings.mc_runs as f64 * s.n_samples() as f64 * settings.enabled_kinds().len() as f64
}

/// Computes everything but a large Monte Carlo.
pub fn compute(settings: &Settings) -> Results {
    let start = Instant::now();
    let (s, note) = live_scenario(settings);
    let mut notices: Vec<String> = note.into_iter().collect();
    let kinds = settings.enabled_kinds();

    let closed = closed_form_of(s.svme)
        .map(|f| {
            (1..=CLOSED_POINTS)
                .map(|j| {
                    let t = s.t_max_s * j as f64 / CLOSED_POINTS as f64;
                    (t, f(t, s.tn_s))
                })
                .collect()
        })
        .unwrap_or_default();
    let designs: Vec<(EstimatorKind, Option<FilterDesign>)> =
        kinds.iter().map(|&k| (k, FilterDesign::new(&s, k))).collect();
    // One gain schedule per estimator, for the exact curves and every track.
    let curves = designs.iter().map(|(k, d)| exact_curves_with(&s, *k, d.as_ref())).collect();
    let track = simulate(&s, settings.highlighted_run);
    let estimates = designs.iter().map(|(k, d)| estimate_track(*k, d.as_ref(), &track)).collect();
    let faded = (1..=FADED_TRACKS as u64)
        .map(|r| {
            let tr = simulate(&s, settings.highlighted_run.wrapping_add(r));
            designs.iter().map(|(k, d)| estimate_track(*k, d.as_ref(), &tr)).collect()
        })
        .collect();
    let steps = mc_steps(&s, settings);
    let mc = if settings.mc_runs > 0 && steps <= SYNC_MC_STEPS {
        let every = (s.n_samples() / 400).max(1);
        let res: Option<Vec<McResult>> = kinds
            .iter()
            .map(|&k| crate::analysis::monte_carlo::McJob::new(&s, k, settings.mc_runs, every).ok())
            .map(|job| {
                job.map(|mut j| {
                    j.step(usize::MAX);
                    j.result()
                })
            })
            .collect();
        res
    } else {
        None
    };
    if steps > APP_MAX_MC_STEPS {
        notices.push(format!(
            "Monte Carlo capped: {} runs × {} samples × {} estimators exceeds {:.0e} steps; runs reduced to {}",
            settings.mc_runs,
            s.n_samples(),
            kinds.len(),
            APP_MAX_MC_STEPS,
            capped_runs(&s, settings)
        ));
    }
    Results {
        scenario: s,
        curves,
        closed,
        track,
        estimates,
        faded,
        mc,
        compute_ms: start.elapsed().as_secs_f64() * 1e3,
        notices,
    }
}

/// Runs the app will actually do: the setting, capped by [`APP_MAX_MC_STEPS`].
pub fn capped_runs(s: &Scenario, settings: &Settings) -> usize {
    let per_run = s.n_samples() as f64 * settings.enabled_kinds().len().max(1) as f64;
    let cap = (APP_MAX_MC_STEPS / per_run).floor().max(1.0) as usize;
    settings.mc_runs.min(cap)
}
