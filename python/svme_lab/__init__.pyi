"""Type stubs of ``svme_lab``: SVME Lab's headless commands from Python (units: s, Hz, u, u/s)."""

import os
from typing import Any, Dict, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

ScenarioArg = Union[str, os.PathLike[str], Mapping[str, Any], None]
Array = npt.NDArray[np.float64]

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
) -> Dict[str, Array]:
    """Error curves over tracking time (the ``curves`` CSV columns), t in s."""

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
) -> Dict[str, Array]:
    """Monte Carlo statistics (the ``mc`` CSV columns)."""

def sweep(
    x: Optional[str] = None,
    y: Optional[str] = None,
    metric: Optional[str] = None,
    estimator: Optional[str] = None,
    *,
    scenario: ScenarioArg = None,
    rows: Optional[Tuple[int, int]] = None,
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
    """``{"x", "y", "value"[j, i], "x_param", "y_param", "metric", "unit"}``."""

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
    """The error budget (the ``budget`` CSV columns): RMS in u and u/s, shares as fractions."""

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
) -> Dict[str, Dict[str, Array]]:
    """``{series: {"t": s, "x_m": m, "y_m": m}}`` in the ``plan`` CSV's order."""

def load_study(scenario: ScenarioArg) -> Dict[str, Any]:
    """The whole study of a file or dict, checked."""
