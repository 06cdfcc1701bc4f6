"""`budget()` returns the numbers of `svme-lab budget`, bit for bit, and its shares add up to 1."""

import math

import numpy as np
import pytest

import svme_lab
from conftest import same_bits

SOURCES = ["align:constant:60:2", "drift:linear:60:1", "mp:sine-phase:20:0.5", "tropo:gauss-markov:30:0.7:unmodelled"]


def _cli_budget(cli, *args):
    code, out, err = cli("budget", *args)
    assert code == 0, err
    lines = out.strip().split("\n")
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    cols = {h: [r[i] for r in rows] for i, h in enumerate(header)}
    for h in header[2:]:
        cols[h] = np.array([float(v) for v in cols[h]], dtype=np.float64)
    return header, cols


def test_budget_matches_the_cli(cli):
    args = []
    for s in SOURCES:
        args += ["--source", s]
    args += ["--noise", "0.3", "--rate", "2", "--estimator", "kalman", "--estimator", "augmented", "--t", "45"]
    header, want = _cli_budget(cli, *args)
    assert header == ["source", "estimator", "pos_rms", "vel_rms", "pos_share", "vel_share",
                      "pos_rms_without", "vel_rms_without"]
    got = svme_lab.budget(["kalman", "augmented"], 45.0, source=SOURCES, noise=0.3, rate=2)
    assert got["source"] == want["source"]
    assert got["estimator"] == want["estimator"]
    for h in header[2:]:
        assert same_bits(got[h], want[h]), h


def test_shares_add_up_to_one():
    got = svme_lab.budget("consider", source=SOURCES, noise=0.3, rate=2)
    parts = [i for i, s in enumerate(got["source"]) if s != "total"]
    assert math.isclose(got["pos_share"][parts].sum(), 1.0, rel_tol=1e-12)
    assert math.isclose(got["vel_share"][parts].sum(), 1.0, rel_tol=1e-12)


def test_a_bad_source_is_named():
    with pytest.raises(ValueError, match=r"--source.*tn_s"):
        svme_lab.budget(source=["a:sine:60:1", "thermal drift:linear:0:1"])
    with pytest.raises(ValueError, match=r"--source.*MODEL 'foo'"):
        svme_lab.budget(source=["a:foo:60:1"])
