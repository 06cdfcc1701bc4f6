#!/usr/bin/env python3
"""The README's Monte Carlo workload in numpy, vectorised over runs, timed beside SVME Lab.

Workload (as `cargo bench --no-default-features --bench core -- "monte carlo"`): 1000 runs x
6001 samples (Tn = tracking time = 60 s at 100 Hz), sine SVME with sigma_am = 1 u, white noise
sigma_n = 1 u, Kalman filter with q = 0 (design noise r = sigma_n^2), statistics (sums of e, e^2,
v, v^2, e*v over the runs) at every sample. Like SVME Lab's McJob the timing includes the
filter's gain schedule. numpy's loop runs over the 6001 samples; each step is a handful of
array operations on the 1000 runs.

    python3 benches/mc_numpy.py                      # numpy alone
    python3 benches/mc_numpy.py --svme-lab target/release/svme-lab
        # also times `svme-lab mc` (one core with --serial, and all cores) in the same run,
        # interleaved with numpy, and prints the ratios

Needs numpy (pip install numpy).
"""

import argparse
import math
import subprocess
import sys
import time

import numpy as np

RUNS = 1000
RATE_HZ = 100.0
TN_S = 60.0
T_MAX_S = 60.0
SIGMA_AM = 1.0
SIGMA_N = 1.0
U0 = 10_000.0
U_DOT = -150.0


def gains(n, dt, r):
    """Kalman (q = 0) gain schedule after the two-point start: k1[k], k2[k] for k = 2..n-1."""
    p11, p12, p22 = r, r / dt, 2.0 * r / (dt * dt)
    k1 = np.empty(n)
    k2 = np.empty(n)
    for k in range(2, n):
        # Predict with F = [[1, dt], [0, 1]].
        a11 = p11 + 2.0 * dt * p12 + dt * dt * p22
        a12 = p12 + dt * p22
        a22 = p22
        s = a11 + r
        g1, g2 = a11 / s, a12 / s
        # Update (optimal gain: the Joseph form equals the short one).
        p11, p12, p22 = (1.0 - g1) * a11, (1.0 - g1) * a12, a22 - g2 * a12
        k1[k], k2[k] = g1, g2
    return k1, k2


def monte_carlo(seed):
    n = int(T_MAX_S * RATE_HZ * (1.0 + 1e-12) + 1e-9) + 1
    dt = 1.0 / RATE_HZ
    t = np.arange(n) / RATE_HZ
    truth = U0 + U_DOT * t
    shape = np.sin(2.0 * math.pi * t / TN_S)
    k1, k2 = gains(n, dt, SIGMA_N * SIGMA_N)
    rng = np.random.default_rng(seed)
    amp = SIGMA_AM * rng.standard_normal(RUNS)
    noise = SIGMA_N * rng.standard_normal((n, RUNS))
    sums = np.zeros((n, 5))
    z0 = truth[0] + amp * shape[0] + noise[0]
    u = truth[1] + amp * shape[1] + noise[1]
    v = (u - z0) / dt
    for k in range(1, n):
        if k >= 2:
            z = truth[k] + amp * shape[k] + noise[k]
            up = u + v * dt
            innov = z - up
            u = up + k1[k] * innov
            v = v + k2[k] * innov
        e = u - truth[k]
        ev = v - U_DOT
        sums[k] = (e.sum(), e @ e, ev.sum(), ev @ ev, e @ ev)
    return np.sqrt(sums[-1, 1] / RUNS), np.sqrt(sums[-1, 3] / RUNS)


def time_process(cmd):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=5, help="timed repeats of each (default 5)")
    ap.add_argument("--svme-lab", help="path of a release svme-lab binary to time beside numpy")
    args = ap.parse_args()
    if args.repeats < 1:
        sys.exit("--repeats must be >= 1")
    cmd = None
    if args.svme_lab:
        cmd = [args.svme_lab, "mc", "--shape", "sine", "--tn", str(TN_S), "--t-max", str(T_MAX_S),
               "--rate", str(RATE_HZ), "--noise", str(SIGMA_N), "--sigma-am", str(SIGMA_AM),
               "--estimator", "kalman", "--q", "0", "--runs", str(RUNS), "--every", "1"]
        time_process(cmd + ["--serial"])  # warm the file cache
    monte_carlo(0)
    times = {"numpy": [], "svme-lab mc --serial": [], "svme-lab mc": []}
    for rep in range(args.repeats):
        t0 = time.perf_counter()
        rms = monte_carlo(rep + 1)
        times["numpy"].append(time.perf_counter() - t0)
        if cmd:
            times["svme-lab mc --serial"].append(time_process(cmd + ["--serial"]))
            times["svme-lab mc"].append(time_process(cmd))
    print(f"numpy {np.__version__}, final RMS position {rms[0]:.4f} u, velocity {rms[1]:.4f} u/s (last repeat)")
    for name, ts in times.items():
        if ts:
            print(f"{name:22s} min {min(ts) * 1e3:8.1f} ms   max {max(ts) * 1e3:8.1f} ms   ({len(ts)} runs)")
    if cmd:
        np_best = min(times["numpy"])
        for name in ("svme-lab mc --serial", "svme-lab mc"):
            print(f"numpy / {name}: {np_best / min(times[name]):.1f}x (best against best, whole process)")


if __name__ == "__main__":
    main()
