#!/usr/bin/env python3
"""CTest check of plot_quadrotor.py: a short circle flight plots to a PNG.

Usage: check_plot.py <quadrotor-sim> <plot_quadrotor.py> <scratch dir>. Runs the plot script
with this interpreter; exit 77 (skipped) when it lacks matplotlib. Standard library only.
"""
import os
import subprocess
import sys

sim, script, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
csv_path, png = os.path.join(work, "sim.csv"), os.path.join(work, "sim.png")
subprocess.run([sim, "--trajectory", "circle", "--duration", "3", "-o", csv_path], check=True,
               stdout=subprocess.DEVNULL)
if os.path.exists(png):
    os.remove(png)
rc = subprocess.run([sys.executable, script, csv_path, png]).returncode
if rc == 77:
    sys.exit(77)
with open(png, "rb") as f:
    ok = rc == 0 and f.read(8) == b"\x89PNG\r\n\x1a\n"
print("PNG written" if ok else "FAIL: no PNG (rc %d)" % rc)
sys.exit(0 if ok else 1)
