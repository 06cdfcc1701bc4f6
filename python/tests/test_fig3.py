"""Notebook-style: the paper's Fig. 3 from Python, checked against its closed forms."""

import math

import numpy as np
import pytest

import svme_lab


def test_fig3_plot(tmp_path):
    plt = pytest.importorskip("matplotlib.pyplot")
    tn = 60.0
    paper = svme_lab.curves(method="continuous", points=300, tn=tn)
    ls = svme_lab.curves(method="ls", tn=tn, rate=10.0)
    # At t = Tn the sinusoidal SVME gives e0 = 3/π, v = −6/(π·Tn), en = −3/π per unit ΔUmax
    # (the corrected closed forms), and the discrete LS at 10 Hz is within 1 % of them.
    want = {"e0": 3 / math.pi, "v": -6 / (math.pi * tn), "en": -3 / math.pi}
    for k, v in want.items():
        assert abs(paper[k][-1] - v) < 1e-12
        assert abs(ls[k][-1] - v) < 0.01 * abs(v)
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
    for ax, key, label in zip(axes, ["e0", "v", "en"], ["e0 / ΔUmax", "v·Tn / ΔUmax", "en / ΔUmax"]):
        scale = tn if key == "v" else 1.0
        ax.plot(paper["t"] / tn, paper[key] * scale, label="continuous (corrected)")
        ax.plot(ls["t"] / tn, ls[key] * scale, "--", label="LS, 10 Hz")
        ax.set_xlabel("t / Tn")
        ax.set_ylabel(label)
    axes[0].legend()
    out = tmp_path / "fig3.png"
    fig.savefig(out)
    plt.close(fig)
    assert out.stat().st_size > 10_000
    assert np.all(np.diff(paper["t"]) > 0)
