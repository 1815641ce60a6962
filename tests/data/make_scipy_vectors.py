#!/usr/bin/python3
"""The SciPy reference vectors of rigid's tests, written next to this script.

Run with Debian's python3 and SciPy 1.10 (python3-scipy): /usr/bin/python3 make_scipy_vectors.py

- euler_scipy.csv: the 12 intrinsic (upper-case) sequences. Its inputs (seq, a0, a1, a2 and
  the near_lock flag) are the file's own first columns, drawn once when the file was made; the
  script keeps them and recomputes every SciPy column from them (matrix, quaternion, principal
  angles), so running it reproduces the file.
- euler_scipy_extrinsic.csv: the 12 extrinsic (lower-case) sequences at and near gimbal lock,
  where SciPy's principal solution zeroes the last angle of the sequence as written; inputs
  from a fixed seed.
- slerp_scipy.csv: keyframes ("key" rows: time and rotation) and SciPy's
  Slerp(times, rotations)(t) at times inside them ("eval" rows), the keyframe times included.
- so3_scipy.csv: modified Rodrigues parameters (as_mrp: the set with norm <= 1) and powers
  r**t, which SciPy 1.10 does not have yet: computed as its later __pow__ defines them,
  from_rotvec(t * as_rotvec()). Inputs: random rotations, angles near and at pi, small angles.

Floats are written as Python's repr (the shortest string that reads back to the same double).
"""
import csv
import os
import warnings

import numpy as np
from scipy.spatial.transform import Rotation

HERE = os.path.dirname(os.path.abspath(__file__))
SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]


def fmt(x):
    return repr(float(x))


def canonical(xyzw):
    """The representative of +-q with w > 0, or at w = 0 the first non-zero of x, y, z > 0."""
    x, y, z, w = xyzw
    first = w if w != 0 else (x if x != 0 else (y if y != 0 else z))
    return -xyzw if first < 0 else xyzw


def scipy_columns(seq, angles):
    """Matrix (row-major), quaternion (w, x, y, z; canonical, w >= 0 and at w = 0 the first
    non-zero component positive, as as_quat(canonical=True) of later SciPy) and principal angles
    of SciPy for seq."""
    r = Rotation.from_euler(seq, angles)
    m = r.as_matrix()
    x, y, z, w = canonical(r.as_quat())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "Gimbal lock detected": expected at the lock rows
        p = r.as_euler(seq)
    return [m[i, j] for i in range(3) for j in range(3)], [w, x, y, z], list(p)


def write_intrinsic():
    path = os.path.join(HERE, "euler_scipy.csv")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    out = [header]
    for row in body:
        seq, a, near_lock = row[0], [float(v) for v in row[1:4]], row[-1]
        m, q, p = scipy_columns(seq, a)
        out.append([seq] + row[1:4] + [fmt(v) for v in m + q + p] + [near_lock])
    with open(path, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(out)


def write_extrinsic():
    """Per extrinsic sequence: 4 rows exactly at each lock value of the middle angle and 4 at
    each of lock +- 1e-3, 1e-5 and 1e-6 (beyond SciPy's 1e-7 lock window, so both libraries
    treat them as regular), outer angles uniform in (-pi, pi)."""
    rng = np.random.default_rng(20261222)
    out = [["seq", "e0", "e1", "e2", "R00", "R01", "R02", "R10", "R11", "R12", "R20", "R21",
            "R22", "qw", "qx", "qy", "qz", "p0", "p1", "p2", "at_lock"]]
    for upper in SEQUENCES:
        seq = upper.lower()
        locks = [0.0, np.pi] if seq[0] == seq[2] else [-np.pi / 2, np.pi / 2]
        for lock in locks:
            for d in [0.0, 1e-3, -1e-3, 1e-5, -1e-5, 1e-6, -1e-6]:
                mid = lock + d
                if seq[0] == seq[2] and not 0.0 <= mid <= np.pi:
                    continue
                for _ in range(4 if d == 0.0 else 1):
                    e = [rng.uniform(-np.pi, np.pi), mid, rng.uniform(-np.pi, np.pi)]
                    m, q, p = scipy_columns(seq, e)
                    out.append([seq] + [fmt(v) for v in e + m + q + p] + [int(d == 0.0)])
    with open(os.path.join(HERE, "euler_scipy_extrinsic.csv"), "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(out)


def write_so3():
    rng = np.random.default_rng(20261223)
    rots = list(Rotation.random(12, random_state=7))
    for k in [1, 4, 8, 12]:  # angle pi - 10^-k about a random axis
        u = rng.normal(size=3)
        rots.append(Rotation.from_rotvec((np.pi - 10.0 ** -k) * u / np.linalg.norm(u)))
    rots += [Rotation.from_quat([0.0, 0.6, -0.8, 0.0]), Rotation.from_quat([0.0, 0.0, 0.0, 1.0]),
             Rotation.from_rotvec([1e-9, -2e-9, 3e-9])]
    out = [["kind", "qx", "qy", "qz", "qw", "t", "o0", "o1", "o2", "o3"]]
    for r in rots:
        q = canonical(r.as_quat())
        out.append(["mrp"] + [fmt(v) for v in q] + ["0"] + [fmt(v) for v in r.as_mrp()] + ["0"])
        for t in [0.5, -0.5, 0.3, 1.7, -2.25, 2.0, 3.0, -1.0]:
            if abs(r.magnitude() - np.pi) < 1e-6:
                continue  # at and near pi the axis of log (and the power) is ill-conditioned
            p = canonical(Rotation.from_rotvec(t * r.as_rotvec()).as_quat())
            out.append(["pow"] + [fmt(v) for v in q] + [fmt(t)] + [fmt(v) for v in p])
    with open(os.path.join(HERE, "so3_scipy.csv"), "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(out)


def write_slerp():
    from scipy.spatial.transform import Slerp

    times = np.array([-1.0, 0.5, 0.75, 2.0, 3.5])
    keys = Rotation.random(len(times), random_state=11)
    rng = np.random.default_rng(20261224)
    ts = np.sort(np.concatenate([times, rng.uniform(times[0], times[-1], 40)]))
    out = [["kind", "t", "qx", "qy", "qz", "qw"]]
    for t, r in zip(times, keys):
        out.append(["key", fmt(t)] + [fmt(v) for v in canonical(r.as_quat())])
    for t, r in zip(ts, Slerp(times, keys)(ts)):
        out.append(["eval", fmt(t)] + [fmt(v) for v in canonical(r.as_quat())])
    with open(os.path.join(HERE, "slerp_scipy.csv"), "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(out)


if __name__ == "__main__":
    write_intrinsic()
    write_extrinsic()
    write_so3()
    write_slerp()
