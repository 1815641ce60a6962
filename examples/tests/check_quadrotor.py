#!/usr/bin/env python3
"""CTest check of quadrotor-sim: hover holds, perturbations and steps settle, the circle tracks.

Usage: check_quadrotor.py <path to quadrotor-sim>. Tolerances (stated here and in the
report): exact hover holds to 1e-9 m with every rotor at sqrt(m g / (4 k_F)); a 10/-5/20 deg
attitude upset returns to within 1 mm in 6 s; the 3D and planar steps settle to 2% in under
3.5 s and end within 1 mm with tilt under the 30 deg command limit; the circle
(r = 0.5 m, 1 rad/s) is tracked within 2 cm after the first turn; the spline figure eight's
yaw lags by (kd/kp) psi_dot without the angular feed-forward and by under 5% of that with it;
the planar model on SE2 agrees with the 3D model restricted to the plane to the error of their
fourth-order integrators (derived below). Standard library only.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

EXE = sys.argv[1]
failures = []
tmp = tempfile.mkdtemp()


def sim(args):
    path = os.path.join(tmp, "sim.csv")
    p = subprocess.run([EXE, "-o", path] + args, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        failures.append("%s: rc %d %s" % (args, p.returncode, p.stderr))
        return {}, []
    summary = {}
    for line in p.stdout.splitlines():
        k, _, v = line.partition(": ")
        summary[k] = v
    with open(path, newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return summary, rows


def num(summary, key):
    return float(summary[key].split()[0])


def check(cond, what):
    if not cond:
        failures.append(what)


m, g, kf = 0.5, 9.81, 5.57e-6  # the documented defaults
w_hover = math.sqrt(m * g / (4 * kf))

s, rows = sim(["--trajectory", "hover"])
if rows:
    check(len(rows) == 601, "hover: 6 s at 0.01 s gives 601 rows, got %d" % len(rows))
    check(list(rows[0])[:4] == ["t", "x", "y", "z"] and len(rows[0]) == 17, "3D columns")
    check(max(abs(r[k]) for r in rows for k in "xyz") < 1e-9, "hover holds to 1e-9 m")
    check(all(abs(r["w%d" % i] - w_hover) < 1e-6 * w_hover for r in rows for i in range(1, 5)),
          "hover rotor speeds are sqrt(m g / 4 k_F) = %g" % w_hover)

s, rows = sim(["--trajectory", "hover", "--roll0", "10", "--pitch0", "-5", "--yaw0", "20"])
if s:
    check(num(s, "final error") < 1e-3, "upset hover final error %s" % s["final error"])
    check(abs(num(s, "max tilt") - math.degrees(math.acos(math.cos(10 * math.pi / 180) *
                                                          math.cos(5 * math.pi / 180)))) < 1e-3,
          "upset: max tilt is the initial one, %s" % s["max tilt"])

for planar in (False, True):
    args = ["--trajectory", "step"] + (["--planar"] if planar else [])
    s, rows = sim(args)
    if not s:
        continue
    check(num(s, "final error") < 1e-3, "%s final error %s" % (args, s["final error"]))
    check(num(s, "settling time (2%)") < 3.5, "%s settling %s" % (args, s["settling time (2%)"]))
    check(num(s, "max tilt") <= 30.0 + 1e-9, "%s max tilt %s" % (args, s["max tilt"]))
    last = rows[-1]
    want = (0.5, 0.25) if planar else (0.5, 0.5, 0.25)
    got = (last["y"], last["z"]) if planar else (last["x"], last["y"], last["z"])
    check(all(abs(a - b) < 1e-3 for a, b in zip(got, want)), "%s final %s" % (args, got))
    if planar:
        check(list(rows[0]) == "t,y,z,phi,vy,vz,phidot,w1,w2,w3,w4".split(","), "planar cols")

s, rows = sim(["--trajectory", "circle"])
if rows:
    r, w = 0.5, 1.0
    errs = [math.hypot(q["x"] - r * math.cos(w * q["t"]), q["y"] - r * math.sin(w * q["t"]))
            for q in rows if q["t"] > 2 * math.pi / w]
    check(errs and max(errs) < 0.02, "circle tracking error %g" % max(errs or [1]))

# The spline figure eight: 19 control poses with yaw psi_m = 0.6 sin(2 pi (m - 1) / 8), knots
# 1 s apart, 16 s. Rotations about z commute, so the reference yaw is the scalar cubic
# B-spline of psi_m, whose rate is sum_m B_m'(u) psi_(i+m) (per knot second). Without the
# rate feed-forward, the yaw loop alpha = kp e - kd w has the ramp lag e = (kd / kp) psi_dot
# (kp 50, kd 14: the defaults); with the spline's body rate and acceleration fed forward the
# lag goes, so the error must fall far below that (to 5% of it).
psi = [0.6 * math.sin(2 * math.pi * (m - 1) / 8) for m in range(19)]


def psi_rate(t):
    i = min(int(t), 15)
    u = t - i
    db = (-(1 - u) ** 2 / 2, (9 * u * u - 12 * u) / 6, (-9 * u * u + 6 * u + 3) / 6, u * u / 2)
    return sum(db[m] * psi[i + m] for m in range(4))


lag = math.degrees(14.0 / 50.0 * max(abs(psi_rate(k / 100.0)) for k in range(1601)))
s_ff, rows = sim(["--trajectory", "spline"])
s_no, _ = sim(["--trajectory", "spline", "--no-feedforward"])
if rows and s_no:
    check(len(rows) == 1601, "spline: 16 s at 0.01 s gives 1601 rows, got %d" % len(rows))
    yaw_ff = num(s_ff, "max yaw error after 1 s")
    yaw_no = num(s_no, "max yaw error after 1 s")
    check(0.8 * lag < yaw_no < 1.05 * lag,
          "spline without feed-forward: yaw lag %g deg, predicted (kd/kp) psi_dot = %g deg" %
          (yaw_no, lag))
    check(yaw_ff < 0.05 * lag, "spline with feed-forward: yaw error %g deg (lag %g)" %
          (yaw_ff, lag))
    # The path spans the figure eight's half-width 0.5 m (less the spline's smoothing).
    xs = [q["x"] for q in rows]
    check(0.4 < max(xs) < 0.5 and -0.5 < min(xs) < -0.4, "spline x range %g..%g" %
          (min(xs), max(xs)))
    check(num(s_ff, "final error") < 0.02, "spline final error %s" % s_ff["final error"])

# The planar model on SE2 (RKMK4 on SE2, body twist) against the 3D model restricted to the
# plane (RKMK4 on SO3 with RK4 for the world-frame translation), same controller, gains and
# start. Between control samples both integrate the same ODE with a fourth-order method, so
# each one's error is e(h) = C h^4 (1 + O(h)) and Richardson's estimate from the run at h/2 is
# e(h) ~ (16/15) (x(h) - x(h/2)). With the control step dt = 0.02 s (the rotor speeds held
# over it) and h = dt / substeps:
# - the difference D(h) = max |x_se2(h) - x_3d(h)| falls by 2^4 = 16 when h halves (the
#   O(h) remainder at h |lambda| ~ 0.3, lambda = -15 +- 5i the attitude loop's poles, is
#   allowed 25%: the ratio must lie in 12..20);
# - D(h) <= |e_se2(h)| + |e_3d(h)| <= 1.25 (16/15) (R_se2 + R_3d), R = max |x(h) - x(h/2)|;
# - at the default dt = 0.002 s (h 10x smaller) the difference is D(0.02) / 10^4 (within
#   25%), plus the rounding of the CSV's 9 digits: the default runs agree to that.
PLANAR = ["y", "z", "phi", "vy", "vz", "phidot"]


def planar_step(model, extra):
    return sim(["--trajectory", "step", "--planar", "--planar-model", model] + extra)[1]


def max_diff(a, b):
    if not a or len(a) != len(b):
        failures.append("planar comparison: %d and %d rows" % (len(a), len(b)))
        return float("inf")
    return max(abs(p[k] - q[k]) for p, q in zip(a, b) for k in PLANAR)


coarse = {(m, n): planar_step(m, ["--dt", "0.02", "--sample", "0.02", "--substeps", str(n)])
          for m in ("se2", "3d") for n in (1, 2)}
d1 = max_diff(coarse["se2", 1], coarse["3d", 1])
d2 = max_diff(coarse["se2", 2], coarse["3d", 2])
r_se2 = max_diff(coarse["se2", 1], coarse["se2", 2])
r_3d = max_diff(coarse["3d", 1], coarse["3d", 2])
check(d2 > 0 and 12 < d1 / d2 < 20,
      "planar SE2 vs 3D: difference %g at h = 0.02, %g at 0.01: ratio not 16 (order 4)" %
      (d1, d2))
check(d1 <= 1.25 * 16 / 15 * (r_se2 + r_3d),
      "planar SE2 vs 3D differ by %g, beyond the Richardson error estimates %g + %g" %
      (d1, 16 / 15 * r_se2, 16 / 15 * r_3d))
se2, via_3d = planar_step("se2", []), planar_step("3d", [])
if se2 and len(se2) == len(via_3d):
    worst = max(abs(p[k] - q[k]) - 5e-9 * (abs(p[k]) + abs(q[k]))
                for p, q in zip(se2, via_3d) for k in PLANAR)
    check(worst <= 1.25 * d1 / 1e4,
          "planar SE2 vs 3D at dt = 0.002: %g beyond the CSV rounding, predicted %g" %
          (worst, d1 / 1e4))
else:
    failures.append("planar SE2 vs 3D at dt = 0.002: %d and %d rows" % (len(se2), len(via_3d)))

p = subprocess.run([EXE, "--dt", "0"], capture_output=True, text=True)
check(p.returncode == 2, "bad --dt gives exit 2")

for f in failures:
    print("FAIL:", f)
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
