"""SVME Lab from Python: how slowly varying measurement errors (SVME) bias the estimates
of a straight radar trajectory.

The functions mirror the command line (``svme-lab curves|mc|sweep|plan``): keyword
arguments are named like its flags with ``_`` for ``-`` and the values are bit-identical
to its CSV (the same Rust core computes both). ``scenario=`` takes a study or scenario
file as the app saves it (a path) or the same JSON as a dict; arguments given beside it
override its values. Bad arguments raise ``ValueError`` with the CLI's message, naming
the argument (as its flag) and its valid range.

Units: time in s, rate in Hz, the coordinate in ``u`` (any unit: m, mrad…), its rate in
u/s; errors are estimate − truth. Long calls release the GIL and stop on Ctrl+C.

>>> import svme_lab
>>> c = svme_lab.curves(method="ls", tn=60, rate=10, noise=0.3)
>>> c["t"][-1], c["total_psin_22"][-1] ** 0.5       # s, RMS velocity error u/s
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core

__all__ = ["curves", "mc", "sweep", "budget", "plan", "load_study", "__version__"]
__version__: str = _core.VERSION

ScenarioArg = Union[str, "os.PathLike[str]", Mapping[str, Any], None]


def _study(scenario: ScenarioArg) -> Dict[str, Optional[str]]:
    if scenario is None:
        return {}
    if isinstance(scenario, Mapping):
        try:
            text = json.dumps(dict(scenario), allow_nan=False)
        except (TypeError, ValueError) as e:
            raise ValueError(f"--scenario: not valid study JSON: {e}") from None
        return {"study_json": text}
    if isinstance(scenario, (str, os.PathLike)):
        return {"study_path": os.fspath(scenario)}
    raise ValueError(f"--scenario: must be a path or a dict, not {type(scenario).__name__}")


def _arrays(cols: Dict[str, list]) -> Dict[str, np.ndarray]:
    return {k: np.asarray(v, dtype=np.float64) for k, v in cols.items()}


def _flags(**kw: Any) -> Dict[str, Any]:
    return {k: v for k, v in kw.items() if v is not None}


def _sources(source: Optional[Sequence[str]]) -> Optional[List[str]]:
    """``source=`` as the list of ``--source`` values (one string is one source)."""
    if source is None:
        return None
    if isinstance(source, str):
        return [source]
    return [str(s) for s in source]


def curves(
    method: str = "kalman",
    every: int = 1,
    points: int = 200,
    *,
    scenario: ScenarioArg = None,
    tn: Optional[float] = None,
    sigma_am: Optional[float] = None,
    rate: Optional[float] = None,
    noise: Optional[float] = None,
    t_max: Optional[float] = None,
    shape: Optional[str] = None,
    q: Optional[float] = None,
    n_max: Optional[int] = None,
    cal_rate: Optional[float] = None,
    cal_noise: Optional[float] = None,
    u0: Optional[float] = None,
    u_dot: Optional[float] = None,
    source: Optional[Sequence[str]] = None,
    seed: Optional[int] = None,
) -> Dict[str, np.ndarray]:
    """Error curves over tracking time, as ``svme-lab curves``.

    method: ``continuous`` | ``printed`` (the paper's closed forms, ``points`` rows evenly
        spaced over (0, t_max]) or an estimator ``ls`` | ``recursive`` | ``memory`` |
        ``kalman`` | ``augmented`` | ``consider`` (exact discrete curves, every
        ``every``-th sample and the last).
    Scenario arguments (``None``: the file's value, else the CLI's default):
        tn: SVME correlation interval Tn, s (0.001 … 1e7; default 60).
        sigma_am: RMS SVME amplitude σ_am, u (0 … 1e9; default 1).
        rate: sample rate, Hz (0.001 … 1e5; default 10).
        noise: RMS white noise σ_n, u (0 … 1e9; default 0).
        t_max: tracking time, s (default Tn, or the file's).
        shape: SVME model ``sine`` | ``linear`` | ``constant`` | ``gauss-markov``.
        q: process-noise density, u²/s³ (0 … 1e12; default 0).
        n_max: memory limit of the memory-limited filter, samples (2 … 1e9; default 100).
        cal_rate: calibration rate of the augmented filter, Hz (off when absent).
        cal_noise: RMS calibration noise, u (> 0; default 0.2).
        u0: true coordinate at t = 0, u; u_dot: its rate, u/s; seed: random seed.
        source: error sources, a list of ``"NAME:MODEL:TN:SIGMA_AM[:unmodelled]"`` strings
        as ``--source`` (MODEL ``linear``, ``sine``, ``sine-phase``, ``constant``,
        ``gauss-markov``; TN in s, SIGMA_AM in u); they replace tn/sigma_am/shape.

    Returns a dict of 1-D float64 arrays keyed by the CSV columns: ``t`` (s), ``e0``, ``v``
    (1/s), ``en`` per unit ΔUmax, ``psi0_*``, ``psin_*`` (SVME-induced covariances, u², u²/s,
    u²/s²), ``noise_psin_*`` and ``total_psin_*``.
    """
    flags = _flags(tn=tn, sigma_am=sigma_am, rate=rate, noise=noise, t_max=t_max, shape=shape, q=q, n_max=n_max,
                   cal_rate=cal_rate, cal_noise=cal_noise, u0=u0, u_dot=u_dot, seed=seed,
                   source=_sources(source))
    return _arrays(_core.curves(method, every, points, flags, **_study(scenario)))


def mc(
    runs: Optional[int] = None,
    seed: Optional[int] = None,
    estimator: str = "recursive",
    every: int = 1,
    *,
    scenario: ScenarioArg = None,
    tn: Optional[float] = None,
    sigma_am: Optional[float] = None,
    rate: Optional[float] = None,
    noise: Optional[float] = None,
    t_max: Optional[float] = None,
    shape: Optional[str] = None,
    q: Optional[float] = None,
    n_max: Optional[int] = None,
    cal_rate: Optional[float] = None,
    cal_noise: Optional[float] = None,
    u0: Optional[float] = None,
    u_dot: Optional[float] = None,
    source: Optional[Sequence[str]] = None,
) -> Dict[str, np.ndarray]:
    """Monte Carlo statistics with the exact curves beside them, as ``svme-lab mc``.

    runs: number of runs (1 … 1,000,000; default the file's ``mc.runs``, else 1000).
    seed: random seed (default the file's, else 1).
    estimator: ``ls`` | ``recursive`` | ``memory`` | ``kalman`` | ``augmented`` | ``consider``.
    every: every ``every``-th sample (and the last).
    Scenario arguments as in :func:`curves`.

    Returns a dict of 1-D arrays keyed by the CSV columns: ``t`` (s), ``mean_pos``,
    ``rms_pos`` with its 95 % limits ``rms_pos_lo``/``_hi`` (u), the same for the velocity
    (u/s), ``exact_rms_pos``/``exact_rms_vel`` and the mean NEES ``nees`` with its limits.
    Interruptible (Ctrl+C) between batches of runs.
    """
    flags = _flags(tn=tn, sigma_am=sigma_am, rate=rate, noise=noise, t_max=t_max, shape=shape, q=q, n_max=n_max,
                   cal_rate=cal_rate, cal_noise=cal_noise, u0=u0, u_dot=u_dot, seed=seed,
                   source=_sources(source))
    return _arrays(_core.mc(estimator, runs, every, flags, **_study(scenario)))


def sweep(
    x: Optional[str] = None,
    y: Optional[str] = None,
    metric: Optional[str] = None,
    estimator: Optional[str] = None,
    *,
    scenario: ScenarioArg = None,
    rows: Optional[tuple] = None,
    parallel: bool = True,
    tn: Optional[float] = None,
    sigma_am: Optional[float] = None,
    rate: Optional[float] = None,
    noise: Optional[float] = None,
    t_max: Optional[float] = None,
    shape: Optional[str] = None,
    q: Optional[float] = None,
    n_max: Optional[int] = None,
    cal_rate: Optional[float] = None,
    cal_noise: Optional[float] = None,
    u0: Optional[float] = None,
    u_dot: Optional[float] = None,
    source: Optional[Sequence[str]] = None,
    seed: Optional[int] = None,
) -> Dict[str, Any]:
    """A metric at the end of tracking over a grid of two parameters, as ``svme-lab sweep``.

    x, y: axes ``name:lo..hi:lin|log:n`` (name: tn, sigma-am, rate, noise, t-max, q, n-max,
        cal-rate, cal-noise), in the parameter's unit (tn, t-max: s; rate, cal-rate: Hz;
        sigma-am, noise, cal-noise: u; q: u²/s³; n-max: samples); default the file's sweep
        axes, else ``tn:10..600:log:40`` and ``rate:0.1..100:log:40``.
    metric: ``total_rms_vel`` (default) | ``svme_rms_vel`` | ``noise_rms_vel`` |
        ``total_rms_pos`` | ``svme_rms_pos`` | ``noise_rms_pos`` | ``augmented_gain_vel`` |
        ``augmented_gain_pos`` | ``mean_nees``.
    estimator: the estimator the metric is of (default ``recursive``).
    rows: ``(start, stop)``: compute only the y rows ``start … stop − 1`` of the grid (the
        same numbers as the whole grid's), to spread one sweep over processes or machines.
    parallel: use every core of this machine (False: one thread; same numbers).
    Scenario arguments as in :func:`curves`. When ``t_max`` is not given (and the file, if
    any, has t_max_s = tn_s), a Tn axis also sets the tracking time, as on the CLI.

    Returns ``{"x": 1-D, "y": 1-D, "value": 2-D}`` with ``value[j, i]`` at ``y[j]``, ``x[i]``
    (NaN where undefined), and ``x_param``, ``y_param``, ``metric``, ``unit`` (the metric's).
    Interruptible (Ctrl+C) between batches of grid points.
    """
    flags = _flags(tn=tn, sigma_am=sigma_am, rate=rate, noise=noise, t_max=t_max, shape=shape, q=q, n_max=n_max,
                   cal_rate=cal_rate, cal_noise=cal_noise, u0=u0, u_dot=u_dot, seed=seed,
                   source=_sources(source))
    spec = _flags(x=x, y=y, metric=metric, estimator=estimator)
    if rows is not None:
        try:
            rows = (int(rows[0]), int(rows[1]))
        except (TypeError, ValueError, IndexError):
            raise ValueError(f"rows = {rows!r}: must be a pair (start, stop) of whole numbers") from None
        if rows[0] < 0 or rows[1] < 0:
            raise ValueError(f"rows = {rows}: must be 0 ≤ start < stop")
    out = _core.sweep(spec, flags, rows=rows, parallel=bool(parallel), **_study(scenario))
    xs = np.asarray(out["x"], dtype=np.float64)
    ys = np.asarray(out["y"], dtype=np.float64)
    value = np.asarray(out["values"], dtype=np.float64).reshape(len(ys), len(xs))
    return {"x": xs, "y": ys, "value": value, "x_param": out["x_param"], "y_param": out["y_param"],
            "metric": out["metric"], "unit": out["unit"]}


def budget(
    estimator: Union[str, Sequence[str], None] = None,
    t: Optional[float] = None,
    *,
    scenario: ScenarioArg = None,
    tn: Optional[float] = None,
    sigma_am: Optional[float] = None,
    rate: Optional[float] = None,
    noise: Optional[float] = None,
    t_max: Optional[float] = None,
    shape: Optional[str] = None,
    q: Optional[float] = None,
    n_max: Optional[int] = None,
    cal_rate: Optional[float] = None,
    cal_noise: Optional[float] = None,
    u0: Optional[float] = None,
    u_dot: Optional[float] = None,
    source: Optional[Sequence[str]] = None,
) -> Dict[str, Any]:
    """The error budget, as ``svme-lab budget``: each source's share of the error variance.

    estimator: one name or a list (``ls`` | ``recursive`` | ``memory`` | ``kalman`` |
    ``augmented`` | ``consider``; default the file's estimators, else all).
    t: time of the budget, s (the last sample at or before it; default the last sample).
    source: the error sources as in :func:`curves` (``"NAME:MODEL:TN:SIGMA_AM[:unmodelled]"``).
    Other scenario arguments as in :func:`curves`.

    Returns the CSV columns: ``source`` and ``estimator`` (lists of str: a row per source,
    then ``noise`` and ``total``, per estimator), ``pos_rms`` (u), ``vel_rms`` (u/s),
    ``pos_share`` and ``vel_share`` (fractions of the total variance, adding up to 1), and
    ``pos_rms_without`` (u), ``vel_rms_without`` (u/s): the total RMS with that source
    removed (the filters redesigned without it; NaN on the ``total`` row).
    """
    flags = _flags(tn=tn, sigma_am=sigma_am, rate=rate, noise=noise, t_max=t_max, shape=shape, q=q, n_max=n_max,
                   cal_rate=cal_rate, cal_noise=cal_noise, u0=u0, u_dot=u_dot, source=_sources(source))
    names = [estimator] if isinstance(estimator, str) else list(estimator or [])
    out = _core.budget(names, t, flags, **_study(scenario))
    return {k: (v if k in ("source", "estimator") else np.asarray(v, dtype=np.float64)) for k, v in out.items()}


def plan(
    *,
    scenario: ScenarioArg = None,
    x0: Optional[float] = None,
    y0: Optional[float] = None,
    heading: Optional[float] = None,
    speed: Optional[float] = None,
    rate: Optional[float] = None,
    t_max: Optional[float] = None,
    range_shape: Optional[str] = None,
    range_tn: Optional[float] = None,
    range_sigma_am: Optional[float] = None,
    range_noise: Optional[float] = None,
    az_shape: Optional[str] = None,
    az_tn: Optional[float] = None,
    az_sigma_am: Optional[float] = None,
    az_noise: Optional[float] = None,
    estimator: Optional[str] = None,
    cursor: Optional[float] = None,
    runs: Optional[int] = None,
    tracks: Optional[int] = None,
    seed: Optional[int] = None,
) -> Dict[str, Dict[str, np.ndarray]]:
    """A radar's plan view, as ``svme-lab plan``: x east, y north (m), headings clockwise
    from north (degrees), range in m, azimuth in mrad.

    x0, y0: target position at t = 0, m (default 30000, 40000); heading: course, ° (−360 …
    360; default 225); speed: m/s (0 … 1e4; default 250); rate: revisit rate, Hz (default 1);
    t_max: tracking time, s (default 60); range_*/az_*: each channel's SVME model, Tn (s),
    σ_am and white noise (m or mrad); estimator: of the ellipses, Monte Carlo tracks and
    scatter (default ``recursive``); cursor: time of the ellipses, s (default the end);
    runs: scatter runs (0 … 100,000; default 500); tracks: faded tracks (0 … 100; default 8);
    seed: random seed. ``scenario=``: a study file's ``radar`` settings.

    Returns ``{series: {"t": s, "x_m": m, "y_m": m}}`` in the CSV's order: ``truth``,
    ``plots``, ``estimate_<kind>``, ``mc_track_<i>``, ``centre``, ``truth_at_cursor``,
    ``ellipse_<total|svme|noise>_<1|2>sigma``, ``mc_scatter``.
    """
    flags = _flags(x0=x0, y0=y0, heading=heading, speed=speed, rate=rate, t_max=t_max, range_shape=range_shape,
                   range_tn=range_tn, range_sigma_am=range_sigma_am, range_noise=range_noise, az_shape=az_shape,
                   az_tn=az_tn, az_sigma_am=az_sigma_am, az_noise=az_noise, estimator=estimator, cursor=cursor,
                   runs=runs, tracks=tracks, seed=seed)
    out: Dict[str, Dict[str, np.ndarray]] = {}
    for name, t, xm, ym in _core.plan(flags, **_study(scenario)):
        out[name] = {"t": np.asarray(t, dtype=np.float64), "x_m": np.asarray(xm, dtype=np.float64),
                     "y_m": np.asarray(ym, dtype=np.float64)}
    return out


def load_study(scenario: ScenarioArg) -> Dict[str, Any]:
    """Reads and checks a study or scenario file (a path, or a dict in the JSON format) and
    returns the whole study as a dict, every setting filled in (a plain scenario file
    becomes a study with that scenario). Raises ``ValueError`` naming the bad field."""
    return json.loads(_core.load_study(**_study(scenario)))
