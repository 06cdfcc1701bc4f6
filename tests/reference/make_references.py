#!/usr/bin/env python3
"""High-precision reference curves for SVME Lab's exact error curves (issue 14).

An independent implementation in mpmath (90 significant digits), derived from the filter
equations, not translated from the Rust code:

* Each recursive filter is the textbook Kalman filter of its own model (state [U, U', beta]),
  started from a diffuse prior (variance 1e50 on U and U') at t = 0 instead of the code's
  exact two-point start: the diffuse limit is the two-point estimate, to ~1e-40 here.
  Covariance update in Joseph form P+ = (I - K h) P- (I - K h)^T + K r K^T, which holds for
  any gain (the consider filter zeroes the beta part of the optimal gain; the memory-limited
  filter keeps the gain of sample n_max - 1).
* The error statistics are computed from the estimator's explicit weights: the estimate
  after sample k is a linear function sum_i w_ki z_i of the measurements, obtained by
  running the filter on the measurement basis; the SVME response is the estimate from the
  data z_i = s(t_i) (truth 0, unit amplitude) and the noise covariance is
  sigma_n^2 * sum_i w_ki w_ki^T. (The Rust code propagates covariances recursively instead.)
* Cross-checks inside this script, in the same precision: the growing-memory filter equals
  batch least squares, and the bias-augmented filter with q = 0 equals the batch
  generalised least squares with the prior beta ~ N(0, sigma_am^2) (both by a direct solve).

Writes tests/reference/curves.csv: one row per (case, estimator, sample).
Run: python3 tests/reference/make_references.py   (needs mpmath; about a minute)
"""

import csv
import os
import sys

import mpmath as mp

mp.mp.dps = 90
DIFFUSE = mp.mpf(10) ** 50


def shape(model, t, tn):
    if model == "sine":
        return mp.sin(2 * mp.pi * t / tn)
    if model == "linear":
        return 1 - 2 * t / tn
    return mp.mpf(1)  # constant


def mat(rows):
    return mp.matrix(rows)


def kalman_gains(case, kind):
    """Gains K_k (k = 0 .. n-1) and the filter's reported covariance after each sample."""
    n, dt = case["n"], case["dt"]
    r = case["sigma_n"] ** 2 if case["sigma_n"] > 0 else mp.mpf(1)
    bias = kind in ("augmented", "consider")
    q = case["q"] if kind in ("kalman", "augmented", "consider") else mp.mpf(0)
    freeze = max(case["n_max"], 2) - 1 if kind == "memory" else None
    p = mp.zeros(3, 3)
    p[0, 0] = DIFFUSE
    p[1, 1] = DIFFUSE
    p[2, 2] = case["sigma_am"] ** 2 if bias else 0
    gains, reported = [], []
    frozen = None
    for k in range(n):
        t = k * dt
        if k > 0:
            f = mat([[1, dt, 0], [0, 1, 0], [0, 0, 1]])
            p = f * p * f.T
            qm = mat([[dt**3 / 3, dt**2 / 2, 0], [dt**2 / 2, dt, 0], [0, 0, 0]]) * q
            p = p + qm
        h = mat([[1, 0, shape(case["model"], t, case["tn"]) if bias else 0]])
        if freeze is not None and k > freeze:
            kg = frozen
        else:
            s = (h * p * h.T)[0, 0] + r
            kg = p * h.T / s
            if not (kind == "augmented"):
                kg[2, 0] = 0
        if freeze is not None and k == freeze:
            frozen = kg.copy()
        a = mp.eye(3) - kg * h
        p = a * p * a.T + kg * kg.T * r
        p = (p + p.T) / 2
        gains.append((kg, h))
        reported.append((p[0, 0], p[0, 1], p[1, 1]))
    return gains, reported


def filter_curves(case, kind):
    """[(k, t, en, v, noise11, noise12, noise22, rep11, rep12, rep22)] for k = 1 .. n-1."""
    n, dt = case["n"], case["dt"]
    gains, reported = kalman_gains(case, kind)
    f = mat([[1, dt, 0], [0, 1, 0], [0, 0, 1]])
    x_svme = mp.zeros(3, 1)  # estimate from the data s(t_i)
    weights = []  # weights[i]: the state estimate's weight (3-vector) on measurement i
    out = []
    var_n = case["sigma_n"] ** 2
    for k in range(n):
        t = k * dt
        kg, h = gains[k]
        a = mp.eye(3) - kg * h
        if k > 0:
            x_svme = f * x_svme
            weights = [a * (f * w) for w in weights]
        # The filter's measurement row h may lack the SVME; the data are the true s(t_k).
        innov = shape(case["model"], t, case["tn"]) - (h * x_svme)[0, 0]
        x_svme = x_svme + kg * innov
        weights.append(kg.copy())
        if k == 0:
            continue
        n11 = var_n * mp.fsum(w[0, 0] ** 2 for w in weights)
        n12 = var_n * mp.fsum(w[0, 0] * w[1, 0] for w in weights)
        n22 = var_n * mp.fsum(w[1, 0] ** 2 for w in weights)
        rep = reported[k]
        out.append((k, t, x_svme[0, 0], x_svme[1, 0], n11, n12, n22, rep[0], rep[1], rep[2]))
    return out


def ls_curves(case, gls_sigma=None):
    """Batch (generalised) least squares by a direct solve at every sample."""
    n, dt = case["n"], case["dt"]
    r = case["sigma_n"] ** 2 if case["sigma_n"] > 0 else mp.mpf(1)
    var_n = case["sigma_n"] ** 2
    out = []
    dim = 3 if gls_sigma is not None else 2
    for k in range(1, n):
        hh = mp.zeros(dim, dim)
        hs = mp.zeros(dim, 1)
        for i in range(k + 1):
            t = i * dt
            s = shape(case["model"], t, case["tn"])
            row = [1, t, s][:dim]
            for a in range(dim):
                hs[a] += row[a] * s
                for b in range(dim):
                    hh[a, b] += row[a] * row[b]
        info = hh / r
        if gls_sigma is not None:
            info[2, 2] += 1 / gls_sigma**2
        inv = info**-1
        theta = inv * (hs / r)
        t = k * dt
        to_now = mat([[1, t] + [0] * (dim - 2), [0, 1] + [0] * (dim - 2)])
        cov_now = to_now * (inv * (hh / r) * inv) * to_now.T * (var_n / r)
        en = theta[0] + theta[1] * t
        # Fixed sample's reported covariance: (H^T H)^-1 r, moved to t.
        rep = to_now * inv * to_now.T
        out.append((k, t, en, theta[1], cov_now[0, 0], cov_now[0, 1], cov_now[1, 1], rep[0, 0], rep[0, 1], rep[1, 1]))
    return out


def make_case(name, model, tn, rate, sigma_am, sigma_n, t_max, q=0, n_max=100):
    rate = mp.mpf(rate)
    n = int(mp.floor(mp.mpf(t_max) * rate)) + 1
    return dict(name=name, model=model, tn=mp.mpf(tn), rate=rate, dt=1 / rate, sigma_am=mp.mpf(sigma_am),
                sigma_n=mp.mpf(sigma_n), t_max=mp.mpf(t_max), q=mp.mpf(q), n_max=n_max, n=n)


# Well-conditioned settings (every estimator), then the square-root forms' stress cases.
CASES = [
    (make_case("app", "sine", 60, 2, 1, 0.3, 60, q=0, n_max=40), ["ls", "recursive", "memory", "kalman", "augmented", "consider"]),
    (make_case("linear_q", "linear", 30, 4, 2, 1, 30, q="0.001", n_max=10), ["ls", "memory", "kalman", "augmented", "consider"]),
    (make_case("ratio1e3", "sine", 60, 2, 1000, 1, 60), ["augmented", "kalman"]),
    (make_case("ratio1e6", "sine", 60, 2, "1e6", 1, 60), ["augmented"]),
    (make_case("ratio1e9", "sine", 60, 2, "1e9", 1, 60), ["augmented"]),
    (make_case("ratio1e12", "sine", 60, 2, "1e12", 1, 60), ["augmented"]),
    (make_case("ratio1e6_linear", "linear", 20, 5, "1e6", "0.5", 20, q="0.01"), ["augmented"]),
]

OUT_COLUMNS = ["case", "estimator", "model", "tn_s", "rate_hz", "sigma_am", "sigma_n", "t_max_s", "q", "n_max",
               "k", "t", "en", "v", "noise_11", "noise_12", "noise_22", "reported_11", "reported_12", "reported_22"]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "curves.csv")
    rows = []
    for case, kinds in CASES:
        for kind in kinds:
            curve = ls_curves(case) if kind == "ls" else filter_curves(case, kind)
            if kind == "recursive":
                check = ls_curves(case)
                worst = max(abs(a[2] - b[2]) + abs(a[3] - b[3]) for a, b in zip(curve, check))
                assert worst < mp.mpf(10) ** -30, ("recursive vs least squares", worst)
            if kind == "augmented" and case["q"] == 0:
                check = ls_curves(case, gls_sigma=case["sigma_am"])
                # The augmented filter's own covariance is the GLS covariance (r_true = r).
                worst = max(abs(a[7] - b[7]) / b[7] for a, b in zip(curve[5:], check[5:]))
                assert worst < mp.mpf(10) ** -25, ("augmented vs generalised least squares", worst)
            for row in curve:
                k = row[0]
                if k <= 5 or k % 10 == 0 or k == case["n"] - 1:
                    rows.append([case["name"], kind, case["model"], case["tn"], case["rate"], case["sigma_am"],
                                 case["sigma_n"], case["t_max"], case["q"], case["n_max"], k]
                                + [mp.nstr(x, 25) for x in row[1:]])
            print(case["name"], kind, "done", file=sys.stderr)
    with open(path, "w", newline="") as fh:
        fh.write("# Reference curves from tests/reference/make_references.py (mpmath, 90 digits); do not edit.\n")
        w = csv.writer(fh)
        w.writerow(OUT_COLUMNS)
        for r in rows:
            w.writerow([mp.nstr(x, 25) if isinstance(x, mp.mpf) else x for x in r])
    print(f"wrote {len(rows)} rows to {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
