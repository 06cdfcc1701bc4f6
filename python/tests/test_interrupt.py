"""Long calls release the GIL and stop on Ctrl+C."""

import os
import signal
import subprocess
import sys
import textwrap
import threading

import svme_lab

# A Monte Carlo of about 2e10 run × sample steps: minutes, unless interrupted.
LONG = textwrap.dedent(
    """
    import signal, sys, svme_lab
    # Python leaves SIGINT ignored when its parent did (a job started in the background
    # by a non-interactive shell): Ctrl+C is then Python's KeyboardInterrupt again.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    print("started", flush=True)
    try:
        svme_lab.mc(1_000_000, tn=600.0, rate=30.0, estimator="augmented")
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        sys.exit(3)
    sys.exit(0)
    """
)


def test_ctrl_c_interrupts_a_long_monte_carlo():
    p = subprocess.Popen([sys.executable, "-c", LONG], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "started"
    threading.Event().wait(1.0)
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        p.kill()
        raise AssertionError("Ctrl+C did not stop the Monte Carlo")
    assert p.returncode == 3, err
    assert "interrupted" in out


def test_other_threads_run_during_a_long_call():
    # One slice of a Monte Carlo (8 chunks of 64 runs, 60,001 samples each) runs with the
    # GIL released: the main thread keeps ticking meanwhile. Were the GIL held, it could
    # not tick at all until the slice ended.
    started, done = threading.Event(), threading.Event()
    ticks = []

    def work():
        started.set()
        svme_lab.mc(512, tn=600.0, rate=100.0, estimator="recursive", every=1000)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    while not done.is_set():
        ticks.append(1)
        done.wait(0.001)
    t.join()
    assert len(ticks) > 10
