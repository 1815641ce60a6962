#!/usr/bin/env python3
"""Plot a quadrotor-sim CSV to a PNG (matplotlib; Debian package python3-matplotlib).

Usage: plot_quadrotor.py sim.csv [out.png]
  quadrotor-sim --trajectory circle -o sim.csv && plot_quadrotor.py sim.csv circle.png
Works for the 3D columns (t,x,y,z,...,w4) and the --planar ones (t,y,z,phi,...,w4).
Exit status 77 when matplotlib is missing (CTest's skip code).
"""
import csv
import math
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
except ImportError:
    print("plot_quadrotor.py: matplotlib is not installed (apt install python3-matplotlib)",
          file=sys.stderr)
    sys.exit(77)


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    path = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) == 3 else path.rsplit(".", 1)[0] + ".png"
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("plot_quadrotor.py: %s has no rows" % path, file=sys.stderr)
        return 2
    col = {k: [float(r[k]) for r in rows] for k in rows[0]}
    t = col["t"]
    planar = "phi" in col
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    pos = ["y", "z"] if planar else ["x", "y", "z"]
    for k in pos:
        ax[0][0].plot(t, col[k], label=k)
    ax[0][0].set(title="position (m)", xlabel="t (s)")
    ang = ["phi"] if planar else ["roll", "pitch", "yaw"]
    for k in ang:
        ax[0][1].plot(t, [math.degrees(a) for a in col[k]], label=k)
    ax[0][1].set(title="Z-X-Y angles (deg)", xlabel="t (s)")
    for k in ["w1", "w2", "w3", "w4"]:
        ax[1][0].plot(t, col[k], label=k)
    ax[1][0].set(title="rotor speeds (rad/s)", xlabel="t (s)")
    if planar:
        ax[1][1].plot(col["y"], col["z"])
        ax[1][1].set(title="path in the y-z plane (m)", xlabel="y", ylabel="z")
    else:
        ax[1][1].plot(col["x"], col["y"])
        ax[1][1].set(title="path seen from above (m)", xlabel="x", ylabel="y")
        ax[1][1].set_aspect("equal", adjustable="datalim")
    for a in (ax[0][0], ax[0][1], ax[1][0]):
        a.legend()
    for a in ax.flat:
        a.grid(True)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print("wrote", png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
