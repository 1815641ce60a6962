#!/usr/bin/python3
"""Reference vectors of SciPy's Rotation.mean and Rotation.align_vectors for the tests of
rigid/average.hpp and rigid/align.hpp.

Run with Debian's python3 (python3-scipy 1.10) from this directory:
    /usr/bin/python3 gen_algorithms_scipy.py
It writes mean_scipy.csv and align_vectors_scipy.csv. Every row is `case,role,v0..v8` (unused
values empty). mean: role `in` rows hold a quaternion (x, y, z, w) and its weight in v4; the
`mean` row holds SciPy's mean quaternion. align_vectors: `a` and `b` rows hold a vector and
(v3) its weight; `rot` the quaternion (x, y, z, w), `rssd` the root-sum-square distance
(SciPy 1.10 returns it as its second value), `sens` the 3x3 sensitivity matrix, row-major.
"""
import numpy as np
from scipy.spatial.transform import Rotation

rng = np.random.default_rng(20260101)


def fmt(values):
    vals = [repr(float(v)) for v in values]
    return ",".join(vals + [""] * (9 - len(vals)))


def canonical(q):
    return -q if q[3] < 0 else q


with open("mean_scipy.csv", "w") as f:
    f.write("case,role,v0,v1,v2,v3,v4,v5,v6,v7,v8\n")
    case = 0
    for n in (1, 2, 3, 5, 10, 40):
        for spread in (0.1, 1.0, 2.5):
            for weighted in (False, True):
                center = Rotation.random(random_state=rng)
                rv = rng.normal(size=(n, 3)) * spread / np.sqrt(3)
                rots = center * Rotation.from_rotvec(rv)
                q = rots.as_quat()
                # Random signs: the mean must not depend on them.
                q *= rng.choice([-1.0, 1.0], size=(n, 1))
                w = rng.uniform(0.1, 3.0, size=n) if weighted else np.ones(n)
                m = Rotation.from_quat(q).mean(weights=w if weighted else None).as_quat()
                for i in range(n):
                    f.write(f"{case},in,{fmt(list(q[i]) + [w[i]])}\n")
                f.write(f"{case},mean,{fmt(canonical(m))}\n")
                case += 1

with open("align_vectors_scipy.csv", "w") as f:
    f.write("case,role,v0,v1,v2,v3,v4,v5,v6,v7,v8\n")
    case = 0
    for n in (2, 3, 4, 10, 50):
        for noise in (0.0, 0.01, 0.3):
            for weighted in (False, True):
                r = Rotation.random(random_state=rng)
                b = rng.normal(size=(n, 3))
                a = r.apply(b) + noise * rng.normal(size=(n, 3))
                w = rng.uniform(0.1, 3.0, size=n) if weighted else np.ones(n)
                est, rssd, sens = Rotation.align_vectors(
                    a, b, weights=w if weighted else None, return_sensitivity=True)
                for i in range(n):
                    f.write(f"{case},a,{fmt(list(a[i]) + [w[i]])}\n")
                for i in range(n):
                    f.write(f"{case},b,{fmt(list(b[i]) + [w[i]])}\n")
                f.write(f"{case},rot,{fmt(canonical(est.as_quat()))}\n")
                f.write(f"{case},rssd,{fmt([rssd])}\n")
                f.write(f"{case},sens,{fmt(np.asarray(sens).ravel())}\n")
                case += 1
