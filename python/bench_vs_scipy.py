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


def median_us(f, target_s):
    f()
    number = 1
    while True:  # calls per repetition: about target_s of work
        t = timeit.timeit(f, number=number)
        if t >= target_s / 5 or number >= 1 << 20:
            break
        number *= 4
    number = max(1, int(number * target_s / max(t, 1e-9) / 1))
    reps = timeit.repeat(f, number=number, repeat=7)
    return statistics.median(reps) / number * 1e6


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="shorter repetitions (noisier)")
    args = ap.parse_args()
    target = 0.005 if args.quick else 0.02
    rng = np.random.default_rng(12345)
    print(f"rigid vs SciPy {scipy.__version__} (NumPy {np.__version__}, Python "
          f"{sys.version.split()[0]}): median us per call over 7 repetitions; speed-up = "
          f"SciPy / rigid. N = 1 is a single rotation; 'apply' rotates 10^5 vectors by one "
          f"rotation at N = 100 and by 10^5 rotations at N = 10^5.\n")
    print("| call | N | rigid (us) | SciPy (us) | speed-up |")
    print("|---|---:|---:|---:|---:|")
    for n in SIZES:
        for name, fr, fs in cases(n, rng):
            tr, ts = median_us(fr, target), median_us(fs, target)
            print(f"| {name} | {n} | {tr:.2f} | {ts:.2f} | {ts / tr:.1f}x |", flush=True)


if __name__ == "__main__":
    main()
