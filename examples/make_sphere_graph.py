#!/usr/bin/env python3
"""Write a sphere-like 3D pose graph in g2o format (the shape of the standard sphere2500
benchmark): poses on `rings` rings of a sphere, `per_ring` poses each, visited ring after ring;
odometry edges between consecutive poses and loop closures between each pose and the pose at
the same longitude on the previous ring. Measurements are the true relative poses perturbed as
T_ab exp(n), n ~ N(0, diag(s_t^2 I3, s_r^2 I3)) in rigid's (v, w) tangent order, with the
matching information diag(1/s_t^2 I3, 1/s_r^2 I3). The vertices hold the dead-reckoned
estimate (odometry composed from the true first pose); --truth writes the true poses.

  make_sphere_graph.py --size small -o graph.g2o --truth truth.g2o
  make_sphere_graph.py --rings 50 --per-ring 50 -o sphere2500.g2o

Quaternions are stored x, y, z, w (g2o's order, and rigid's). numpy only.
"""
import argparse

import numpy as np

SIZES = {"small": (8, 12), "large": (50, 50)}


def hat(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def so3_exp(w):
    t = np.linalg.norm(w)
    if t < 1e-12:
        return np.eye(3) + hat(w)
    k = hat(w / t)
    return np.eye(3) + np.sin(t) * k + (1 - np.cos(t)) * k @ k


def se3_exp(xi):
    """exp of the twist (v, w): (exp(w), J_l(w) v)."""
    v, w = xi[:3], xi[3:]
    t = np.linalg.norm(w)
    if t < 1e-12:
        jl = np.eye(3) + hat(w) / 2
    else:
        k = hat(w / t)
        jl = np.eye(3) + (1 - np.cos(t)) / t * k + (t - np.sin(t)) / t * k @ k
    return so3_exp(w), jl @ v


def compose(a, b):
    return a[0] @ b[0], a[0] @ b[1] + a[1]


def inverse(a):
    return a[0].T, -a[0].T @ a[1]


def quat_xyzw(r):
    """Unit quaternion (x, y, z, w), w >= 0, of a rotation matrix (Shepperd)."""
    tr = np.trace(r)
    m = [tr, r[0, 0], r[1, 1], r[2, 2]]
    i = int(np.argmax(m))
    if i == 0:
        w = np.sqrt(1 + tr) / 2
        q = [(r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w), w]
    elif i == 1:
        x = np.sqrt(1 + 2 * r[0, 0] - tr) / 2
        q = [x, (r[0, 1] + r[1, 0]) / (4 * x), (r[0, 2] + r[2, 0]) / (4 * x), (r[2, 1] - r[1, 2]) / (4 * x)]
    elif i == 2:
        y = np.sqrt(1 + 2 * r[1, 1] - tr) / 2
        q = [(r[0, 1] + r[1, 0]) / (4 * y), y, (r[1, 2] + r[2, 1]) / (4 * y), (r[0, 2] - r[2, 0]) / (4 * y)]
    else:
        z = np.sqrt(1 + 2 * r[2, 2] - tr) / 2
        q = [(r[0, 2] + r[2, 0]) / (4 * z), (r[1, 2] + r[2, 1]) / (4 * z), z, (r[1, 0] - r[0, 1]) / (4 * z)]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return q if q[3] >= 0 else -q


def pose_text(p):
    q = quat_xyzw(p[0])
    return " ".join(repr(float(x)) for x in (*p[1], *q))


def sphere(rings, per_ring, radius):
    poses = []
    for r in range(rings):
        lat = -np.pi / 2 + np.pi * (r + 1) / (rings + 1)
        for k in range(per_ring):
            lon = 2 * np.pi * k / per_ring
            pos = radius * np.array([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)])
            # x along the direction of travel (east), z outward.
            z = pos / np.linalg.norm(pos)
            x = np.array([-np.sin(lon), np.cos(lon), 0.0])
            y = np.cross(z, x)
            poses.append((np.column_stack([x, y, z]), pos))
    return poses


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", choices=sorted(SIZES), help="preset (rings, per ring): small 8x12, large 50x50")
    ap.add_argument("--rings", type=int)
    ap.add_argument("--per-ring", type=int)
    ap.add_argument("--radius", type=float, default=10.0)
    ap.add_argument("--sigma-t", type=float, default=0.05, help="translation noise (m)")
    ap.add_argument("--sigma-r", type=float, default=0.01, help="rotation noise (rad)")
    ap.add_argument("--seed", type=int, default=2500)
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--truth", help="also write the true poses (g2o vertices)")
    a = ap.parse_args()
    rings, per_ring = SIZES[a.size] if a.size else (a.rings or 8, a.per_ring or 12)
    rng = np.random.default_rng(a.seed)
    truth = sphere(rings, per_ring, a.radius)
    n = len(truth)
    pairs = [(i, i + 1) for i in range(n - 1)] + [(i - per_ring, i) for i in range(per_ring, n)]
    sig = np.array([a.sigma_t] * 3 + [a.sigma_r] * 3)
    info = np.diag(1 / sig**2)
    edges = []
    for i, j in pairs:
        rel = compose(inverse(truth[i]), truth[j])
        edges.append((i, j, compose(rel, se3_exp(rng.normal(0.0, sig)))))
    odo = {i: m for i, j, m in edges if j == i + 1}
    est = [truth[0]]
    for i in range(n - 1):
        est.append(compose(est[-1], odo[i]))
    upper = " ".join(repr(float(info[r, c])) for r in range(6) for c in range(r, 6))
    with open(a.output, "w") as f:
        f.write(f"# sphere graph: {rings} rings x {per_ring} poses, seed {a.seed}, "
                f"sigma_t {a.sigma_t}, sigma_r {a.sigma_r}, radius {a.radius}\n")
        for i, p in enumerate(est):
            f.write(f"VERTEX_SE3:QUAT {i} {pose_text(p)}\n")
        for i, j, m in edges:
            f.write(f"EDGE_SE3:QUAT {i} {j} {pose_text(m)} {upper}\n")
    if a.truth:
        with open(a.truth, "w") as f:
            for i, p in enumerate(truth):
                f.write(f"VERTEX_SE3:QUAT {i} {pose_text(p)}\n")


if __name__ == "__main__":
    main()
