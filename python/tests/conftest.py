"""Shared fixtures: the `svme-lab` binary whose CSV the package must match."""

import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _binary() -> pathlib.Path:
    env = os.environ.get("SVME_LAB_BIN")
    if env:
        return pathlib.Path(env)
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "svme-lab"
        if p.exists():
            return p
    subprocess.run(["cargo", "build", "-q", "--no-default-features", "--bin", "svme-lab"], cwd=ROOT, check=True)
    return ROOT / "target" / "debug" / "svme-lab"


@pytest.fixture(scope="session")
def cli():
    """Runs the CLI: returns (exit code, stdout, stderr)."""
    exe = _binary()

    def run(*args: str):
        out = subprocess.run([str(exe), *args], capture_output=True, text=True)
        return out.returncode, out.stdout, out.stderr

    return run


def parse_csv(text: str):
    """Header and columns of a numeric CSV, each number parsed exactly (Python's float
    reads Rust's shortest round-trip form back to the same double)."""
    lines = text.strip().split("\n")
    header = lines[0].split(",")
    rows = [[float(v) for v in line.split(",")] for line in lines[1:]]
    cols = {h: np.array([r[i] for r in rows], dtype=np.float64) for i, h in enumerate(header)}
    return header, cols


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Equal as doubles, NaN equal to NaN."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def cli_args(**kw) -> list:
    """Keyword arguments as CLI flags (`sigma_am=2` → `--sigma-am 2`); floats in repr form."""
    out = []
    for k, v in kw.items():
        out.append("--" + k.replace("_", "-"))
        out.append(repr(v) if isinstance(v, float) and math.isfinite(v) else str(v))
    return out
