#!/usr/bin/env python3
"""CTest check of rigid-posegraph on the small sphere graph.

Usage: check_posegraph.py <rigid-posegraph> <make_sphere_graph.py> <plot_posegraph.py> <dir>
Run with an interpreter that has numpy (/usr/bin/python3).

1. The optimum with rigid's SE3Manifold and with Ceres's EigenQuaternionManifold x Euclidean
   (autodiff) has the same final cost to 1e-9 relative.
2. The optimum against the generating truth. Bounds from the noise (sigma_t, sigma_r per
   component): the final cost is the chi-square of the residuals, 2 F ~ chi2(6 m - 6 (n - 1))
   at the optimum (m edges, n poses, one fixed), so |2 F - dof| < 5 sqrt(2 dof); the pose
   errors are at most those of dead reckoning, a random walk of k steps from the fixed pose:
   rotation error < 5 sigma_r sqrt(3 k), position error < 5 (sigma_t + sigma_r D) sqrt(3 k)
   with D the sphere's diameter (the lever arm of a rotation error); and the RMS position
   error is below that of the initial (odometry) estimate.
3. Bad input exits 2 and names the line.
4. The plot script writes a PNG (skipped without matplotlib).
"""
import math
import os
import subprocess
import sys

import numpy as np

binary, gen, plot, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
graph, truth = os.path.join(work, "small.g2o"), os.path.join(work, "truth.g2o")
SIGMA_T, SIGMA_R, RADIUS = 0.05, 0.01, 10.0
subprocess.run([sys.executable, gen, "--size", "small", "-o", graph, "--truth", truth,
                "--sigma-t", str(SIGMA_T), "--sigma-r", str(SIGMA_R), "--radius", str(RADIUS)],
               check=True)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(manifold):
    out = os.path.join(work, f"opt_{manifold}.g2o")
    r = subprocess.run([binary, graph, "-o", out, "--manifold", manifold], capture_output=True,
                       text=True)
    check(r.returncode == 0, f"{manifold}: exit 0 ({r.stderr.strip()})")
    summary = dict(line.split(" ", 1) for line in r.stdout.strip().splitlines())
    return out, summary


def poses(path):
    out = {}
    with open(path) as f:
        for line in f:
            p = line.split()
            if p and p[0] == "VERTEX_SE3:QUAT":
                x, y, z, w = (float(v) for v in p[5:9])
                r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                              [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                              [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
                out[int(p[1])] = (r, np.array([float(v) for v in p[2:5]]))
    return out


opt_rigid, s_rigid = run("rigid")
opt_ceres, s_ceres = run("ceres")
f_rigid, f_ceres = float(s_rigid["final_cost"]), float(s_ceres["final_cost"])
check(abs(f_rigid - f_ceres) <= 1e-9 * f_ceres,
      f"same final cost: rigid {f_rigid!r}, ceres {f_ceres!r} (rel {abs(f_rigid - f_ceres) / f_ceres:.1e})")

t, est, init = poses(truth), poses(opt_rigid), poses(graph)
n, m = len(t), int(s_rigid["edges"])
dof = 6 * m - 6 * (n - 1)
check(abs(2 * f_rigid - dof) < 5 * math.sqrt(2 * dof), f"chi-square: 2F = {2 * f_rigid:.1f}, dof {dof}")
worst_r = worst_p = 0.0
for k in range(n):
    rt, pt = t[k]
    re, pe = est[k]
    c = max(-1.0, min(1.0, (np.trace(rt.T @ re) - 1) / 2))
    er, ep = math.acos(c), float(np.linalg.norm(pe - pt))
    steps = max(k, 1)
    br = 5 * SIGMA_R * math.sqrt(3 * steps)
    bp = 5 * (SIGMA_T + SIGMA_R * 2 * RADIUS) * math.sqrt(3 * steps)
    if er > br or ep > bp:
        check(False, f"pose {k}: rotation error {er:.3g} (bound {br:.3g}), position {ep:.3g} (bound {bp:.3g})")
    worst_r, worst_p = max(worst_r, er), max(worst_p, ep)
rms = lambda ps: math.sqrt(sum(float(np.linalg.norm(ps[k][1] - t[k][1])) ** 2 for k in range(n)) / n)
check(rms(est) < rms(init), f"RMS position error {rms(init):.3g} (odometry) -> {rms(est):.3g} m")
print(f"worst pose errors: rotation {worst_r:.3g} rad, position {worst_p:.3g} m")

# Bad input: each case exits 2 and names the line.
with open(graph) as f:
    lines = f.read().splitlines()
vertex = next(i for i, l in enumerate(lines) if l.startswith("VERTEX"))
edge = next(i for i, l in enumerate(lines) if l.startswith("EDGE"))


def with_line(i, text):
    bad = list(lines)
    bad[i] = text
    return bad


e = lines[edge].split()
neg = e[:10] + ["-1"] + e[11:]  # the first information entry
cases = {
    "unknown tag": (with_line(vertex, "VERTEX_SE2 0 1 2 3"), vertex),
    "bad number": (with_line(vertex, "VERTEX_SE3:QUAT 0 1 2 x 0 0 0 1"), vertex),
    "non-unit quaternion": (with_line(vertex, "VERTEX_SE3:QUAT 0 1 2 3 0 0 0 2"), vertex),
    "information not positive definite": (with_line(edge, " ".join(neg)), edge),
    "missing information": (with_line(edge, " ".join(e[:20])), edge),
}
for name, (text, i) in cases.items():
    path = os.path.join(work, "bad.g2o")
    with open(path, "w") as f:
        f.write("\n".join(text) + "\n")
    r = subprocess.run([binary, path, "-o", os.path.join(work, "bad_out.g2o")], capture_output=True,
                       text=True)
    check(r.returncode == 2 and f"line {i + 1}:" in r.stderr,
          f"{name}: exit {r.returncode}, '{r.stderr.strip()}'")

png = os.path.join(work, "posegraph.png")
r = subprocess.run([sys.executable, plot, graph, opt_rigid, png, "--truth", truth])
if r.returncode == 77:
    print("plot skipped: no matplotlib")
else:
    with open(png, "rb") as f:
        check(r.returncode == 0 and f.read(8) == b"\x89PNG\r\n\x1a\n", "plot: PNG written")

print("FAILURES: %d" % len(failures) if failures else "all checks passed")
sys.exit(1 if failures else 0)
