//! The headless commands as functions over resolved settings: what `svme-lab curves|mc|
//! sweep|plan` compute and what the Python package returns, with the CLI's messages.

use super::Study;
use super::flags::{Origin, Resolved, estimator_flag, flag_of, named};
use crate::analysis::closed_form::{self, ClosedForm};
use crate::analysis::monte_carlo::{MAX_OUTPUTS, McJob, output_count};
use crate::analysis::sweep::{Metric, SweepAxis, SweepError, SweepSpec};
use crate::analysis::table::{self, Table};
use crate::estimate::EstimatorKind;
use crate::model::{Scenario, SvmeModel};
use crate::radar::plan::{Plan, ellipse, plan};

/// Most rows of a closed-form curve.
pub const MAX_POINTS: usize = 1_000_000;

/// The method names of `curves`, for messages.
const METHODS: &str = "continuous, printed, ls, recursive, memory, kalman, augmented, consider";

/// What `curves --method` computes.
#[derive(Clone, Copy, Debug)]
pub enum CurvesMethod {
    /// A closed form, sampled at `points` times.
    Closed(fn(f64, f64) -> ClosedForm),
    /// The exact discrete curves of an estimator.
    Exact(EstimatorKind),
}

/// Parses `--method` for a scenario's SVME model.
pub fn curves_method(method: &str, svme: SvmeModel) -> Result<CurvesMethod, String> {
    let closed: Option<fn(f64, f64) -> ClosedForm> = match (method, svme) {
        ("continuous", SvmeModel::Sine) => Some(closed_form::sine_corrected),
        ("printed", SvmeModel::Sine) => Some(closed_form::sine_printed),
        ("continuous", SvmeModel::Linear) => Some(closed_form::linear_corrected),
        ("printed", SvmeModel::Linear) => Some(closed_form::linear_printed),
        ("continuous" | "printed", SvmeModel::Constant) => Some(closed_form::constant),
        ("continuous" | "printed", SvmeModel::GaussMarkov) => {
            return Err(
                "--method continuous|printed: closed forms exist for --shape sine, linear and constant only".to_owned()
            );
        }
        _ => None,
    };
    match closed {
        Some(f) => Ok(CurvesMethod::Closed(f)),
        None => super::names::estimator_from_name(method)
            .map(CurvesMethod::Exact)
            .ok_or_else(|| format!("--method '{method}' is unknown: one of {METHODS}")),
    }
}

/// The `curves` table: a closed form at `points` times, or every `every`-th sample of the
/// exact curves of an estimator.
pub fn curves(s: &Scenario, method: &str, points: usize, every: usize) -> Result<Table, String> {
    match curves_method(method, s.svme)? {
        CurvesMethod::Closed(f) => {
            if points == 0 || points > MAX_POINTS {
                return Err(format!("--points = {points}: must be between 1 and 1,000,000"));
            }
            Ok(table::closed_form_table(s, f, points))
        }
        CurvesMethod::Exact(kind) => {
            if every == 0 {
                return Err("--every = 0: must be a whole number ≥ 1".to_owned());
            }
            Ok(table::monitored_curves_table(s, kind, every).0)
        }
    }
}

/// A Monte Carlo job: `runs` (given, or the study's, or 1000) runs of `estimator`.
pub fn mc_job(
    s: &Scenario,
    estimator: &str,
    runs: Option<usize>,
    every: usize,
    study: Option<&Study>,
) -> Result<McJob, String> {
    let kind = estimator_flag(estimator, "--estimator")?;
    let runs_origin = match (runs.is_some(), study.is_some()) {
        (true, _) => Origin::Given,
        (false, true) => Origin::File,
        (false, false) => Origin::Default,
    };
    let runs = runs.unwrap_or_else(|| study.map_or(super::McSettings::default().runs, |st| st.mc.runs));
    McJob::new(s, kind, runs, every).map_err(|e| {
        let name = if e.field == "runs" { named("--runs", runs_origin) } else { flag_of(e.field).to_owned() };
        let fits = if e.field == "every" {
            // The smallest --every whose rows fit.
            let n = s.n_samples();
            let mut k = (n.saturating_sub(2) / MAX_OUTPUTS).max(1);
            while output_count(n, k) > MAX_OUTPUTS {
                k += 1;
            }
            format!(" (this track has {n} samples: --every {k} or more fits)")
        } else {
            String::new()
        };
        format!("{name} = {}: {}{fits}", e.value, e.range)
    })
}

/// The sweep flags; `None` is a flag not given (taken from the study, or the defaults).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepFlags {
    /// `--x`, `name:lo..hi:lin|log:n`.
    pub x: Option<String>,
    /// `--y`.
    pub y: Option<String>,
    /// `--metric`.
    pub metric: Option<String>,
    /// `--estimator`.
    pub estimator: Option<String>,
}

fn axis(flag: &str, text: &str) -> Result<SweepAxis, String> {
    SweepAxis::parse(text).map_err(|e| match e {
        SweepError::Axis { problem, .. } => format!("{flag} '{text}': {problem}"),
        other => format!("{flag}: {other}"),
    })
}

/// The `budget` of a resolved scenario: `estimators` by name (`--estimator`, repeatable;
/// none: the study's estimators, or all), at `t_s` (`--t`; `None`: the last sample).
pub fn budget(
    s: &Scenario,
    estimators: &[String],
    t_s: Option<f64>,
    study: Option<&Study>,
) -> Result<crate::analysis::budget::Budget, String> {
    let kinds: Vec<EstimatorKind> = if estimators.is_empty() {
        study.map_or_else(|| EstimatorKind::ALL.to_vec(), |st| st.estimators.clone())
    } else {
        estimators.iter().map(|name| estimator_flag(name, "--estimator")).collect::<Result<_, _>>()?
    };
    crate::analysis::budget::budget(s, &kinds, t_s).map_err(|e| {
        let name = if e.field == "t" { "--t".to_owned() } else { flag_of(e.field).to_owned() };
        format!("{name} = {}: {}", e.value, e.range)
    })
}

/// Parses `--metric`: a fixed metric's name, or `share_pos:S` / `share_vel:S` with `S` a
/// source's index (0 is the first) or name.
pub fn metric_flag(name: &str, s: &Scenario) -> Result<Metric, String> {
    if let Some(m) = Metric::from_name(name) {
        return Ok(m);
    }
    if let Some((head, source)) = name.split_once(':')
        && matches!(head, "share_pos" | "share_vel")
    {
        let names: Vec<String> = s.sources().into_iter().map(|src| src.name).collect();
        let Some(i) = names.iter().position(|n| n == source) else {
            return Err(format!(
                "--metric '{name}': no source '{source}': give its index (0 … {}) or one of its names: {}",
                names.len() - 1,
                names.join(", ")
            ));
        };
        let i = u16::try_from(i).unwrap_or(u16::MAX);
        return Ok(if head == "share_pos" { Metric::SourceSharePos(i) } else { Metric::SourceShareVel(i) });
    }
    let names = Metric::ALL.map(Metric::name).join(", ");
    Err(format!("--metric '{name}' is unknown: one of {names}, share_pos:S, share_vel:S (S a source's index or name)"))
}

/// The sweep these flags describe over a resolved scenario, validated at every grid point.
pub fn sweep_spec(base: &Resolved, f: &SweepFlags, study: Option<&Study>) -> Result<SweepSpec, String> {
    let defaults = study.map_or_else(super::SweepSettings::default, |st| st.sweep.clone());
    let x = f.x.as_deref().map_or(Ok(defaults.x), |t| axis("--x", t))?;
    let y = f.y.as_deref().map_or(Ok(defaults.y), |t| axis("--y", t))?;
    let metric = match &f.metric {
        Some(name) => metric_flag(name, &base.scenario)?,
        None => defaults.metric,
    };
    if let Some(i) = metric.source_index()
        && i >= base.scenario.n_sources()
    {
        let n = base.scenario.n_sources();
        return Err(format!(
            "--metric '{}': source {i} does not exist: the scenario has {n} source{} (0 … {})",
            metric.spec(),
            if n == 1 { "" } else { "s" },
            n - 1
        ));
    }
    let estimator = match &f.estimator {
        Some(name) => estimator_flag(name, "--estimator")?,
        None => defaults.estimator,
    };
    let spec =
        SweepSpec { base: base.scenario.clone(), x, y, metric, estimator, t_max_follows_tn: base.t_max_follows_tn };
    spec.validate().map_err(|e| match e {
        SweepError::Axis { axis, problem } => {
            let flag = match axis.as_str() {
                "x" => "--x",
                "y" => "--y",
                _ => "--x × --y",
            };
            format!("{flag}: {problem}")
        }
        SweepError::Cell { at, error } => {
            format!("sweep point {at}: {} = {}: {}", flag_of(error.field), error.value, error.range)
        }
    })?;
    Ok(spec)
}

/// The values of grid rows `rows` (y indices) of a sweep, x fastest: the same numbers as
/// the whole sweep's, for splitting a sweep over processes or machines.
pub fn sweep_rows(spec: &SweepSpec, rows: std::ops::Range<usize>) -> Vec<f64> {
    let (xs, ys) = (spec.x.values(), spec.y.values());
    let rows = rows.start.min(ys.len())..rows.end.min(ys.len());
    ys[rows].iter().flat_map(|&y| xs.iter().map(move |&x| (x, y))).map(|(x, y)| spec.value_at(x, y)).collect()
}

/// The plan as named series of points (`series,t,x_m,y_m` rows, in the CSV's order).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlanSeries {
    /// `(name, t_s, points)` per series: the times (s) and east/north coordinates (m).
    pub series: Vec<(String, Vec<f64>, Vec<[f64; 2]>)>,
}

impl PlanSeries {
    /// As the `plan` CSV.
    pub fn to_csv(&self) -> String {
        let mut text = String::from(crate::analysis::csv::PLAN_HEADER);
        text.push('\n');
        for (name, t, pts) in &self.series {
            for (tt, q) in t.iter().zip(pts) {
                text.push_str(&format!("{name},{tt},{},{}\n", q[0], q[1]));
            }
        }
        text
    }
}

/// Computes the plan of a resolved request, as its series.
pub fn plan_series(req: &super::flags::PlanRequest) -> PlanSeries {
    let mut kinds = vec![EstimatorKind::FixedSample, EstimatorKind::Recursive];
    if !kinds.contains(&req.estimator) {
        kinds.push(req.estimator);
    }
    let p: Plan = plan(&req.scenario, &kinds, req.estimator, req.cursor_s, req.tracks, req.runs);
    let mut out = PlanSeries::default();
    let mut add = |name: &str, t: Vec<f64>, pts: &[[f64; 2]]| {
        let n = t.len().min(pts.len());
        out.series.push((name.to_owned(), t[..n].to_vec(), pts[..n].to_vec()));
    };
    add("truth", p.t_s.clone(), &p.truth);
    add("plots", p.t_s.clone(), &p.plots);
    let later: Vec<f64> = p.t_s.iter().skip(1).copied().collect();
    for (k, track) in &p.tracks {
        add(&format!("estimate_{}", k.name()), later.clone(), track);
    }
    for (i, track) in p.faded.iter().enumerate() {
        add(&format!("mc_track_{}", i + 1), later.clone(), track);
    }
    let e = &p.ellipse;
    add("centre", vec![e.t_s], &[e.centre]);
    add("truth_at_cursor", vec![e.t_s], &[e.truth]);
    for (name, cov, k) in [
        ("ellipse_total_1sigma", &e.total, 1.0),
        ("ellipse_total_2sigma", &e.total, 2.0),
        ("ellipse_svme_1sigma", &e.svme, 1.0),
        ("ellipse_svme_2sigma", &e.svme, 2.0),
        ("ellipse_noise_1sigma", &e.noise, 1.0),
        ("ellipse_noise_2sigma", &e.noise, 2.0),
    ] {
        let pts = ellipse(e.centre, cov, k, 72);
        add(name, vec![e.t_s; pts.len()], &pts);
    }
    add("mc_scatter", vec![e.t_s; p.scatter.len()], &p.scatter);
    out
}

/// Reads a study (or plain scenario) file; the message names the file and the field.
pub fn read_study(path: &std::path::Path) -> Result<Study, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("--scenario '{}': cannot read the file: {e}", path.display()))?;
    Study::from_json(&text).map_err(|e| format!("--scenario '{}': {e}", path.display()))
}

/// The `mc` table (with its `reliable` column) and the monitor, for its warning.
pub fn mc_table(
    s: &Scenario,
    result: &crate::analysis::monte_carlo::McResult,
) -> (Table, crate::analysis::conditioning::CurvesMonitor) {
    table::monitored_mc_table(s, result)
}

/// The estimators a sweep's values come from: the plain Kalman and the bias-augmented
/// filter for the comparison metrics, else the sweep's own.
pub fn sweep_estimators(spec: &SweepSpec) -> Vec<crate::estimate::EstimatorKind> {
    use crate::estimate::EstimatorKind;
    if spec.metric.is_comparison() {
        vec![EstimatorKind::Kalman, EstimatorKind::Augmented]
    } else {
        vec![spec.estimator]
    }
}

/// Whether each sweep cell (x fastest) is reliable: its scenario is invalid (`NaN`, nothing
/// to decide) or the monitor finds the end point of every estimator the value comes from
/// ([`sweep_estimators`]) not decided by rounding.
///
/// Cells with the same samples of a sine SVME (a column along σ_n, say) read its shape
/// from one table, sampled once ([`conditioning::end_sensitivity_with`]: the same values).
pub fn sweep_reliable(spec: &SweepSpec, r: &crate::analysis::sweep::SweepResult, parallel: bool) -> Vec<bool> {
    use crate::analysis::conditioning;
    use crate::model::SampleShapes;
    let cells: Vec<(f64, f64)> = r.ys.iter().flat_map(|&y| r.xs.iter().map(move |&x| (x, y))).collect();
    let kinds = sweep_estimators(spec);
    let (tables, table_of) = shared_shapes(cells.iter().map(|&(x, y)| spec.scenario_at(x, y)));
    let flag = |(&(x, y), table): (&(f64, f64), &Option<usize>)| {
        let sc = spec.scenario_at(x, y);
        let shapes: Option<&SampleShapes> = table.and_then(|t| tables.get(t));
        sc.validate().is_err()
            || kinds.iter().all(|&k| conditioning::is_reliable(conditioning::end_sensitivity_with(&sc, k, shapes)))
    };
    #[cfg(not(target_arch = "wasm32"))]
    if parallel {
        use rayon::prelude::*;
        return cells.par_iter().zip(&table_of).map(flag).collect();
    }
    let _ = parallel;
    cells.iter().zip(&table_of).map(flag).collect()
}

/// Room for the shared shape tables of [`sweep_reliable`], samples (128 MB).
const SHARED_SHAPE_SAMPLES: usize = 16 << 20;

/// What decides a valid cell's [`SampleShapes`]: its samples and the sine's period.
fn shape_key(s: &Scenario) -> Option<[u64; 3]> {
    (s.svme == SvmeModel::Sine && s.is_single_source() && s.validate().is_ok())
        .then(|| [s.tn_s.to_bits(), s.rate_hz.to_bits(), s.n_samples() as u64])
}

/// One shape table for each key that two or more cells share, while they fit in
/// [`SHARED_SHAPE_SAMPLES`], and each cell's table in it (`None`: the cell evaluates its
/// shape itself).
fn shared_shapes(
    cells: impl Iterator<Item = Scenario> + Clone,
) -> (Vec<crate::model::SampleShapes>, Vec<Option<usize>>) {
    use std::collections::HashMap;
    let mut count: HashMap<[u64; 3], usize> = HashMap::new();
    for key in cells.clone().filter_map(|s| shape_key(&s)) {
        *count.entry(key).or_insert(0) += 1;
    }
    let mut room = SHARED_SHAPE_SAMPLES;
    let mut index: HashMap<[u64; 3], usize> = HashMap::new();
    let mut tables = Vec::new();
    let table_of = cells
        .map(|s| {
            let key = shape_key(&s)?;
            if let Some(&i) = index.get(&key) {
                return Some(i);
            }
            if count[&key] < 2 || s.n_samples() > room {
                return None;
            }
            room -= s.n_samples();
            index.insert(key, tables.len());
            tables.push(crate::model::SampleShapes::of(&s));
            Some(tables.len() - 1)
        })
        .collect();
    (tables, table_of)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::conditioning::{end_sensitivity, is_reliable};
    use crate::analysis::sweep::{AxisScale, SweepAxis, SweepJob, SweepParam};

    fn axis(param: SweepParam, lo: f64, hi: f64, n: usize) -> SweepAxis {
        SweepAxis { param, lo, hi, scale: AxisScale::Log, n }
    }

    /// Cells reading a shared shape table get the flags of each cell's own computation
    /// (the sine evaluated at every sample): along σ_n (a table per Tn), across σ_n and
    /// σ_am (one table), and across Tn and the rate (no two cells alike, no table).
    #[test]
    fn cells_sharing_a_shape_table_get_their_own_flags() {
        let base = SweepSpec::readme_case(EstimatorKind::Consider);
        let specs = [
            (
                SweepSpec {
                    x: axis(SweepParam::Tn, 10.0, 60.0, 4),
                    y: axis(SweepParam::Noise, 1e-4, 1.0, 5),
                    ..base.clone()
                },
                4,
            ),
            (
                SweepSpec {
                    x: axis(SweepParam::Noise, 1e-5, 1.0, 4),
                    y: axis(SweepParam::SigmaAm, 1.0, 1e4, 3),
                    estimator: EstimatorKind::Kalman,
                    ..base.clone()
                },
                1,
            ),
            (SweepSpec { x: axis(SweepParam::Tn, 10.0, 40.0, 3), y: axis(SweepParam::Rate, 1.0, 5.0, 3), ..base }, 0),
        ];
        let (mut reliable, mut unreliable) = (0, 0);
        for (spec, n_tables) in specs {
            let mut job = SweepJob::new(spec.clone()).expect("valid");
            job.run_all(false, |_| true);
            let r = job.result();
            let sp = &spec;
            let cells: Vec<Scenario> =
                r.ys.iter().flat_map(|&y| r.xs.iter().map(move |&x| sp.scenario_at(x, y))).collect();
            let (tables, table_of) = shared_shapes(cells.iter().cloned());
            assert_eq!(tables.len(), n_tables, "{spec:?}");
            assert_eq!(table_of.iter().filter(|t| t.is_some()).count(), if n_tables > 0 { cells.len() } else { 0 });
            let own: Vec<bool> = cells.iter().map(|s| is_reliable(end_sensitivity(s, spec.estimator))).collect();
            for parallel in [false, true] {
                assert_eq!(sweep_reliable(&spec, &r, parallel), own, "{spec:?}");
            }
            reliable += own.iter().filter(|&&f| f).count();
            unreliable += own.iter().filter(|&&f| !f).count();
        }
        assert!(reliable > 0 && unreliable > 0, "{reliable} reliable, {unreliable} not");
    }
}
