"""The package's numbers are the CLI's, bit for bit."""

import json

import numpy as np
import pytest

import svme_lab
from conftest import cli_args, parse_csv, same_bits

SCENARIOS = [
    {},
    {"tn": 30.0, "rate": 4.0, "noise": 0.3, "shape": "linear"},
    {"tn": 20.0, "rate": 2.0, "noise": 1.0, "q": 0.01, "cal_rate": 0.5, "cal_noise": 0.1, "sigma_am": 2.5},
    {"tn": 45.0, "t_max": 90.0, "rate": 3.0, "noise": 0.2, "shape": "gauss-markov", "n_max": 30},
    {"tn": 10.0, "rate": 5.0, "u_dot": -1e-3, "u0": -2.5, "noise": 0.1},
]


@pytest.mark.parametrize("kw", SCENARIOS)
@pytest.mark.parametrize("method", ["ls", "recursive", "memory", "kalman", "augmented", "consider", "continuous"])
def test_curves_equal_the_cli(cli, kw, method):
    if method == "continuous" and kw.get("shape") == "gauss-markov":
        pytest.skip("no closed form for Gauss-Markov")
    code, out, err = cli("curves", "--method", method, "--every", "3", "--points", "37", *cli_args(**kw))
    assert code == 0, err
    header, want = parse_csv(out)
    got = svme_lab.curves(method=method, every=3, points=37, **kw)
    assert list(got) == header
    for k in header:
        assert same_bits(got[k], want[k]), k


@pytest.mark.parametrize("kw", SCENARIOS[:3])
def test_mc_equals_the_cli(cli, kw):
    code, out, err = cli("mc", "--runs", "70", "--seed", "9", "--estimator", "kalman", "--every", "11", *cli_args(**kw))
    assert code == 0, err
    header, want = parse_csv(out)
    got = svme_lab.mc(70, 9, estimator="kalman", every=11, **kw)
    assert list(got) == header
    for k in header:
        assert same_bits(got[k], want[k]), k


def test_sweep_equals_the_cli_and_its_layout_is_value_j_i(cli):
    x, y = "tn:10..100:log:7", "noise:0..1:lin:4"
    code, out, err = cli("sweep", "--x", x, "--y", y, "--metric", "mean_nees", "--estimator", "kalman", "--q", "0.1")
    assert code == 0, err
    _, want = parse_csv(out)
    got = svme_lab.sweep(x=x, y=y, metric="mean_nees", estimator="kalman", q=0.1)
    assert got["value"].shape == (4, 7)
    # Long format, x fastest: row r is (x[r % nx], y[r // nx]).
    assert same_bits(np.tile(got["x"], 4), want["x"])
    assert same_bits(np.repeat(got["y"], 7), want["y"])
    assert same_bits(got["value"].ravel(), want["value"])
    serial = svme_lab.sweep(x=x, y=y, metric="mean_nees", estimator="kalman", q=0.1, parallel=False)
    assert same_bits(serial["value"], got["value"])


def test_sweep_rows_are_the_whole_grid_s(cli):
    kw = dict(x="tn:10..60:log:5", y="rate:1..8:log:6", noise=0.2)
    whole = svme_lab.sweep(**kw)
    parts = [svme_lab.sweep(rows=(a, b), **kw) for a, b in [(0, 2), (2, 3), (3, 6)]]
    assert same_bits(np.vstack([p["value"] for p in parts]), whole["value"])
    assert same_bits(np.concatenate([p["y"] for p in parts]), whole["y"])


def _plan_csv(text):
    series = {}
    for line in text.strip().split("\n")[1:]:
        name, t, xm, ym = line.split(",")
        s = series.setdefault(name, {"t": [], "x_m": [], "y_m": []})
        s["t"].append(float(t))
        s["x_m"].append(float(xm))
        s["y_m"].append(float(ym))
    return series


def test_plan_equals_the_cli(cli):
    kw = dict(heading=-0.5, x0=-1.5e4, runs=30, tracks=2, estimator="consider", cursor=25.0, az_shape="sine")
    code, out, err = cli("plan", *cli_args(**kw))
    assert code == 0, err
    want = _plan_csv(out)
    got = svme_lab.plan(**kw)
    assert list(got) == list(want)
    for name, cols in want.items():
        for k in ("t", "x_m", "y_m"):
            assert same_bits(got[name][k], np.array(cols[k])), (name, k)


def test_a_scenario_file_or_dict_with_overrides_equals_the_cli(cli, tmp_path):
    study = {
        "scenario": {"tn_s": 20, "t_max_s": 20, "rate_hz": 2, "sigma_n": 0.5, "seed": 3},
        "mc": {"runs": 25},
        "sweep": {"x": "tn:5..50:log:4", "y": "noise:0..1:lin:3", "metric": "svme_rms_pos"},
        "radar": {"scenario": {"speed_mps": 200, "t_max_s": 30}, "runs": 10, "tracks": 1},
    }
    path = tmp_path / "study.json"
    path.write_text(json.dumps(study))
    for cmd, fn, extra in [
        ("curves", lambda **k: svme_lab.curves(method="recursive", **k), ["--method", "recursive"]),
        ("mc", lambda **k: svme_lab.mc(estimator="kalman", **k), ["--estimator", "kalman"]),
    ]:
        code, out, err = cli(cmd, "--scenario", str(path), "--rate", "4", *extra)
        assert code == 0, err
        _, want = parse_csv(out)
        for scen in (path, str(path), study):
            got = fn(scenario=scen, rate=4.0)
            for k in want:
                assert same_bits(got[k], want[k]), (cmd, k)
    code, out, err = cli("sweep", "--scenario", str(path))
    assert code == 0, err
    _, want = parse_csv(out)
    assert same_bits(svme_lab.sweep(scenario=study)["value"].ravel(), want["value"])
    code, out, err = cli("plan", "--scenario", str(path), "--seed", "5")
    assert code == 0, err
    want = _plan_csv(out)
    got = svme_lab.plan(scenario=path, seed=5)
    assert same_bits(got["mc_scatter"]["x_m"], np.array(want["mc_scatter"]["x_m"]))
    assert len(got["mc_track_1"]["t"]) == 30


def test_load_study_fills_in_a_plain_scenario(tmp_path):
    st = svme_lab.load_study({"tn_s": 30, "t_max_s": 30})
    assert st["scenario"]["tn_s"] == 30 and st["sweep"]["x"] == "tn:10..600:log:40"
