#!/usr/bin/env python3
"""CTest check of quadrotor-sim: hover holds, perturbations and steps settle, the circle tracks.

Usage: check_quadrotor.py <path to quadrotor-sim>. Tolerances (stated here and in the
report): exact hover holds to 1e-9 m with every rotor at sqrt(m g / (4 k_F)); a 10/-5/20 deg
attitude upset returns to within 1 mm in 6 s; the 3D and planar steps settle to 2% in under
3.5 s and end within 1 mm with tilt under the 30 deg command limit; the circle
(r = 0.5 m, 1 rad/s) is tracked within 2 cm after the first turn; the spline figure eight's
yaw lags by (kd/kp) psi_dot without the angular feed-forward and by under 5% of that with it. Standard library only.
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

p = subprocess.run([EXE, "--dt", "0"], capture_output=True, text=True)
check(p.returncode == 2, "bad --dt gives exit 2")

for f in failures:
    print("FAIL:", f)
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
