#!/usr/bin/env python3
"""Draw the initial and the optimised trajectories of a g2o 3D pose graph to a PNG.

Usage: plot_posegraph.py INITIAL.g2o OPTIMISED.g2o OUT.png [--truth TRUTH.g2o]
Reads the VERTEX_SE3:QUAT positions (in vertex id order). Needs matplotlib (Debian
python3-matplotlib, /usr/bin/python3); exits 77 when it is missing.
"""
import argparse
import sys


def positions(path):
    pts = {}
    with open(path) as f:
        for line in f:
            p = line.split()
            if p and p[0] == "VERTEX_SE3:QUAT":
                pts[int(p[1])] = tuple(float(x) for x in p[2:5])
    return [pts[k] for k in sorted(pts)]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("initial")
    ap.add_argument("optimised")
    ap.add_argument("png")
    ap.add_argument("--truth")
    a = ap.parse_args()
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_posegraph.py: matplotlib is not available", file=sys.stderr)
        sys.exit(77)
    fig = plt.figure(figsize=(12, 6))
    series = [("initial (odometry)", a.initial), ("optimised", a.optimised)]
    for k, (title, path) in enumerate(series):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        x, y, z = zip(*positions(path))
        ax.plot(x, y, z, lw=0.7)
        if a.truth:
            tx, ty, tz = zip(*positions(a.truth))
            ax.plot(tx, ty, tz, lw=0.5, color="gray", alpha=0.5, label="truth")
            ax.legend()
        ax.set_title(title)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
    fig.tight_layout()
    fig.savefig(a.png, dpi=100)


if __name__ == "__main__":
    main()
