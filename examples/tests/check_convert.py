#!/usr/bin/env python3
"""CTest check of rigid-convert: round trips, known values, bad inputs, a 10^5-line stream.
Similarities (sim3 forms) against hand-built matrices and the series of exp(hat(xi)).

Usage: check_convert.py <path to rigid-convert>. Expected values come from the math
(closed forms below), not from the program's own output. Standard library only.
"""
import decimal
import math
import subprocess
import sys

EXE = sys.argv[1]
failures = []


def run(args, stdin=None):
    p = subprocess.run([EXE] + args, input=stdin, capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def convert(frm, to, nums, extra=()):
    rc, out, err = run(["--from", frm, "--to", to, *extra, "--"] + ["%.17g" % x for x in nums])
    if rc != 0:
        raise RuntimeError("%s -> %s of %s failed: %s" % (frm, to, nums, err.strip()))
    return [float(t) for t in out.split()]


def check(cond, what):
    if not cond:
        failures.append(what)


# --- reference math (Hamilton quaternions, active rotations) -----------------------------
def qmul(p, q):
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return (pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw)


def q_axis(a, t):
    e = [0.0, 0.0, 0.0]
    e[a] = math.sin(t / 2)
    return (math.cos(t / 2), *e)


def q_euler(seq, angles):
    """Intrinsic upper case: q_A(a) q_B(b) q_C(c); extrinsic lower case: q_c(c) q_b(b) q_a(a)."""
    axes = ["XYZ".index(c.upper()) for c in seq]
    q = (1.0, 0.0, 0.0, 0.0)
    if seq.isupper():
        for a, t in zip(axes, angles):
            q = qmul(q, q_axis(a, t))
    else:
        for a, t in zip(axes, angles):
            q = qmul(q_axis(a, t), q)
    return q


def qdist(p, q):
    """Chord distance of two unit quaternions, q and -q equal (about half the angle between
    the rotations; no acos, which cannot resolve angles below 1e-8)."""
    dm = math.sqrt(sum((a - b) ** 2 for a, b in zip(p, q)))
    dp = math.sqrt(sum((a + b) ** 2 for a, b in zip(p, q)))
    return min(dm, dp)


def to_quat(rep, nums):
    return tuple(convert(rep, "quat-wxyz", nums))


# --- a set of rotations, including gimbal-locked and near-pi ones -------------------------
pi = math.pi
rotations = [
    (1.0, 0.0, 0.0, 0.0),
    q_axis(0, pi / 4),
    q_axis(2, pi / 2),
    q_euler("ZXY", (0.3, -0.7, 1.1)),
    q_euler("ZXY", (0.4, pi / 2, 0.0)),   # Z-X-Y gimbal lock
    q_euler("ZYZ", (0.5, 0.0, 0.0)),      # Z-Y-Z lock at be = 0
    q_euler("XYZ", (0.2, -pi / 2, 0.0)),  # X-Y-Z lock at be = -pi/2
    q_axis(1, pi),                        # exactly pi
    q_axis(0, pi - 1e-9),                 # near pi
    tuple(x / math.sqrt(3.0 + 1e-12) for x in (1e-6, 1.0, 1.0, 1.0)),  # near pi, oblique axis
]
rotations = [tuple(x / math.sqrt(sum(y * y for y in q)) for x in q) for q in rotations]

reps = ["quat-wxyz", "quat-xyzw", "matrix", "axis-angle", "rotvec", "mrp", "pose-matrix", "twist"]
reps += ["euler:" + s for s in ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY",
                                "YZY", "ZXZ", "ZYZ")]
reps += ["euler:zxy", "euler:xyz", "euler:zyz"]

TOL = 1e-13  # quaternion chord: a few hundred ulp covers three conversions near pi

def stream(frm, to, rows):
    """Converts many values in one process (stream mode); returns one list per line."""
    text = "".join(" ".join("%.17g" % x for x in r) + "\n" for r in rows)
    rc, out, err = run(["--from", frm, "--to", to], text)
    if rc != 0:
        raise RuntimeError("%s -> %s failed: %s" % (frm, to, err.strip()))
    return [[float(t) for t in line.split()] for line in out.splitlines()]


# The tool converts every input to one internal value (a Sim3) and formats that value, so a
# conversion A -> B is parse(A) then format(B): the round trips quat -> A -> quat test each
# parser and formatter, and one pair per B in a cyclic order (previous B -> B -> quat) tests that
# a value leaves through another representation than the one it entered by. Streamed, each
# leg one process (process start-ups are slow under the sanitizers).
via_a = {a: stream("quat-wxyz", a, rotations) for a in reps}
for i, b in enumerate(reps):
    a = reps[i - 1]
    back = stream(b, "quat-wxyz", via_a[b] + stream(a, b, via_a[a]))
    check(len(back) == 2 * len(rotations), "%s -> quat: %d rows" % (b, len(back)))
    for k, qb in enumerate(back):
        q, path = rotations[k % len(rotations)], ([b] if k < len(rotations) else [a, b])
        err = qdist(q, qb)
        check(err < TOL, "round trip quat -> %s -> quat on %s: error %g" % (" -> ".join(path), q, err))

# Agreement with closed forms.
for seq, ang in [("ZXY", (0.3, -0.7, 1.1)), ("zxy", (0.3, -0.7, 1.1)), ("ZYZ", (0.2, 1.0, -2.0)),
                 ("xyz", (1.0, 0.5, -0.25))]:
    got = to_quat("euler:" + seq, ang)
    check(qdist(got, q_euler(seq, ang)) < 1e-14, "euler:%s %s gives %s" % (seq, ang, got))
# Rot(z, 90 deg): quaternion (cos 45, 0, 0, sin 45), matrix [[0,-1,0],[1,0,0],[0,0,1]].
s = math.sqrt(0.5)
got = convert("axis-angle", "quat-wxyz", (0, 0, 2, 90), ["--degrees"])
check(max(abs(a - b) for a, b in zip(got, (s, 0, 0, s))) < 1e-15, "Rot(z,90deg) quat %s" % got)
got = convert("rotvec", "matrix", (0, 0, pi / 2))
check(max(abs(a - b) for a, b in zip(got, (0, -1, 0, 1, 0, 0, 0, 0, 1))) < 1e-15,
      "Rot(z,pi/2) matrix %s" % got)
# Principal Z-X-Y at lock: ga = 0, the free angle in al (Rz(0.4) Rx(pi/2) = angles (0.4, pi/2, 0)).
got = convert("quat-wxyz", "euler:ZXY", q_euler("ZXY", (0.1, pi / 2, 0.3)))
check(abs(got[0] - 0.4) < 1e-9 and abs(got[1] - pi / 2) < 1e-9 and got[2] == 0,
      "gimbal-locked ZXY %s" % got)
# Extrinsic at lock, SciPy's rule: the last angle of the sequence as written is 0. xyz at
# (45, 90, 35) degrees: Rz(35) Ry(90) Rx(45) = Rz(0) Ry(90) Rx(10), so (10, 90, 0).
got = convert("euler:xyz", "euler:xyz", (45, 90, 35), ["--degrees"])
check(abs(got[0] - 10) < 1e-9 and abs(got[1] - 90) < 1e-9 and got[2] == 0,
      "gimbal-locked extrinsic xyz %s" % got)
got = convert("quat-wxyz", "euler:zxz", q_euler("zxz", (0.25, 0.0, 0.5)))
check(abs(got[0] - 0.75) < 1e-9 and got[1] == 0 and got[2] == 0, "locked extrinsic zxz %s" % got)
# MRP of Rot(z, 90 deg): tan(pi/8) (0, 0, 1); a half turn about -x has |p| = 1, first
# non-zero component positive; the shadow set (|p| > 1) is accepted on input.
got = convert("axis-angle", "mrp", (0, 0, 1, 90), ["--degrees"])
check(max(abs(a - b) for a, b in zip(got, (0, 0, math.tan(pi / 8)))) < 1e-15, "mrp z90 %s" % got)
got = convert("quat-wxyz", "mrp", (0, -1, 0, 0))
check(got == [1, 0, 0], "mrp of a half turn %s" % got)
got = convert("mrp", "mrp", (0, 0, -1 / math.tan(pi / 8)))
check(max(abs(a - b) for a, b in zip(got, (0, 0, math.tan(pi / 8)))) < 1e-15, "mrp shadow %s" % got)
# Axis-angle at 0 reports (1, 0, 0); at pi the first non-zero axis component is positive.
check(convert("quat-wxyz", "axis-angle", (1, 0, 0, 0)) == [1, 0, 0, 0], "axis at angle 0")
got = convert("quat-wxyz", "axis-angle", (0, 0, -1, 0))
check(got == [0, 1, 0, pi], "axis at pi %s" % got)
# Quaternion output takes w >= 0.
check(convert("quat-wxyz", "quat-wxyz", (-0.5, 0.5, 0.5, 0.5))[0] > 0, "canonical w >= 0")
# A pose: translation (1, 2, 3) and Rot(z, pi/2); 16 numbers in, 12 out.
got = convert("pose-matrix", "pose-matrix", (0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1))
check(max(abs(a - b) for a, b in zip(got, (0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3))) < 1e-15,
      "pose-matrix %s" % got)
# Twist of a pure translation is (t, 0).
check(convert("pose-matrix", "twist", (1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3)) == [1, 2, 3, 0, 0, 0],
      "twist of translation")
# pose2 (x, y, theta): Rot(z, theta) and translation (x, y, 0); back within a few ulp; theta
# in (-pi, pi] (3 pi/2 wraps to -pi/2); degrees with --degrees.
got = convert("pose2", "pose-matrix", (1, 2, pi / 2))
check(max(abs(a - b) for a, b in zip(got, (0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 0))) < 1e-15,
      "pose2 -> pose-matrix %s" % got)
got = convert("pose-matrix", "pose2", (0, 1, 0, 3, -1, 0, 0, -4, 0, 0, 1, 0))
check(max(abs(a - b) for a, b in zip(got, (3, -4, -pi / 2))) < 1e-15, "pose-matrix -> pose2 %s" % got)
got = convert("pose2", "pose2", (0.5, -0.25, 270), ["--degrees"])
check(max(abs(a - b) for a, b in zip(got, (0.5, -0.25, -90))) < 1e-12, "pose2 wraps %s" % got)
got = convert("pose2", "pose2", (0, 0, pi))
check(got == [0, 0, pi], "pose2 at the half turn %s" % got)
# --- similarities: sim3 (qw qx qy qz tx ty tz s), sim3-matrix [s R t], sim3-tangent -------
def expm(m):
    """The matrix exponential as its Taylor series in 40-digit decimal arithmetic (a reference
    far more precise than double for |m| of a few units), rounded to double."""
    n = len(m)
    with decimal.localcontext() as ctx:
        ctx.prec = 40
        a = [[decimal.Decimal(x) for x in r] for r in m]
        term = [[decimal.Decimal(int(i == j)) for j in range(n)] for i in range(n)]
        out = [r[:] for r in term]
        for j in range(1, 80):
            term = [[sum(term[i][k] * a[k][c] for k in range(n)) / j for c in range(n)]
                    for i in range(n)]
            out = [[x + y for x, y in zip(r, q)] for r, q in zip(out, term)]
        return [[float(x) for x in r] for r in out]


def sim3_hat(xi):
    """[[hat(w) + sigma I, v], [0, 0]] for xi = (v, w, sigma)."""
    v, (wx, wy, wz), sg = xi[:3], xi[3:6], xi[6]
    return [[sg, -wz, wy, v[0]], [wz, sg, -wx, v[1]], [-wy, wx, sg, v[2]], [0, 0, 0, 0]]


def close(got, want, tol):
    return len(got) == len(want) and max(abs(a - b) for a, b in zip(got, want)) <= tol


# s = 2, Rot(z, 90 deg), t = (1, 2, 3): s R = [[0, -2, 0], [2, 0, 0], [0, 0, 2]] by hand.
S_MAT = (0, -2, 0, 1, 2, 0, 0, 2, 0, 0, 2, 3)
S_SIM3 = (s, 0, 0, s, 1, 2, 3, 2)
rc, out, err = run(["--from", "sim3", "--to", "all", "--"] + ["%.17g" % x for x in S_SIM3])
lines = dict(l.split(": ") for l in out.splitlines())
check(rc == 0 and list(lines)[6:] == ["sim3", "sim3-matrix", "sim3-tangent"] and len(lines) == 9,
      "sim3 --to all: %r %r" % (out, err))
if rc == 0:
    num = {k: [float(x) for x in v.split()] for k, v in lines.items()}
    check(close(num["sim3-matrix"], S_MAT, 1e-15), "sim3 -> sim3-matrix %s" % num["sim3-matrix"])
    check(close(num["sim3"], S_SIM3, 1e-15), "sim3 -> sim3 %s" % num["sim3"])
    check(close(num["rotvec"], (0, 0, pi / 2), 1e-15), "sim3 rotation part %s" % num["rotvec"])
    # The tangent's exp(hat(xi)) is the similarity (the row-major top of the 4x4).
    m = expm(sim3_hat(num["sim3-tangent"]))
    check(close(sum(m[:3], []), S_MAT, 1e-14), "exp(sim3-tangent) %s" % m[:3])
got = convert("sim3-matrix", "sim3", S_MAT + (0, 0, 0, 1))
check(close(got, S_SIM3, 1e-15), "sim3-matrix -> sim3 %s" % got)
# exp and log against the series of hat(xi), rotation and scale together.
XI = (0.3, -0.2, 0.5, 0.1, 0.4, -0.7, 0.6)
M_XI = sum(expm(sim3_hat(XI))[:3], [])
got = convert("sim3-tangent", "sim3-matrix", XI)
check(close(got, M_XI, 1e-14), "sim3-tangent -> sim3-matrix %s, expm %s" % (got, M_XI))
got = convert("sim3-matrix", "sim3-tangent", M_XI)
check(close(got, XI, 1e-14), "sim3-matrix -> sim3-tangent %s" % got)
# Rigid motions are similarities with s = 1; back only for s = 1 within sqrt(epsilon).
got = convert("pose-matrix", "sim3", (0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3))
check(close(got, S_SIM3[:7] + (1,), 1e-15), "pose-matrix -> sim3 %s" % got)
got = convert("sim3", "pose-matrix", S_SIM3[:7] + (1 + 1e-12,))
check(close(got, (0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3), 1e-15), "sim3 s ~ 1 -> pose %s" % got)
# Round trip sim3 -> sim3-tangent -> sim3 over the rotations above (near pi too) and scales
# from 1e-6 to 1e6 (and 1 + 1e-12, whose log is 1e-12), in two streams.
sims = [q + (0.5, -1.0, 2.0, sc) for q in rotations for sc in (1.0, 2.0, 1e-6, 1e6, 1 + 1e-12)]
back = stream("sim3-tangent", "sim3", stream("sim3", "sim3-tangent", sims))
check(len(back) == len(sims), "sim3 round trips: %d rows" % len(back))
for a, b in zip(sims, back):
    check(qdist(a[:4], b[:4]) < TOL and close(b[4:7], a[4:7], 1e-13) and
          abs(b[7] / a[7] - 1) < 1e-14, "sim3 round trip %s -> %s" % (a, b))
# --project: diag(1, 1, 2) projects to the identity.
check(convert("matrix", "quat-wxyz", (1, 0, 0, 0, 1, 0, 0, 0, 2), ["--project"]) == [1, 0, 0, 0],
      "--project")
# Formats.
rc, out, _ = run(["--from", "rotvec", "--to", "rotvec", "--format", "json", "0", "0", "0.5"])
check(out.strip() == '{"rotvec": [0, 0, 0.5]}', "json: %r" % out)
rc, out, _ = run(["--from", "rotvec", "--to", "rotvec", "--format", "csv", "0", "0", "0.5"])
check(out.strip() == "0,0,0.5", "csv: %r" % out)
rc, out, _ = run(["--from", "rotvec", "--to", "all", "0", "0", "0.5"])
check(len(out.splitlines()) == 8 and out.startswith("quat-wxyz: "), "--to all: %r" % out)
# Text output is single-space separated and round-trips exactly.
x = 0.1234567890123456789
rc, out, _ = run(["--from", "pose-matrix", "--to", "pose-matrix"] +
                 "1 0 0 {0} 0 1 0 0 0 0 1 0".format(repr(x)).split())
f = out.rstrip("\n").split(" ")
check(len(f) == 12 and float(f[3]) == x and f[0] == "1", "round-trip precision: %r" % out)

# --- bad inputs: exit status 2 and one line on stderr with the expected message -----------
bad = [
    (["--from", "rotvec", "--to", "matrix", "1", "2"], "expected 3 numbers for rotvec, got 2"),
    (["--from", "rotvec", "--to", "matrix", "1", "x", "2"], "'x' is not a number"),
    (["--from", "rotvec", "--to", "matrix", "1", "2e", "2"], "'2e' is not a number"),
    (["--from", "rotvec", "--to", "matrix", "1", "nan", "2"], "'nan' is not finite"),
    (["--from", "rotvec", "--to", "matrix", "1", "inf", "2"], "'inf' is not finite"),
    (["--from", "rotvec", "--to", "matrix", "1", "1e999", "2"], "'1e999' is not finite"),
    (["--from", "matrix", "--to", "rotvec"] + "1 0 0 0 1 0 0 0 2".split(), "not a rotation"),
    (["--from", "matrix", "--to", "rotvec"] + "1 0 0 0 1 0 0 0 -1".split(), "not a rotation"),
    (["--from", "quat-wxyz", "--to", "rotvec", "0", "0", "0", "0"], "not a rotation"),
    (["--from", "euler:ZXQ", "--to", "matrix", "1", "2", "3"], "unknown Euler sequence"),
    (["--from", "euler:ZZY", "--to", "matrix", "1", "2", "3"], "unknown Euler sequence"),
    (["--from", "euler:Zxy", "--to", "matrix", "1", "2", "3"], "unknown Euler sequence"),
    (["--from", "rotvec", "--to", "euler:xx", "1", "2", "3"], "unknown Euler sequence"),
    (["--from", "bogus", "--to", "matrix", "1", "2", "3"], "unknown representation"),
    (["--from", "rotvec", "--to", "pose2", "0.1", "0", "0"], "not a planar pose"),
    (["--from", "pose-matrix", "--to", "pose2"] + "1 0 0 0 0 1 0 0 0 0 1 1".split(),
     "not a planar pose"),
    (["--from", "axis-angle", "--to", "matrix", "0", "0", "0", "1"], "the axis of axis-angle is zero"),
    # exp of this twist rotates 1e308 translations: J_l(w) v overflows.
    (["--from", "twist", "--to", "matrix", "1e308", "1e308", "0", "0", "0", "3"], "too large"),
    (["--from", "pose-matrix", "--to", "twist"] + "1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1".split(),
     "bottom row"),
    (["--from", "matrix", "--to", "rotvec", "--project"] + ["0"] * 9, "not a rotation"),
    (["--from", "pose-matrix", "--to", "all"] + "0 -1 0 1e308 1 0 0 1e308 0 0 1 0".split(),
     "too large to convert to twist"),
    (["--from", "sim3", "--to", "pose-matrix"] + "1 0 0 0 1 2 3 2".split(),
     "not a rigid motion: the scale is 2; pose-matrix needs s = 1"),
    (["--from", "sim3", "--to", "sim3-matrix", "--"] + "1 0 0 0 1 2 3 -2".split(),
     "the scale s of sim3 is -2; expected qw qx qy qz tx ty tz s with a scale s > 0"),
    (["--from", "sim3-matrix", "--to", "sim3"] + "-2 0 0 0 0 2 0 0 0 0 2 0".split(),
     "not a similarity: the upper-left 3x3 block has determinant -8"),
    (["--from", "sim3-tangent", "--to", "sim3"] + "0 0 0 0 0 0 800".split(), "too large"),
    (["--from", "sim3-tangent", "--to", "sim3", "--"] + "0 0 0 0 0 0 -800".split(),
     "the scale is too small to convert"),
]
# A huge rotation vector is still a rotation about its axis (x): finite, orthonormal.
got = convert("rotvec", "matrix", (1e200, 0, 0))
check(got[0] == 1 and got[1] == 0 and got[2] == 0 and all(math.isfinite(x) for x in got),
      "huge rotvec: %s" % got)
check(abs(got[4] ** 2 + got[7] ** 2 - 1) < 1e-15, "huge rotvec column: %s" % got)
# A tiny but non-zero axis is still an axis.
got = convert("axis-angle", "rotvec", (1e-320, 0, 0, 1))
check(got == [1, 0, 0], "tiny axis: %s" % got)
# A subnormal angle keeps a finite unit axis (3, 4, 0)/5.
got = convert("axis-angle", "axis-angle", (3, 4, 0, 1e-320))
# (the stored quaternion is subnormal there, so the axis has only a few digits)
check(abs(got[0] - 0.6) < 1e-3 and abs(got[1] - 0.8) < 1e-3 and got[2] == 0 and 0 < got[3] < 1e-300,
      "subnormal angle: %s" % got)
for args, msg in bad:
    rc, out, err = run(args)
    check(rc == 2 and msg in err and len(err.splitlines()) == 1 and out == "",
          "bad input %s: rc %d, stderr %r" % (args, rc, err))

# Stream: line numbers, --keep-going.
rc, out, err = run(["--from", "rotvec", "--to", "rotvec"], "0 0 1\n0,0,2\n1 2\n0 0 3\n")
check(rc == 2 and out == "0 0 1\n0 0 2\n" and err.startswith("rigid-convert: line 3: expected 3"),
      "stream stops at line 3: %r %r" % (out, err))
rc, out, err = run(["--from", "rotvec", "--to", "rotvec", "--keep-going"],
                   "0 0 1\n1 2\n\n0 0 nan\n0 0 3\n")
check(rc == 2 and out == "0 0 1\n0 0 3\n" and "line 2:" in err and "line 4:" in err
      and len(err.splitlines()) == 2, "--keep-going: %r %r" % (out, err))

# A 10^5-line stream: the line count matches and spot values are right.
n = 100000
lines = "".join("0 0 %.17g\n" % (1e-5 * i) for i in range(n))
rc, out, err = run(["--from", "rotvec", "--to", "quat-wxyz"], lines)
rows = out.splitlines()
check(rc == 0 and len(rows) == n, "stream: rc %d, %d lines" % (rc, len(rows)))
if len(rows) == n:
    t = 1e-5 * (n - 1)
    w, x_, y_, z = (float(v) for v in rows[-1].split())
    check(abs(w - math.cos(t / 2)) < 1e-15 and abs(z - math.sin(t / 2)) < 1e-15,
          "stream last row %r" % rows[-1])

# --help states the conventions.
rc, out, _ = run(["--help"])
for word in ("Hamilton", "active", "intrinsic", "extrinsic", "(-pi, pi]"):
    check(rc == 0 and word in out, "--help mentions %s" % word)

for f in failures[:50]:
    print("FAIL:", f)
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
