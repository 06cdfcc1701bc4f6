//! `svme_lab._core`: the Python bindings of SVME Lab's headless commands. The public,
//! documented functions are in `svme_lab/__init__.py`; these take the CLI's flags as a
//! dict and return plain columns, computed by the same core functions as the CLI.
//!
//! Long work runs in slices with the GIL released (`Python::detach`), and Python's signal
//! handlers are checked between slices, so Ctrl+C interrupts it.

use std::path::PathBuf;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use svme_lab::analysis::sweep::SweepJob;
use svme_lab::analysis::table::Table;
use svme_lab::model::SvmeModel;
use svme_lab::model::scenario::SizeCheck;
use svme_lab::study::Study;
use svme_lab::study::flags::{PlanFlags, ScenarioFlags, parse_source};
use svme_lab::study::run::{self, SweepFlags};

fn value_error(msg: String) -> PyErr {
    PyValueError::new_err(msg)
}

/// The study given as `scenario=`: a path, or the JSON text of a dict.
fn study(path: Option<PathBuf>, json: Option<String>) -> PyResult<Option<Study>> {
    match (path, json) {
        (Some(p), _) => run::read_study(&p).map(Some).map_err(value_error),
        (None, Some(text)) => Study::from_json(&text).map(Some).map_err(|e| value_error(format!("--scenario: {e}"))),
        (None, None) => Ok(None),
    }
}

fn number(kw: &Bound<'_, PyDict>, key: &str, flag: &str) -> PyResult<Option<f64>> {
    let Some(v) = kw.get_item(key)? else { return Ok(None) };
    if v.is_none() {
        return Ok(None);
    }
    // A bool is an int to Python, and never what a user means by a number here.
    if v.is_instance_of::<pyo3::types::PyBool>() {
        return Err(value_error(format!("invalid value '{v}' for '{flag}': '{v}' is not a number")));
    }
    v.extract::<f64>()
        .map(Some)
        .map_err(|_| value_error(format!("invalid value '{v}' for '{flag}': '{v}' is not a number")))
}

fn whole<T: for<'a, 'py> FromPyObject<'a, 'py>>(
    kw: &Bound<'_, PyDict>,
    key: &str,
    flag: &str,
    what: &str,
) -> PyResult<Option<T>> {
    let Some(v) = kw.get_item(key)? else { return Ok(None) };
    if v.is_none() {
        return Ok(None);
    }
    let bad = || value_error(format!("invalid value '{v}' for '{flag}': '{v}' is not a whole number {what}"));
    if v.is_instance_of::<pyo3::types::PyBool>() {
        return Err(bad());
    }
    v.extract::<T>().map(Some).map_err(|_| bad())
}

fn shape(kw: &Bound<'_, PyDict>, key: &str, flag: &str) -> PyResult<Option<SvmeModel>> {
    let Some(v) = kw.get_item(key)? else { return Ok(None) };
    if v.is_none() {
        return Ok(None);
    }
    let name: String =
        v.extract().map_err(|_| value_error(format!("invalid value '{v}' for '{flag}': a model name")))?;
    SvmeModel::from_name(&name).map(Some).ok_or_else(|| {
        value_error(format!(
            "invalid value '{name}' for '{flag}': unknown model '{name}': one of sine, linear, constant, gauss-markov"
        ))
    })
}

fn text(kw: &Bound<'_, PyDict>, key: &str) -> PyResult<Option<String>> {
    match kw.get_item(key)? {
        Some(v) if !v.is_none() => Ok(Some(v.extract()?)),
        _ => Ok(None),
    }
}

const COUNT: &str = "≥ 0";
const SEED: &str = "between 0 and 2^64 − 1";

fn scenario_flags(kw: &Bound<'_, PyDict>) -> PyResult<ScenarioFlags> {
    Ok(ScenarioFlags {
        shape: shape(kw, "shape", "--shape")?,
        tn: number(kw, "tn", "--tn")?,
        sigma_am: number(kw, "sigma_am", "--sigma-am")?,
        rate: number(kw, "rate", "--rate")?,
        noise: number(kw, "noise", "--noise")?,
        t_max: number(kw, "t_max", "--t-max")?,
        u0: number(kw, "u0", "--u0")?,
        u_dot: number(kw, "u_dot", "--u-dot")?,
        q: number(kw, "q", "--q")?,
        n_max: whole(kw, "n_max", "--n-max", COUNT)?,
        cal_rate: number(kw, "cal_rate", "--cal-rate")?,
        cal_noise: number(kw, "cal_noise", "--cal-noise")?,
        seed: whole(kw, "seed", "--seed", SEED)?,
        sources: sources(kw)?,
    })
}

/// `source=`: the `--source` values, each parsed as the CLI parses it.
fn sources(kw: &Bound<'_, PyDict>) -> PyResult<Vec<svme_lab::model::Source>> {
    let Some(v) = kw.get_item("source")? else { return Ok(Vec::new()) };
    if v.is_none() {
        return Ok(Vec::new());
    }
    let texts: Vec<String> = v.extract().map_err(|_| {
        value_error(format!("invalid value '{v}' for '--source': a list of NAME:MODEL:TN:SIGMA_AM strings"))
    })?;
    texts
        .iter()
        .map(|text| parse_source(text).map_err(|e| value_error(format!("invalid value '{text}' for '--source': {e}"))))
        .collect()
}

fn columns<'py>(py: Python<'py>, t: &Table) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, col) in t.header.iter().zip(&t.columns) {
        d.set_item(*name, PyList::new(py, col)?)?;
    }
    Ok(d)
}

/// `curves`: the CSV columns, as lists.
#[pyfunction]
#[pyo3(signature = (method, every, points, flags, study_path=None, study_json=None))]
fn curves<'py>(
    py: Python<'py>,
    method: String,
    every: Bound<'py, PyAny>,
    points: Bound<'py, PyAny>,
    flags: Bound<'py, PyDict>,
    study_path: Option<PathBuf>,
    study_json: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let opts = PyDict::new(py);
    opts.set_item("every", every)?;
    opts.set_item("points", points)?;
    let every = whole::<usize>(&opts, "every", "--every", COUNT)?.unwrap_or(1);
    let points = whole::<usize>(&opts, "points", "--points", COUNT)?.unwrap_or(200);
    let st = study(study_path, study_json)?;
    let s = scenario_flags(&flags)?.resolve(st.as_ref()).map_err(value_error)?.scenario;
    // One call into the core (not sliced): the exact curves of one scenario.
    let t = py.detach(|| run::curves(&s, &method, points, every)).map_err(value_error)?;
    columns(py, &t)
}

/// `mc`: the CSV columns, as lists.
#[pyfunction]
#[pyo3(signature = (estimator, runs, every, flags, study_path=None, study_json=None))]
fn mc<'py>(
    py: Python<'py>,
    estimator: String,
    runs: Bound<'py, PyAny>,
    every: Bound<'py, PyAny>,
    flags: Bound<'py, PyDict>,
    study_path: Option<PathBuf>,
    study_json: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let opts = PyDict::new(py);
    opts.set_item("runs", runs)?;
    opts.set_item("every", every)?;
    let runs = whole::<usize>(&opts, "runs", "--runs", COUNT)?;
    let every = whole::<usize>(&opts, "every", "--every", COUNT)?.unwrap_or(1);
    let st = study(study_path, study_json)?;
    // The Monte Carlo streams its tracks: no sample cap (as `svme-lab mc`).
    let s = scenario_flags(&flags)?.resolve_with(st.as_ref(), SizeCheck::Streamed).map_err(value_error)?.scenario;
    let mut job = run::mc_job(&s, &estimator, runs, every, st.as_ref()).map_err(value_error)?;
    while !job.is_done() {
        // One parallel batch per slice, then a chance for Ctrl+C.
        py.detach(|| job.run_all(true, |_| false));
        py.check_signals()?;
    }
    columns(py, &run::mc_table(&s, &job.result()).0)
}

fn sweep_flags(kw: &Bound<'_, PyDict>) -> PyResult<SweepFlags> {
    Ok(SweepFlags {
        x: text(kw, "x")?,
        y: text(kw, "y")?,
        metric: text(kw, "metric")?,
        estimator: text(kw, "estimator")?,
    })
}

/// `sweep`: `x`, `y` (axes) and `values` (row by row, x fastest), as lists.
#[pyfunction]
#[pyo3(signature = (sweep, flags, study_path=None, study_json=None, rows=None, parallel=true))]
fn sweep<'py>(
    py: Python<'py>,
    sweep: Bound<'py, PyDict>,
    flags: Bound<'py, PyDict>,
    study_path: Option<PathBuf>,
    study_json: Option<String>,
    rows: Option<(usize, usize)>,
    parallel: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let st = study(study_path, study_json)?;
    let base = scenario_flags(&flags)?.resolve(st.as_ref()).map_err(value_error)?;
    let spec = run::sweep_spec(&base, &sweep_flags(&sweep)?, st.as_ref()).map_err(value_error)?;
    let (xs, ys) = (spec.x.values(), spec.y.values());
    let values = match rows {
        // Part of the grid (rows `start..stop` of y), for spreading one sweep over processes.
        Some((start, stop)) => {
            if start >= stop || stop > ys.len() {
                return Err(value_error(format!("rows = ({start}, {stop}): must be 0 ≤ start < stop ≤ {}", ys.len())));
            }
            let mut values = Vec::with_capacity((stop - start) * xs.len());
            for r in start..stop {
                values.extend(py.detach(|| run::sweep_rows(&spec, r..r + 1)));
                py.check_signals()?;
            }
            values
        }
        None => {
            let mut job = SweepJob::new(spec.clone()).map_err(|e| value_error(e.to_string()))?;
            while !job.is_done() {
                py.detach(|| job.run_all(parallel, |_| false));
                py.check_signals()?;
            }
            job.result().values
        }
    };
    let ys = match rows {
        Some((start, stop)) => ys[start..stop].to_vec(),
        None => ys,
    };
    let d = PyDict::new(py);
    d.set_item("x", PyList::new(py, &xs)?)?;
    d.set_item("y", PyList::new(py, &ys)?)?;
    d.set_item("values", PyList::new(py, &values)?)?;
    d.set_item("x_param", spec.x.param.name())?;
    d.set_item("y_param", spec.y.param.name())?;
    d.set_item("metric", spec.metric.spec())?;
    d.set_item("unit", spec.metric.unit())?;
    Ok(d)
}

/// `plan`: `(name, t, x_m, y_m)` per series, in the CSV's order.
#[pyfunction]
#[pyo3(signature = (flags, study_path=None, study_json=None))]
fn plan<'py>(
    py: Python<'py>,
    flags: Bound<'py, PyDict>,
    study_path: Option<PathBuf>,
    study_json: Option<String>,
) -> PyResult<Bound<'py, PyList>> {
    let st = study(study_path, study_json)?;
    let f = PlanFlags {
        x0: number(&flags, "x0", "--x0")?,
        y0: number(&flags, "y0", "--y0")?,
        heading: number(&flags, "heading", "--heading")?,
        speed: number(&flags, "speed", "--speed")?,
        rate: number(&flags, "rate", "--rate")?,
        t_max: number(&flags, "t_max", "--t-max")?,
        range_shape: shape(&flags, "range_shape", "--range-shape")?,
        range_tn: number(&flags, "range_tn", "--range-tn")?,
        range_sigma_am: number(&flags, "range_sigma_am", "--range-sigma-am")?,
        range_noise: number(&flags, "range_noise", "--range-noise")?,
        az_shape: shape(&flags, "az_shape", "--az-shape")?,
        az_tn: number(&flags, "az_tn", "--az-tn")?,
        az_sigma_am: number(&flags, "az_sigma_am", "--az-sigma-am")?,
        az_noise: number(&flags, "az_noise", "--az-noise")?,
        estimator: text(&flags, "estimator")?,
        cursor: number(&flags, "cursor", "--cursor")?,
        runs: whole(&flags, "runs", "--runs", COUNT)?,
        tracks: whole(&flags, "tracks", "--tracks", COUNT)?,
        seed: whole(&flags, "seed", "--seed", SEED)?,
    };
    let req = f.resolve(st.as_ref()).map_err(value_error)?;
    // One call into the core (not sliced): at most 100,000 scatter runs.
    let series = py.detach(|| run::plan_series(&req));
    let out = PyList::empty(py);
    for (name, t, pts) in &series.series {
        let x: Vec<f64> = pts.iter().map(|p| p[0]).collect();
        let y: Vec<f64> = pts.iter().map(|p| p[1]).collect();
        out.append((name, PyList::new(py, t)?, PyList::new(py, &x)?, PyList::new(py, &y)?))?;
    }
    Ok(out)
}

/// `budget`: the CSV columns (`source` and `estimator` as lists of str, the rest as lists of float).
#[pyfunction]
#[pyo3(signature = (estimators, t, flags, study_path=None, study_json=None))]
fn budget<'py>(
    py: Python<'py>,
    estimators: Vec<String>,
    t: Option<f64>,
    flags: Bound<'py, PyDict>,
    study_path: Option<PathBuf>,
    study_json: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let st = study(study_path, study_json)?;
    let s = scenario_flags(&flags)?.resolve(st.as_ref()).map_err(value_error)?.scenario;
    let b = py.detach(|| run::budget(&s, &estimators, t, st.as_ref())).map_err(value_error)?;
    let d = PyDict::new(py);
    let names: Vec<&str> = b.rows.iter().map(|r| r.name.as_str()).collect();
    let kinds: Vec<&str> = b.rows.iter().map(|r| r.estimator.name()).collect();
    d.set_item("source", PyList::new(py, &names)?)?;
    d.set_item("estimator", PyList::new(py, &kinds)?)?;
    type Pick = fn(&svme_lab::analysis::budget::BudgetRow) -> f64;
    let cols: [(&str, Pick); 6] = [
        ("pos_rms", |r| r.pos_rms),
        ("vel_rms", |r| r.vel_rms),
        ("pos_share", |r| r.pos_share),
        ("vel_share", |r| r.vel_share),
        ("pos_rms_without", |r| r.pos_rms_without),
        ("vel_rms_without", |r| r.vel_rms_without),
    ];
    for (name, pick) in cols {
        let v: Vec<f64> = b.rows.iter().map(pick).collect();
        d.set_item(name, PyList::new(py, &v)?)?;
    }
    Ok(d)
}

/// The study JSON (what the app saves) of a path or JSON text, validated; for checking a file.
#[pyfunction]
#[pyo3(signature = (study_path=None, study_json=None))]
fn load_study(study_path: Option<PathBuf>, study_json: Option<String>) -> PyResult<String> {
    Ok(study(study_path, study_json)?.unwrap_or_default().to_json())
}

/// The native module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(curves, m)?)?;
    m.add_function(wrap_pyfunction!(mc, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(budget, m)?)?;
    m.add_function(wrap_pyfunction!(load_study, m)?)?;
    m.add("VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
