#!/usr/bin/env python3
"""rigid.Rotation against scipy.spatial.transform.Rotation: the same calls on the same inputs in
one process, medians of repetitions, printed as a Markdown table (microseconds a call).

    PYTHONPATH=build/ci-clang/python /usr/bin/python3 python/bench_vs_scipy.py [--quick]
"""

import argparse
import os
import statistics
import sys
import timeit

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as SR

# This script's directory holds the package's sources (python/rigid without the extension): the
# built package on PYTHONPATH is the one to import.
_here = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _here]

import rigid  # noqa: E402
from rigid import Rotation as RR  # noqa: E402

SIZES = (1, 100, 100_000)
REPS = 15


def cases(n, rng):
    """(name, rigid call, SciPy call) on identical inputs; N = 1 uses single rotations."""
    shape = (3,) if n == 1 else (n, 3)
    rv = rng.normal(size=shape)
    ang = rng.uniform(-1.5, 1.5, size=shape)
    mats = SR.from_rotvec(rv).as_matrix()
    vecs = rng.normal(size=(3,) if n == 1 else (100_000, 3))
    rr, sr = RR.from_rotvec(rv), SR.from_rotvec(rv)
    rr2, sr2 = RR.from_rotvec(rv[::-1]), SR.from_rotvec(rv[::-1])
    apply_r = rr if n in (1, 100_000) else rr[0]
    apply_s = sr if n in (1, 100_000) else sr[0]
    return [
        ("from_rotvec", lambda: RR.from_rotvec(rv), lambda: SR.from_rotvec(rv)),
        ("as_rotvec", rr.as_rotvec, sr.as_rotvec),
        ("from_euler('ZXY')", lambda: RR.from_euler("ZXY", ang), lambda: SR.from_euler("ZXY", ang)),
        ("as_euler('ZXY')", lambda: rr.as_euler("ZXY"), lambda: sr.as_euler("ZXY")),
        ("from_matrix", lambda: RR.from_matrix(mats), lambda: SR.from_matrix(mats)),
        ("as_matrix", rr.as_matrix, sr.as_matrix),
        ("apply (1e5 vectors)" if n != 1 else "apply", lambda: apply_r.apply(vecs),
         lambda: apply_s.apply(vecs)),
        ("*", lambda: rr * rr2, lambda: sr * sr2),
        ("inv", rr.inv, sr.inv),
    ]


def calls_per_rep(f, target_s):
    """How many calls of f take about target_s."""
    f()
    number = 1
    while True:
        t = timeit.timeit(f, number=number)
        if t >= target_s / 4 or number >= 1 << 20:
            return max(1, int(number * target_s / max(t, 1e-9)))
        number *= 4


def compare(fr, fs, target_s, reps=None):
    """Medians (us a call) of rigid's and SciPy's repetitions, taken in alternation so that
    both see the same machine load, and the median of the per-repetition ratios."""
    reps = reps or REPS
    nr, ns = calls_per_rep(fr, target_s), calls_per_rep(fs, target_s)
    tr, ts = [], []
    for _ in range(reps):
        tr.append(timeit.timeit(fr, number=nr) / nr * 1e6)
        ts.append(timeit.timeit(fs, number=ns) / ns * 1e6)
    ratio = statistics.median(s / r for r, s in zip(tr, ts))
    return statistics.median(tr), statistics.median(ts), ratio, min(ts) / min(tr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="shorter repetitions (noisier)")
    args = ap.parse_args()
    target = 0.003 if args.quick else 0.01
    rng = np.random.default_rng(12345)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"rigid vs SciPy {scipy.__version__} (NumPy {np.__version__}, Python "
          f"{sys.version.split()[0]}, load average {load:.1f} on {os.cpu_count()} CPUs): "
          f"median us a call over {REPS} repetitions; speed-up: the median of SciPy / rigid "
          "over repetitions taken in alternation (and the ratio of the fastest repetitions, which "
          "a loaded machine disturbs least). N = 1 is a single rotation; 'apply' rotates "
          "10^5 vectors by one rotation at N = 100 and by 10^5 rotations at N = 10^5.\n")
    print("| call | N | rigid (us) | SciPy (us) | speed-up | of the fastest |")
    print("|---|---:|---:|---:|---:|---:|")
    for n in SIZES:
        for name, fr, fs in cases(n, rng):
            tr, ts, ratio, best = compare(fr, fs, target)
            print(f"| {name} | {n} | {tr:.2f} | {ts:.2f} | {ratio:.1f}x | {best:.1f}x |",
                  flush=True)


if __name__ == "__main__":
    main()
