#!/usr/bin/python3
"""SciPy's values for the SciPy section of tests/test_migration.cpp, written next to this script.

Run with Debian's python3 and SciPy 1.10 (python3-scipy): /usr/bin/python3 make_migration_scipy.py

migration_scipy.csv: one row per rotation, named by its first column: rotations from a fixed seed, a few near a half turn, and two at the Z-X-Y
gimbal lock of either case, each as SciPy 1.10 returns it: as_quat() (x, y, z, w, scalar last),
as_euler("ZXY") (upper case: intrinsic), as_euler("zxy") (lower case: extrinsic, about the fixed
axes, z first) and as_rotvec(). The test reproduces each column from the quaternion with rigid.
SciPy warns at the locks ("Gimbal lock detected"); the warning is silenced here, the angles are
kept (third angle zero).

Floats are written as Python's repr (the shortest string that reads back to the same double).
"""
import csv
import os
import warnings

import numpy as np
from scipy.spatial.transform import Rotation

HERE = os.path.dirname(os.path.abspath(__file__))


def rotations():
    rng = np.random.default_rng(20261222)
    out = [("random", r) for r in Rotation.random(12, random_state=rng)]
    # Near a half turn (|rotvec| just below pi) about random axes.
    for _ in range(3):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        out.append(("near_pi", Rotation.from_rotvec((np.pi - 1e-6) * axis)))
    # The Z-X-Y locks: intrinsic middle angle (roll) +pi/2, extrinsic middle angle -pi/2.
    out.append(("lock_ZXY", Rotation.from_euler("ZXY", [0.7, np.pi / 2, -0.2])))
    out.append(("lock_zxy", Rotation.from_euler("zxy", [-1.1, -np.pi / 2, 0.4])))
    return out


def main():
    path = os.path.join(HERE, "migration_scipy.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["case", "qx", "qy", "qz", "qw", "ZXY0", "ZXY1", "ZXY2", "zxy0", "zxy1", "zxy2",
                    "rv0", "rv1", "rv2"])
        for case, r in rotations():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                upper = r.as_euler("ZXY")
                lower = r.as_euler("zxy")
            row = list(r.as_quat()) + list(upper) + list(lower) + list(r.as_rotvec())
            w.writerow([case] + [repr(float(x)) for x in row])


if __name__ == "__main__":
    main()
