#!/usr/bin/env python3
"""CTest check of rigid-chain: the notes' revolute-prismatic T_03 and its Jacobians.

Usage: check_chain.py <path to rigid-chain>. For the chain revolute about z at the origin,
then prismatic along z, home translation (0, l2 + l3, l1 - l4), the closed form is
  T_03 = [[c1, -s1, 0, -s1 (l2 + l3)], [s1, c1, 0, c1 (l2 + l3)], [0, 0, 1, l1 - l4 + q2]],
J_s = [(0, 0, 0, 0, 0, 1), (0, 0, 1, 0, 0, 0)] (columns, v first) and
J_b = [(-(l2 + l3), 0, 0, 0, 0, 1), (0, 0, 1, 0, 0, 0)]. Standard library only.
"""
import math
import os
import subprocess
import sys
import tempfile

EXE = sys.argv[1]
failures = []


def run(args):
    p = subprocess.run([EXE] + args, capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def block(out, label, rows):
    """The matrix printed after `label` ("T =" etc.) as a list of rows."""
    lines = out.splitlines()
    i = next(k for k, l in enumerate(lines) if l.strip().startswith(label))
    return [[float(x) for x in l.split("[")[1].split("]")[0].split()] for l in lines[i:i + rows]]


def close(a, b, tol=2e-6):
    return all(abs(x - y) <= tol for ra, rb in zip(a, b) for x, y in zip(ra, rb))


def expected(l1, l2, l3, l4, q1, q2):
    c, s, L = math.cos(q1), math.sin(q1), l2 + l3
    t = [[c, -s, 0, -s * L], [s, c, 0, c * L], [0, 0, 1, l1 - l4 + q2], [0, 0, 0, 1]]
    js = [[0, 0], [0, 0], [0, 1], [0, 0], [0, 0], [1, 0]]
    jb = [[-L, 0], [0, 0], [0, 1], [0, 0], [0, 0], [1, 0]]
    return t, js, jb


def check_output(out, exp, what):
    t, js, jb = exp
    got_t = block(out, "T =", 4)
    if not close(got_t, t):
        failures.append("%s: T = %s, expected %s" % (what, got_t, t))
    if not close(block(out, "J_s =", 6), js):
        failures.append("%s: J_s" % what)
    if not close(block(out, "J_b =", 6), jb):
        failures.append("%s: J_b" % what)


# The default chain: lengths and joint values as printed (l1 0.5, l2 0.3, l3 0.2, l4 0.1;
# q = (pi/6, 0.25)).
rc, out, err = run([])
if rc != 0 or "l1 = 0.5, l2 = 0.3, l3 = 0.2, l4 = 0.1" not in out:
    failures.append("default run: rc %d %s" % (rc, err))
else:
    check_output(out, expected(0.5, 0.3, 0.2, 0.1, math.pi / 6, 0.25), "default")
    if "yaw 0.523598776  roll 0.000000000  pitch 0.000000000" not in out:
        failures.append("default Z-X-Y angles")

# Other lengths and joint values.
args = ["--l1", "1.2", "--l2", "0.4", "--l3", "0.35", "--l4", "0.2", "-q", "-2.5", "-0.3"]
rc, out, err = run(args)
if rc != 0:
    failures.append("lengths: rc %d %s" % (rc, err))
else:
    check_output(out, expected(1.2, 0.4, 0.35, 0.2, -2.5, -0.3), "lengths")

# The same chain from the command line and from a file.
joints = ["--joint", "revolute 0 0 1 0 0 0", "--joint", "prismatic 0 0 1"]
rc, out, err = run(joints + ["--home", "0", "0.75", "1.0", "-q", "1.0", "0.5"])
if rc != 0:
    failures.append("--joint: rc %d %s" % (rc, err))
else:
    check_output(out, expected(1.2, 0.4, 0.35, 0.2, 1.0, 0.5), "--joint")
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "chain.txt")
    with open(path, "w") as f:
        f.write("# the notes' arm\nrevolute 0 0 1 0 0 0\nprismatic 0, 0, 1\n"
                "home 0 0.75 1.0\nq 1.0 0.5\n")
    rc, out, err = run(["--file", path])
    if rc != 0:
        failures.append("--file: rc %d %s" % (rc, err))
    else:
        check_output(out, expected(1.2, 0.4, 0.35, 0.2, 1.0, 0.5), "--file")
    with open(path, "w") as f:
        f.write("revolute 0 0 1 0 0 0\nrevolute 0 0 x 0 0 0\n")
    rc, out, err = run(["--file", path])
    if rc != 2 or "line 2" not in err or "'x' is not a number" not in err:
        failures.append("bad file: rc %d %r" % (rc, err))

# Bad inputs: exit 2 with a message.
for args, msg in [(["--joint", "revolute 0 0 1"], "a joint is"),
                  (["-q", "1"], "expected 2 joint values, got 1"),
                  (["--joint", "prismatic 0 0 0"], "rigid::")]:
    rc, out, err = run(args)
    if rc != 2 or msg not in err:
        failures.append("bad input %s: rc %d %r" % (args, rc, err))

for f in failures:
    print("FAIL:", f)
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
