"""A design study larger than one sweep, on a Dask cluster.

Four parameters: the white noise σ_n and the process noise q of the Kalman filter (outer
grid) by the correlation interval Tn and the revisit rate (each outer point's sweep) —
16 × 80 × 80 = 102,400 grid points by default. The work is split into chunks (one outer
point, a block of y rows of its sweep: ``svme_lab.sweep(rows=...)``), mapped over a
``dask.distributed`` cluster, reassembled into ``value[noise, q, rate, tn]``, and compared
with the same grid computed in this one process. A small grid is checked equal to
``svme_lab.sweep`` called directly, bit for bit.

    python examples/dask_sweep.py                       # a LocalCluster, one worker per core
    python examples/dask_sweep.py --scheduler tcp://host:8786   # a running cluster
    python examples/dask_sweep.py --small               # CI: a small grid, quick

On a real cluster: ``dask scheduler`` on one machine, ``dask worker tcp://host:8786`` on
each of the others (each with ``pip install ./python`` done), then ``--scheduler``.
"""

from __future__ import annotations

import argparse
import itertools
import os
import sys
import time

import numpy as np

import svme_lab

METRIC = "total_rms_vel"
ESTIMATOR = "kalman"


def grid(small: bool):
    """The outer values and the inner sweep axes."""
    if small:
        return [0.3, 1.0], [1e-3, 1e-2], "tn:10..100:log:12", "rate:0.5..5:log:10", 4
    return [0.1, 0.3, 1.0, 3.0], [1e-4, 1e-3, 1e-2, 1e-1], "tn:10..300:log:80", "rate:0.5..20:log:80", 10


def chunk(noise: float, q: float, x: str, y: str, start: int, stop: int):
    """One task: rows start … stop − 1 of one outer point's sweep, on one thread (the
    cluster's workers are the parallelism); returns the block and its compute time, s."""
    t0 = time.perf_counter()
    r = svme_lab.sweep(x=x, y=y, metric=METRIC, estimator=ESTIMATOR, noise=noise, q=q, rows=(start, stop),
                       parallel=False)
    return r["value"], time.perf_counter() - t0


def tasks(noises, qs, x, y, rows_per_chunk):
    ny = int(y.rsplit(":", 1)[1])
    for (i, noise), (j, q) in itertools.product(enumerate(noises), enumerate(qs)):
        for start in range(0, ny, rows_per_chunk):
            yield (i, j, start), (noise, q, x, y, start, min(start + rows_per_chunk, ny))


def assemble(noises, qs, x, y, results):
    nx, ny = int(x.rsplit(":", 1)[1]), int(y.rsplit(":", 1)[1])
    value = np.full((len(noises), len(qs), ny, nx), np.nan)
    compute_s = 0.0
    for (i, j, start), (block, seconds) in results:
        value[i, j, start:start + block.shape[0], :] = block
        compute_s += seconds
    return value, compute_s


def run_dask(client, noises, qs, x, y, rows_per_chunk):
    keys, args = zip(*tasks(noises, qs, x, y, rows_per_chunk))
    futures = client.map(chunk, *zip(*args), pure=False)
    blocks = client.gather(futures)
    value, compute_s = assemble(noises, qs, x, y, zip(keys, blocks))
    return value, compute_s, len(keys)


def _nothing(i):
    return i


def run_here(noises, qs, x, y, rows_per_chunk):
    results = [(k, chunk(*a)) for k, a in tasks(noises, qs, x, y, rows_per_chunk)]
    return assemble(noises, qs, x, y, results)


def same(a, b):
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (default: start a LocalCluster)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster worker processes")
    ap.add_argument("--small", action="store_true", help="a small grid (CI)")
    args = ap.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    noises, qs, x, y, rows_per_chunk = grid(args.small)
    t0 = time.perf_counter()
    if args.scheduler:
        cluster = None
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    t_start = time.perf_counter() - t0
    try:
        workers = len(client.scheduler_info()["workers"])
        # 1. A small grid through the chunked path equals svme_lab.sweep called directly.
        sn, sq, sx, sy, srows = grid(True)
        small, _, _ = run_dask(client, sn[:1], sq[:1], sx, sy, 3)
        direct = svme_lab.sweep(x=sx, y=sy, metric=METRIC, estimator=ESTIMATOR, noise=sn[0], q=sq[0])["value"]
        if not same(small[0, 0], direct):
            print("MISMATCH: the chunked sweep differs from svme_lab.sweep", file=sys.stderr)
            return 1
        # 2. The whole study on the cluster, then in this process.
        t0 = time.perf_counter()
        value, worker_s, n_tasks = run_dask(client, noises, qs, x, y, rows_per_chunk)
        t_dask = time.perf_counter() - t0
        t0 = time.perf_counter()
        here, _ = run_here(noises, qs, x, y, rows_per_chunk)
        t_here = time.perf_counter() - t0
        # 3. Empty tasks: Dask's own round trip per task (scheduling, pickling, transfer).
        t0 = time.perf_counter()
        client.gather(client.map(_nothing, range(n_tasks), pure=False))
        t_empty = time.perf_counter() - t0
        if not same(value, here):
            print("MISMATCH: the cluster's grid differs from this process's", file=sys.stderr)
            return 1
        points = value.size
        print(f"grid: {len(noises)} noise × {len(qs)} q × {x} × {y} = {points} points, {n_tasks} tasks")
        print(f"cluster: {workers} workers ({'scheduler ' + args.scheduler if args.scheduler else 'LocalCluster'}), "
              f"started in {t_start:.2f} s")
        print(f"one process, one thread: {t_here:.3f} s ({t_here / points * 1e6:.1f} µs per point)")
        print(f"dask: {t_dask:.3f} s wall for {n_tasks} tasks; on the workers {worker_s:.3f} s of compute in all "
              f"({worker_s / n_tasks * 1e3:.1f} ms per task)")
        print(f"dask overhead: {n_tasks} empty tasks take {t_empty:.3f} s ({t_empty / n_tasks * 1e3:.2f} ms per task); "
              f"wall − compute/workers = {t_dask - worker_s / workers:.3f} s")
        print(f"speed-up over one process: {t_here / t_dask:.2f}× with {workers} workers "
              f"(cores here: {os.cpu_count()}, load average {os.getloadavg()[0]:.1f})")
        print("equal: chunked small grid == svme_lab.sweep; cluster grid == one-process grid")
        finite = value[np.isfinite(value)]
        print(f"{METRIC} ({ESTIMATOR}): {finite.min():.4g} … {finite.max():.4g} u/s")
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
