#!/usr/bin/env python3
"""CTest check of rigid-tour: the printed numbers are the lecture notes' values.

Usage: check_tour.py <path to rigid-tour>. Every expected value below is computed here
from its closed form (or quoted from the notes), not copied from the tour's output; the
tour prints 6 decimals, so the tolerance is 2e-6. Standard library only.
"""
import math
import re
import subprocess
import sys

out = subprocess.run([sys.argv[1]], capture_output=True, text=True, timeout=60, check=True).stdout

# label -> list of rows (matrices, vectors) or a float (scalars); a repeated label gets a
# suffix "#2", "#3" in order of appearance.
values, section, last = {}, "", None


def put(label, v):
    key, n = label, 1
    while key in values:
        n += 1
        key = "%s#%d" % (label, n)
    values[key] = v
    return key


for line in out.splitlines():
    if line.startswith("== "):
        section = line.strip("= ")
        continue
    m = re.match(r"^  (.*?)\s*\[((?:\s+-?[0-9.]+)+)\s*\]\s*$", line)
    if m:
        row = [float(x) for x in m.group(2).split()]
        if m.group(1):
            last = put(section + " | " + m.group(1), [row])
        else:
            values[last].append(row)
        continue
    m = re.match(r"^  (.*=)\s+(-?[0-9.]+)$", line)
    if m:
        put(section + " | " + m.group(1), float(m.group(2)))

failures = []


def find(section_part, label):
    keys = [k for k in values if section_part in k.split(" | ")[0] and k.split(" | ")[1] == label]
    if not keys:
        failures.append("missing: %s / %s" % (section_part, label))
        return None
    return values[keys[0]]


def expect(section_part, label, exp, tol=2e-6):
    got = find(section_part, label)
    if got is None:
        return
    if isinstance(exp, (int, float)):
        ok = isinstance(got, float) and abs(got - exp) <= tol
    else:
        exp = [list(r) if isinstance(r, (list, tuple)) else [r] for r in exp]
        if len(exp) > 1 and len(exp[0]) == 1:
            exp = [[r[0] for r in exp]]  # a vector given as a column
        ok = (isinstance(got, list) and len(got) == len(exp) and
              all(len(a) == len(b) and all(abs(x - y) <= tol for x, y in zip(a, b))
                  for a, b in zip(got, exp)))
    if not ok:
        failures.append("%s / %s: got %s, expected %s" % (section_part, label, got, exp))


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(len(b))) for j in range(len(b[0]))]
            for i in range(len(a))]


def rx(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def ry(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rz(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def wrap_deg(a):
    a = math.fmod(a + 180.0, 360.0)
    return a + 180.0 if a <= 0 else a - 180.0


d = math.pi / 180
h = math.sqrt(0.5)

# Rot(x, pi/4) and the displacement q = R p + d of p = (1, 2, 1), d = (1, -3, 1).
expect("Rot(x, pi/4)", "Rot(x, pi/4) =", [[1, 0, 0], [0, h, -h], [0, h, h]])
expect("Rot(x, pi/4)", "det R =", 1.0)
q = (2, -3 + 2 * h - h, 1 + 2 * h + h)
expect("displacement", "q = R p + d =", q)
got = find("displacement", "q = R p + d =")
if got and [round(x, 2) for x in got[0]] != [2.0, -2.29, 3.12]:
    failures.append("the notes' (2, -2.29, 3.12): %s" % got)
expect("displacement", "T^-1 = [[R^T, -R^T d], [0, 1]] =",
       [[1, 0, 0, -1], [0, h, h, 3 * h - h], [0, -h, h, -3 * h - h], [0, 0, 0, 1]])
expect("displacement", "T^-1 q =", (1, 2, 1))

# Axis-angle: Rot(u, 2 pi / 3) about (1, 1, 1)/sqrt3 is the cyclic permutation; 0 and pi.
s3 = 1 / math.sqrt(3)
expect("Axis and angle", "Rot(u = (1,1,1)/sqrt3, 2pi/3) =", [[0, 0, 1], [1, 0, 0], [0, 1, 0]])
expect("Axis and angle", "extracted axis u =", (s3, s3, s3))
expect("Axis and angle", "extracted angle (deg) =", 120.0)
expect("Axis and angle", "identity: axis =", (1, 0, 0))
expect("Axis and angle", "Rot((0,-1,1)/sqrt2, pi): axis =", (0, h, -h))
expect("Axis and angle", "angle (deg) =", 180.0)

# Quaternions: Rot(z, 90) Rot(x, 90) = (1 + i + j + k)/2, the cyclic permutation.
expect("Quaternions", "q_a rotates x to", (0, 1, 0))
expect("Quaternions", "q_a q_b rotates y to", (0, 0, 1))
expect("Quaternions", "matrix of q_a q_b =", [[0, 0, 1], [1, 0, 0], [0, 1, 0]])
if "Quaternion(w: 0.5, x: 0.5, y: 0.5, z: 0.5)" not in out:
    failures.append("q_a q_b = (0.5, 0.5, 0.5, 0.5)")

# Z-X-Y: both solutions and the lock.
R = matmul(matmul(rz(60 * d), rx(30 * d)), ry(45 * d))
expect("Z-X-Y", "R = Rz(60) Rx(30) Ry(45) =", R)
expect("Z-X-Y", "(psi, phi, theta) (deg) =", (60, 30, 45))
expect("Z-X-Y", "other solution (deg) =", (60 - 180, 180 - 30, 45 - 180))
expect("Z-X-Y", "|R(other) - R| =", 0.0)
expect("Z-X-Y", "Rz(20) Rx(90) Ry(30) (deg) =", (50, 90, 0))
# Z-Y-Z of the same R: R = Rz(a) Ry(b) Rz(g) gives cos b = R22, a = atan2(R12, R02),
# g = atan2(R21, -R20).
b = math.degrees(math.acos(R[2][2]))
a = math.degrees(math.atan2(R[1][2], R[0][2]))
g = math.degrees(math.atan2(R[2][1], -R[2][0]))
expect("Z-Y-Z", "(alpha, beta, gamma) (deg) =", (a, b, g))
expect("Z-Y-Z", "other solution (deg) =", (wrap_deg(a + 180), -b, wrap_deg(g + 180)))
expect("Z-Y-Z", "Rz(20) Ry(0) Rz(30) (deg) =", (50, 0, 0))
if out.count("gimbal locked:                      yes") != 2:
    failures.append("both lock cases flagged")

# Angular velocity of Rz(theta): (0, 0, theta_dot) in both frames; Rz(theta) Rx(phi):
# w_s = (phd c th, phd s th, thd), w_b = (phd, thd s ph, thd c ph).
th, thd, ph, phd = math.pi / 3, 2, math.pi / 4, 3
expect("Angular velocity", "Rdot R^T =", [[0, -thd, 0], [thd, 0, 0], [0, 0, 0]])
expect("Angular velocity", "w_s =", (0, 0, thd))
expect("Angular velocity", "w_b =", (0, 0, thd))
ws = (phd * math.cos(th), phd * math.sin(th), thd)
expect("Angular velocity", "w_s = (phd c th, phd s th, thd) =", ws)
expect("Angular velocity", "w_b = (phd, thd s ph, thd c ph) =",
       (phd, thd * math.sin(ph), thd * math.cos(ph)))
expect("Angular velocity", "R w_b =", ws)


# Z-X-Y body-rate matrix of the notes, (phi, theta, psi) order, and its singularity.
def e_notes(phi, theta):
    cp, sp, ct, st = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    return [[ct, 0, -cp * st], [0, 1, sp], [st, 0, cp * ct]]


expect("body rates", "E at phi = 30, theta = 45 =", e_notes(30 * d, 45 * d))
expect("body rates", "det E = cos phi =", math.cos(30 * d))
expect("body rates", "E at phi = 90, theta = 45 =", e_notes(90 * d, 45 * d))
expect("body rates", "det E at phi = 90 =", 0.0)

# The revolute-prismatic chain: T_03 = [[c1, -s1, 0, -s1 (l2 + l3)], [s1, c1, 0,
# c1 (l2 + l3)], [0, 0, 1, l1 - l4 + q2]] with l = (0.5, 0.3, 0.2, 0.1), q = (30 deg, 0.25).
c1, s1, L = math.cos(30 * d), math.sin(30 * d), 0.3 + 0.2
expect("Forward kinematics", "M = T_03(0) =",
       [[1, 0, 0, 0], [0, 1, 0, L], [0, 0, 1, 0.4], [0, 0, 0, 1]])
expect("Forward kinematics", "T_03 = exp(S1 q1) exp(S2 q2) M =",
       [[c1, -s1, 0, -s1 * L], [s1, c1, 0, c1 * L], [0, 0, 1, 0.4 + 0.25], [0, 0, 0, 1]])

# The cubic B-spline of the yaws (0, 0.2, 0.6, 1.2, 2, 3) at t = 0.6, knots 0.5 s apart:
# segment 1, u = 0.2, basis (1-u)^3/6, (3u^3 - 6u^2 + 4)/6, (-3u^3 + 3u^2 + 3u + 1)/6, u^3/6
# on yaws 0.2, 0.6, 1.2, 2.0 and its first and second derivatives over dt and dt^2.
u, h, ys = 0.2, 0.5, (0.2, 0.6, 1.2, 2.0)
b = ((1 - u) ** 3 / 6, (3 * u**3 - 6 * u**2 + 4) / 6, (-3 * u**3 + 3 * u**2 + 3 * u + 1) / 6,
     u**3 / 6)
db = (-(1 - u) ** 2 / 2, (9 * u**2 - 12 * u) / 6, (-9 * u**2 + 6 * u + 3) / 6, u**2 / 2)
ddb = (1 - u, (18 * u - 12) / 6, (-18 * u + 6) / 6, u)
expect("B-spline", "yaw (rad) =", sum(x * y for x, y in zip(b, ys)))
expect("B-spline", "w_b (rad/s) =", (0, 0, sum(x * y for x, y in zip(db, ys)) / h))
expect("B-spline", "dw_b/dt (rad/s^2) =", (0, 0, sum(x * y for x, y in zip(ddb, ys)) / h**2))
# Sim3 (Rot(z, 90 deg), (1, 0, 0), s = 2) on p = (1, 2, 1): 2 (-2, 1, 1) + (1, 0, 0); SE23
# (Rot(z, 90 deg), v = (1, 0, 0), p = (0, 0, 1)) composed with itself: velocity R v + v.
expect("More groups", "Sim3: S p = 2 Rot(z, pi/2) p + (1,0,0) =", (-3, 2, 2))
expect("More groups", "SE23: (X X) velocity = R v + v =", (1, 1, 0))
# The plane: 2.5 + 1.5 = 4 rad wraps to 4 - 2 pi; exp(v, w) for v = (1, 0), w = pi/2 ends at
# V(w) v with V = [[sin w, -(1 - cos w)], [1 - cos w, sin w]] / w: (2/pi, 2/pi), heading pi/2.
expect("The plane", "SO2: log(exp(2.5) exp(1.5)) =", 4 - 2 * math.pi)
expect("The plane", "SE2: (x, y, theta) of exp(1, 0, pi/2) =",
       [[2 / math.pi, 2 / math.pi, math.pi / 2]])

for f in failures:
    print("FAIL:", f)
print("%d failures, %d values parsed" % (len(failures), len(values)))
sys.exit(1 if failures else 0)
