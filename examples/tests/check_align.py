#!/usr/bin/env python3
"""CTest check of rigid-align on generated TUM trajectories with a known transform and noise.

Usage: check_align.py <path to rigid-align> <scratch dir>. The reference Q_k is a helix with a
turning attitude; the estimate is P_k = A^-1 Q_k (positions scaled for sim3), with Gaussian
noise on the positions and its timestamps shifted by a few ms. rigid-align must recover A,
report the ATE of the residuals under its alignment (recomputed here), an RPE of zero for
noiseless input, and reject bad files with status 2 naming the line. Standard library only.
"""
import json
import math
import os
import random
import subprocess
import sys

EXE, WORK = sys.argv[1], sys.argv[2]
os.makedirs(WORK, exist_ok=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def qmul(a, b):  # Hamilton product, (x, y, z, w)
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def qconj(q):
    return (-q[0], -q[1], -q[2], q[3])


def rotate(q, v):
    x, y, z, _ = qmul(qmul(q, (v[0], v[1], v[2], 0.0)), qconj(q))
    return (x, y, z)


def axis_angle(axis, angle):
    n = math.sqrt(sum(c * c for c in axis))
    s = math.sin(angle / 2) / n
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2))


def reference(n=300):
    poses = []
    for k in range(n):
        t = 1000.0 + k / 30.0
        s = k / 30.0
        p = (2 * math.cos(0.4 * s), 2 * math.sin(0.4 * s), 0.1 * s)
        q = qmul(axis_angle((0, 0, 1), 0.4 * s + 1.5), axis_angle((1, 0, 0), 0.2 * math.sin(s)))
        poses.append((t, p, q))
    return poses


A_Q = axis_angle((0.3, -0.5, 0.8), 0.9)
A_T = (1.5, -2.0, 0.7)


def estimate(ref, sigma=0.0, scale=1.0, dt=0.003, seed=1):
    """P_k = A^-1 Q_k, positions times `scale`, plus noise."""
    rng = random.Random(seed)
    inv = qconj(A_Q)
    out = []
    for t, p, q in ref:
        d = rotate(inv, tuple(p[i] - A_T[i] for i in range(3)))
        d = tuple(scale * d[i] + rng.gauss(0.0, sigma) for i in range(3))
        out.append((t + dt, d, qmul(inv, q)))
    return out


def write(name, poses, extra=None):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write("# timestamp tx ty tz qx qy qz qw\n")
        for t, p, q in poses:
            f.write("%.6f %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n" % ((t,) + p + q))
        if extra:
            f.write(extra)
    return path


def run(args):
    p = subprocess.run([EXE] + args, capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def run_json(args):
    rc, out, err = run(args + ["--json"])
    check(rc == 0, "%s: exit %d (%s)" % (args, rc, err.strip()))
    return json.loads(out) if rc == 0 else None


def angle_between(a, b):
    d = abs(sum(x * y for x, y in zip(a, b)))
    return 2 * math.acos(min(1.0, d))


def ate_stats(ref, est, res):
    """ATE under the reported alignment, by TUM's definitions."""
    al = res["alignment"]
    q, t, s = tuple(al["rotation_xyzw"]), al["translation"], al["scale"]
    e = []
    for (_, p, _), (_, pe, _) in zip(ref, est):
        m = rotate(q, pe)
        e.append(math.sqrt(sum((s * m[i] + t[i] - p[i]) ** 2 for i in range(3))))
    e.sort()
    n = len(e)
    med = e[n // 2] if n % 2 else 0.5 * (e[n // 2 - 1] + e[n // 2])
    return {"rmse": math.sqrt(sum(x * x for x in e) / n), "mean": sum(e) / n, "median": med,
            "max": max(e)}


ref = reference()
ref_path = write("ref.txt", ref)

# Noiseless: A recovered to rounding, zero ATE and RPE.
est = estimate(ref)
res = run_json([ref_path, write("est.txt", est)])
if res:
    check(res["pairs"] == len(ref), "noiseless: %d pairs" % res["pairs"])
    al = res["alignment"]
    check(angle_between(al["rotation_xyzw"], A_Q) < 1e-9, "noiseless: rotation of A")
    check(max(abs(a - b) for a, b in zip(al["translation"], A_T)) < 1e-9, "noiseless: t of A")
    check(res["ate"]["rmse"] < 1e-9 and res["ate"]["max"] < 1e-9, "noiseless: ATE %s" % res["ate"])
    check(res["rpe"]["max"] < 1e-9 and res["rpe"]["rotation"]["max"] < 1e-9,
          "noiseless: RPE %s" % res["rpe"])
    check(res["rpe"]["pairs"] == len(ref) - 30, "RPE over 1 s at 30 Hz: %d" % res["rpe"]["pairs"])

# Noise sigma per axis: the ATE is about sigma sqrt(3); it equals the residuals recomputed
# under the reported alignment; A is recovered to about sigma / sqrt(N).
sigma = 0.01
est = estimate(ref, sigma=sigma)
est_path = write("est_noisy.txt", est)
res = run_json([ref_path, est_path, "--align", "se3"])
if res:
    mine = ate_stats(ref, est, res)
    for k in ("rmse", "mean", "median", "max"):
        check(abs(res["ate"][k] - mine[k]) < 1e-9, "noisy: ATE %s %g vs %g" % (k, res["ate"][k], mine[k]))
    check(0.8 < res["ate"]["rmse"] / (sigma * math.sqrt(3)) < 1.2, "noisy: ATE rmse %g" % res["ate"]["rmse"])
    check(angle_between(res["alignment"]["rotation_xyzw"], A_Q) < 5e-3, "noisy: rotation of A")
    # Two independent position errors: the RPE translation is about sigma sqrt(6).
    check(0.7 < res["rpe"]["rmse"] / (sigma * math.sqrt(6)) < 1.3, "noisy: RPE rmse %g" % res["rpe"]["rmse"])
    check(res["alignment"]["scale"] == 1.0, "se3: scale 1")

# A scaled estimate: sim3 finds the scale 1 / 0.5 and a zero ATE; se3 cannot.
est = estimate(ref, scale=0.5)
scaled_path = write("est_scaled.txt", est)
res = run_json([ref_path, scaled_path, "--align", "sim3"])
if res:
    check(abs(res["alignment"]["scale"] - 2.0) < 1e-9, "sim3: scale %g" % res["alignment"]["scale"])
    check(res["ate"]["rmse"] < 1e-8, "sim3: ATE %g" % res["ate"]["rmse"])
res = run_json([ref_path, scaled_path, "--align", "se3"])
if res:
    check(res["ate"]["rmse"] > 0.1, "se3 on a scaled estimate: ATE %g" % res["ate"]["rmse"])

# --align none: the raw position differences.
res = run_json([ref_path, scaled_path, "--align", "none"])
if res:
    mine = ate_stats(ref, est, res)
    check(abs(res["ate"]["rmse"] - mine["rmse"]) < 1e-9, "none: ATE rmse")
    check(res["alignment"]["rotation_xyzw"] == [0, 0, 0, 1], "none: identity")

# Association: 15 ms late (poses 33 ms apart) is inside the default 20 ms, outside 10 ms.
late = write("est_late.txt", estimate(ref, dt=0.015))
rc, out, err = run([ref_path, late, "--max-diff", "0.01"])
check(rc == 2 and "max-diff" in err, "late: exit %d, %s" % (rc, err.strip()))
res = run_json([ref_path, late])
if res:
    check(res["pairs"] == len(ref), "late within 20 ms: %d pairs" % res["pairs"])
    check(res["ate"]["rmse"] < 1e-9, "late: ATE %g" % res["ate"]["rmse"])
# Half the estimate's poses: each pairs with its own reference pose.
res = run_json([ref_path, write("est_half.txt", estimate(ref)[::2])])
if res:
    check(res["pairs"] == len(ref) // 2 and res["ate"]["rmse"] < 1e-9, "half: %d" % res["pairs"])

# Bad files exit 2 naming the line.
bad = write("bad_count.txt", ref[:2], "1000.2 1 2 3 0 0 0\n")
rc, out, err = run([ref_path, bad])
check(rc == 2 and "line 4" in err and "expected 8 numbers" in err, "bad count: %d %s" % (rc, err))
bad = write("bad_number.txt", ref[:3], "1000.2 1 2 x 0 0 0 1\n")
rc, out, err = run([bad, ref_path])
check(rc == 2 and "line 5" in err and "'x'" in err, "bad number: %d %s" % (rc, err))
bad = write("bad_quat.txt", ref[:1], "1000.2 1 2 3 0 0 0 0\n")
rc, out, err = run([bad, ref_path])
check(rc == 2 and "line 3" in err and "zero" in err, "zero quaternion: %d %s" % (rc, err))
rc, out, err = run([ref_path, os.path.join(WORK, "missing.txt")])
check(rc == 2 and "cannot open" in err, "missing file: %d %s" % (rc, err))
rc, out, err = run([ref_path, est_path, "--align", "affine"])
check(rc == 2, "bad --align: %d" % rc)
# Collinear positions cannot be aligned.
line = [(t, (0.1 * k, 0.0, 0.0), q) for k, (t, _, q) in enumerate(ref)]
rc, out, err = run([write("line_ref.txt", line), write("line_est.txt", line)])
check(rc == 2 and "collinear" in err, "collinear: %d %s" % (rc, err))

# Text output names the figures.
rc, out, err = run([ref_path, est_path])
check(rc == 0 and "ATE (m)" in out and "RPE" in out, "text output")

# --plot writes a PNG (skipped when no python3 with matplotlib is there to draw it).
png = os.path.join(WORK, "align.png")
if os.path.exists(png):
    os.remove(png)
rc, out, err = run([ref_path, est_path, "--plot", png])
if rc == 1 and "matplotlib" in err:
    print("--plot skipped: no matplotlib")
else:
    with open(png, "rb") as f:
        check(rc == 0 and f.read(8) == b"\x89PNG\r\n\x1a\n", "--plot: PNG (rc %d)" % rc)

print("%d failure(s)" % len(failures) if failures else "all rigid-align checks passed")
sys.exit(1 if failures else 0)
