#!/usr/bin/python3
"""Hydrostatic tank acceptance check.

Reads the last snapshot of a run and compares with the analytic
P = rho g (H - y):
  - L2 error of the fluid pressure relative to rho g H      < 3 %
  - bottom pressure (mean over the lowest fluid row, the particles within
    half a spacing of the lowest one)                      within 2 %
  - RMS speed over the fluid particles                      < 1 % of sqrt(g H)
The largest speed is printed, not bounded: 3.3-3.5 % of sqrt(g H) at t = 1 s
in the acceptance runs, 7.5 % at the deck's end, 2 s, with hundreds of
particles above 1 % (verification/findings.md, "The hydrostatic gate").
The acceptance runs stop at t = 1 s, not at the deck's End Time; the
CMakeLists.txt beside this file names every parameter they depend on.
With --moving-frame the tank moves (Boundaries/Moving Wall): heights and
velocities are taken relative to its walls (their mean displacement since
the first snapshot and their mean velocity), and g is the effective gravity
of the tank's frame, |g - a|.
Usage: check_hydrostatic.py RUN_DIR [H] [rho0] [g] [--moving-frame]
"""
import glob
import sys

import h5py
import numpy as np

moving = "--moving-frame" in sys.argv
args = [a for a in sys.argv[1:] if a != "--moving-frame"]
run = args[0]
H = float(args[1]) if len(args) > 1 else 0.3
rho0 = float(args[2]) if len(args) > 2 else 1000.0
g = float(args[3]) if len(args) > 3 else 9.81

snapshots = sorted(glob.glob(f"{run}/snapshot_*.h5"))
last = snapshots[-1]
with h5py.File(last, "r") as f:
    x = f["position"][:]
    p = f["pressure"][:]
    u = f["velocity"][:]
    kind = f["kind"][:]
    ids = f["id"][:]
    time = f.attrs["time"]
fluid = kind == 0
with h5py.File(snapshots[0], "r") as f:  # the lattice the run started from
    first_kind = f["kind"][:]
    first = dict(zip(f["id"][:], f["position"][:, 1]))
    rows = np.unique(np.round(f["position"][first_kind == 0, 1], 9))
spacing = np.min(np.diff(rows))
if moving:  # the tank's frame: heights from its walls' displacement, velocities from theirs
    walls = ~fluid
    lift = np.mean([x[k, 1] - first[i] for k, i in zip(np.nonzero(walls)[0], ids[walls])])
    x = x.copy()
    x[:, 1] -= lift
    wall_velocity = u[walls].mean(axis=0)
    u = u - wall_velocity
    print(f"tank frame: the walls rose {lift:.4f} m and move at {wall_velocity} m/s")
y = x[fluid, 1]
exact = rho0 * g * np.maximum(H - y, 0.0)
scale = rho0 * g * H
l2 = np.sqrt(np.mean((p[fluid] - exact) ** 2)) / scale
bottom = y < y.min() + 0.5 * spacing  # the lowest row of fluid particles
bottom_error = abs(p[fluid][bottom].mean() - exact[bottom].mean()) / exact[bottom].mean()
speeds = np.sqrt((u[fluid] ** 2).sum(axis=1)) / np.sqrt(g * H)
speed = np.sqrt(np.mean(speeds ** 2))
print(f"{last} at t = {time:.3f} s: L2 error {100 * l2:.2f} % (bound 3 %), bottom pressure error "
      f"{100 * bottom_error:.2f} % (bound 2 %, {bottom.sum()} particles in the lowest row), RMS speed {100 * speed:.2f} % of sqrt(gH) (bound 1 %), "
      f"max speed {100 * speeds.max():.2f} %")
failed = [name for name, value, bound in
          [("L2", l2, 0.03), ("bottom", bottom_error, 0.02), ("speed", speed, 0.01)] if not value < bound]
if failed:
    print("FAIL:", ", ".join(failed))
    sys.exit(1)
print("PASS")
