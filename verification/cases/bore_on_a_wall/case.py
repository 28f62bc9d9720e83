"""A current stopped by a wall: the reflected bore and its force on the wall
(inputs/tsunami/bore_on_a_wall_3d.xml, 3D). Water h1 = 0.05 m deep flows at
u1 = 0.3 m/s down a channel W = 0.1 m wide, fed by the inflow boundary, into
a building spanning the channel. A bore of depth h2 runs back upstream at
speed w and leaves the water behind it at rest against the wall.

Reference: shallow-water theory, nobody's run. Across the bore, in its own
frame, mass h1 (u1 + w) = h2 w and momentum
h1 (u1 + w)^2 + g h1^2 / 2 = h2 w^2 + g h2^2 / 2 give h2 = 0.0734 m and
w = 0.642 m/s; the water at rest at the wall is hydrostatic, so the force on
the wall is F = rho g h2^2 W / 2 = 2.64 N. Assumptions: hydrostatic
pressure and a uniform velocity over the depth on both sides of the bore
(the front's own curvature is not measured: the averages start once it is
4 h2 from the wall), no friction, and the bore's quasi-steady state after
the impact surge of t = 0.

Metrics (building_forces.csv, tsunami_gauges.csv), averaged over
t = 0.5-1.3 s (the bore 0.32-0.83 m upstream of the wall, short of the
inflow plane 1 m away):
  force_error   |mean Fx / F - 1|
  depth_error   |mean depth at the gauge 0.02 m in front of the wall / h2 - 1|
  speed_error   |w_m / w - 1|, w_m = 0.25 m / (time the depth at x = 0.35 m
                first passes (h1 + h2) / 2 - time it does at x = 0.6 m)
  surge         peak Fx over F (reported): the impact of t = 0

Bounds: 10 % on the force: the SPH free surface (zero pressure on the top
row of particles, dx/2 below the surface) makes a hydrostatic force short
by about dx/h2 = 7 % at this spacing (building_forces_hydrostatic.py
measures 7.5 % on still water at dx/d = 0.1), and the shallow-water
idealisation adds its own few per cent; 5 % on the depth and on the speed.
Runs (full suite only): EISPH and ISPH at dx = 0.005 m (h1/dx = 10) and
0.01 m.

Measured (2 ranks, 2026-12-17; the two runs at h1/dx = 10 each ran alone on
the machine): at h1/dx = 10 EISPH gives the force 6.9 % short,
the depth at the wall 1.3 % and the bore's speed 2.6 % off (553 s); ISPH
5.4 %, 0.2 % and 3.3 % (2011 s, 3.6 times as long). At h1/dx = 5 EISPH
12.5 %, 1.4 %, 4.4 % (48 s), ISPH 11.1 %, 0.1 %, 2.8 % (154 s). The force
converges at order 0.85 (EISPH) and 1.05 (ISPH) in dx, as the free-surface
deficit (dx/2 of the depth) would have it. The impact of t = 0 peaks at
2.0 F (EISPH) and 1.6 F (ISPH).
"""
import math

import numpy as np

from suite import Run
from suite.readers import series

TITLE = "A current stopped by a wall: reflected bore and wall force (3D)"
DECK = "../../../inputs/tsunami/bore_on_a_wall_3d.xml"
REFERENCE = "shallow-water bore (mass and momentum across it): h2, its speed w, the force rho g h2^2 W / 2."
RHO, G, H1, U1, W = 1000.0, 9.81, 0.05, 0.3, 0.1
WINDOW = (0.5, 1.3)
UPSTREAM, MIDDLE = 0.35, 0.6


def bore():
    """h2 and w of the bore reflected from the wall (bisection on the momentum balance)."""
    def excess(h2):
        w = H1 * U1 / (h2 - H1)
        return H1 * (U1 + w) ** 2 + 0.5 * G * H1 ** 2 - (h2 * w ** 2 + 0.5 * G * h2 ** 2)

    lo, hi = H1 * (1 + 1e-9), 5 * H1
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if excess(mid) > 0 else (lo, mid)
    h2 = 0.5 * (lo + hi)
    return h2, H1 * U1 / (h2 - H1)


H2, SPEED = bore()
FORCE = 0.5 * RHO * G * H2 ** 2 * W


def runs():
    return [Run(scheme=s, spacing=dx, set={"Output/Snapshot Interval": "0"})
            for s, dx in (("EISPH", 0.005), ("EISPH", 0.01), ("ISPH", 0.005), ("ISPH", 0.01))]


def first_passage(t, depth, level):
    above = np.nonzero(depth > level)[0]
    if above.size == 0:
        return math.nan
    k = above[0]
    if k == 0:
        return t[0]
    return t[k - 1] + (level - depth[k - 1]) / (depth[k] - depth[k - 1]) * (t[k] - t[k - 1])


def metrics(run, out_dir):
    names, f = series(out_dir, "building_forces")
    t, fx = f[:, 0], f[:, names.index("wall Fx[N]")]
    inside = (t >= WINDOW[0]) & (t <= WINDOW[1])
    gnames, g = series(out_dir, "tsunami_gauges")
    tg = g[:, 0]
    depth = {n: g[:, gnames.index(f"{n} depth[m]")] for n in ("upstream", "middle", "wall")}
    gin = (tg >= WINDOW[0]) & (tg <= WINDOW[1])
    level = 0.5 * (H1 + H2)
    dt = first_passage(tg, depth["upstream"], level) - first_passage(tg, depth["middle"], level)
    return {
        "force_error": abs(fx[inside].mean() / FORCE - 1.0),
        "depth_error": abs(depth["wall"][gin].mean() / H2 - 1.0),
        "speed_error": abs((MIDDLE - UPSTREAM) / dt / SPEED - 1.0),
        "surge": fx.max() / FORCE,
    }


PRIMARY = "force_error"
BOUNDS = {"force_error": 0.10, "depth_error": 0.05, "speed_error": 0.05}


def figures(rows, fig_dir):
    import os

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed"]
    if not done:
        return []
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.6))
    for r in done:
        names, f = series(r["out_dir"], "building_forces")
        label = f"{r['scheme']} dx {r['spacing']:g}"
        a.plot(f[:, 0], f[:, names.index("wall Fx[N]")], label=label)
        gnames, g = series(r["out_dir"], "tsunami_gauges")
        for n, style in (("middle", "-"), ("wall", "--")):
            b.plot(g[:, 0], g[:, gnames.index(f"{n} depth[m]")], style, label=f"{label} {n}")
    a.axhline(FORCE, color="k", lw=0.8, label="rho g h2^2 W / 2")
    a.axvspan(*WINDOW, color="0.9")
    a.set_xlabel("t (s)")
    a.set_ylabel("Fx on the wall (N)")
    a.set_ylim(0, 3 * FORCE)
    a.legend(fontsize=7)
    b.axhline(H2, color="k", lw=0.8, label="h2")
    b.axhline(H1, color="0.5", lw=0.8, label="h1")
    b.set_xlabel("t (s)")
    b.set_ylabel("depth (m)")
    b.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "bore_on_a_wall.png"), dpi=120)
    plt.close(fig)
    return [("bore_on_a_wall.png", "Force on the wall and depths at x = 0.6 m and in front of the wall against the "
             "shallow-water bore; averages over the grey window. `run_suite.py --build build --cases bore_on_a_wall`")]
