"""Bad arguments raise ValueError with the CLI's message."""

import json

import pytest

import svme_lab


def cli_message(cli, *args):
    code, out, err = cli(*args)
    assert code == 2 and out == "", (args, err)
    assert err.startswith("error: ")
    return err[len("error: "):].strip()


@pytest.mark.parametrize(
    "call, args",
    [
        (lambda: svme_lab.curves(tn=-1.0), ["curves", "--method", "kalman", "--tn", "-1"]),
        (lambda: svme_lab.curves(tn=0.001), ["curves", "--method", "kalman", "--tn", "0.001"]),
        (lambda: svme_lab.curves(rate=float("inf")), ["curves", "--method", "kalman", "--rate", "inf"]),
        (lambda: svme_lab.curves(method="best"), ["curves", "--method", "best"]),
        (lambda: svme_lab.curves(method="continuous", points=0), ["curves", "--points", "0"]),
        (lambda: svme_lab.curves(method="continuous", shape="gauss-markov"), ["curves", "--shape", "gauss-markov"]),
        (lambda: svme_lab.curves(cal_rate=0.5, cal_noise=0.0), ["curves", "--method", "kalman", "--cal-rate", "0.5", "--cal-noise", "0"]),
        (lambda: svme_lab.mc(0), ["mc", "--runs", "0"]),
        (lambda: svme_lab.mc(10, estimator="nope"), ["mc", "--runs", "10", "--estimator", "nope"]),
        (lambda: svme_lab.mc(10, every=0), ["mc", "--runs", "10", "--every", "0"]),
        (lambda: svme_lab.sweep(x="tn:10..1:log:5", y="rate:1..2:lin:2"), ["sweep", "--x", "tn:10..1:log:5", "--y", "rate:1..2:lin:2"]),
        (lambda: svme_lab.sweep(x="tn:1..10:log:5", y="tn:1..2:lin:2"), ["sweep", "--x", "tn:1..10:log:5", "--y", "tn:1..2:lin:2"]),
        (lambda: svme_lab.sweep(x="tn:1e-5..10:log:3", y="rate:1..2:lin:2"), ["sweep", "--x", "tn:1e-5..10:log:3", "--y", "rate:1..2:lin:2"]),
        (lambda: svme_lab.sweep(metric="speed"), ["sweep", "--x", "tn:10..600:log:40", "--y", "rate:0.1..100:log:40", "--metric", "speed"]),
        (lambda: svme_lab.plan(speed=-1.0), ["plan", "--speed", "-1"]),
        (lambda: svme_lab.plan(cursor=100.0), ["plan", "--cursor", "100"]),
        (lambda: svme_lab.plan(tracks=101), ["plan", "--tracks", "101"]),
        (lambda: svme_lab.plan(x0=0.0, y0=50.0), ["plan", "--x0", "0", "--y0", "50"]),
    ],
)
def test_value_errors_carry_the_cli_message(cli, call, args):
    want = cli_message(cli, *args)
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == want


def test_a_bad_study_names_its_field(cli, tmp_path):
    bad = {"radar": {"scenario": {"speed_mps": 2e4}}}
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad))
    want = cli_message(cli, "plan", "--scenario", str(path))
    with pytest.raises(ValueError) as e:
        svme_lab.plan(scenario=path)
    assert str(e.value) == want
    assert "radar.scenario.speed_mps = 20000: must be between 0 and 1e4 m/s" in want
    with pytest.raises(ValueError, match=r"radar\.scenario\.speed_mps = 20000"):
        svme_lab.plan(scenario=bad)
    with pytest.raises(ValueError, match="unknown field `colour`"):
        svme_lab.curves(scenario={"tn_s": 60, "colour": "red"})
    with pytest.raises(ValueError, match="cannot read the file"):
        svme_lab.curves(scenario=tmp_path / "missing.json")


def test_wrong_types_name_the_argument():
    with pytest.raises(ValueError, match="invalid value 'fast' for '--rate'"):
        svme_lab.curves(rate="fast")
    with pytest.raises(ValueError, match="for '--runs'"):
        svme_lab.mc(-5)
    with pytest.raises(ValueError, match="for '--n-max'"):
        svme_lab.curves(n_max=2.5)
    with pytest.raises(ValueError, match="unknown model 'square'"):
        svme_lab.curves(shape="square")
    with pytest.raises(TypeError):
        svme_lab.curves(colour="red")
