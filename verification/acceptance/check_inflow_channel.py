#!/usr/bin/python3
"""Steady-current acceptance check of the open boundaries
(inputs/tsunami/inflow_channel_2d.xml): water d deep flowing at U from the
Inflow plane to the Open Outlet plane, L apart, must keep its depth.

Reads diagnostics.csv (the fluid particle count N(t)) and
tsunami_gauges.csv (depth and depth-averaged velocity at the gauges):
  - the channel's mean depth N(t) dx^2 / L, at every sample,   within 1 % of d
  - each gauge's depth, averaged over the run,                 within 1 % of d
  - each gauge's depth-averaged velocity, averaged over the run, within 2 % of U
The depth bound is the issue's (a steady channel holds its depth within 1 %
over 20 s). The velocity is the noisier reading (the particles within a
gauge's support carry the scheme's velocity noise, a few % of U) and gets
twice that. The instantaneous readings are printed, not bounded: they carry
the still-water noise of EISPH at d/dx = 10-20 (+-5 %, as in a closed tank).
Usage: check_inflow_channel.py RUN_DIR d U L dx
"""
import sys

import numpy as np

run, d, U, L, dx = sys.argv[1], *map(float, sys.argv[2:6])
diagnostics = np.loadtxt(f"{run}/diagnostics.csv", delimiter=",", comments="#", ndmin=2)
gauges = np.loadtxt(f"{run}/tsunami_gauges.csv", delimiter=",", comments="#", ndmin=2)
ok = True

mean_depth = diagnostics[:, 5] * dx * dx / L
worst = np.max(np.abs(mean_depth - d)) / d
print(f"channel mean depth N dx^2 / L: {mean_depth.min():.5f} to {mean_depth.max():.5f} m over "
      f"{diagnostics[-1, 0]:.1f} s (d = {d} m): worst {100 * worst:.2f} % (bound 1 %)")
ok &= worst <= 0.01
for g in range((gauges.shape[1] - 2) // 5):  # per gauge: eta, depth, bed, U, M
    depth, velocity = gauges[:, 3 + 5 * g], gauges[:, 5 + 5 * g]
    depth_error = abs(depth.mean() - d) / d
    velocity_error = abs(velocity.mean() - U) / U
    print(f"gauge {g + 1}: depth mean {depth.mean():.5f} m ({100 * depth_error:.2f} %, bound 1 %), range "
          f"{depth.min():.5f}-{depth.max():.5f}; velocity mean {velocity.mean():.5f} m/s "
          f"({100 * velocity_error:.2f} %, bound 2 %)")
    ok &= depth_error <= 0.01 and velocity_error <= 0.02
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
