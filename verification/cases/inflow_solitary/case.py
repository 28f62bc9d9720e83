"""A solitary wave brought in by the inflow boundary (inputs/tsunami/inflow_solitary_2d.xml).

The inflow plane at x = 0 (Boundaries/Inflow, boundaries/OpenBoundary.hpp)
takes the surface elevation of a solitary wave of H = 0.02 m on d = 0.1 m
passing it, eta(t) = H sech^2(k c (t - t_c)), t_c = 0.904 s
(inputs/tsunami/inflow_solitary_series.py), and nothing else: the velocity
is the long-wave u = eta sqrt(g / (d + eta)). Tsunami gauges G1, G2, G3
stand 5, 10 and 15 d downstream. The reference is the analytic wave:
height H, celerity c = sqrt(g (d + H)), crest at x at t_c + x / c. This is
the hand-over a shallow-water model would make (JAGURS, GeoClaw output
as eta(t) at the SPH domain's edge).

Metrics as the piston's (cases/piston_flume), each gauge's eta from its own
still level over the 0.3 s before the analytic wave reaches 1 % of H there:
  height_error   |crest height at G2 / H - 1| (after 10 d of travel)
  speed_error    |c_m / c - 1|, c_m = 10 d / (crest time at G3 - at G1)
  height_G1, height_G3   the crest heights at 5 and 15 d, over H (reported)

Bounds: the issue's, 5 % on each. Quick run: EISPH at d/dx = 20.

Measured (2 ranks, 2026-12-16): at d/dx = 20 the crest at G1, G2, G3 is
0.986, 0.973, 0.961 H with EISPH (41 s; speed 0.9 % off c), 0.975, 0.929,
1.047 H with ISPH (230 s; 3.2 %) and 0.945, 0.914, 0.863 H with WCSPH
(171 s; 3.0 %); EISPH at d/dx = 10 is 0.94, 0.87, 0.91 H (6.5 s). Only
EISPH at d/dx = 20 meets the 5 % on the height; the speeds all do.

With the deck's particle shifting (interior particles, since 2026-12-17;
verification/findings.md, "Lake at rest on terrain") EISPH's quick run gives
1.055, 0.960, 1.022 H (height error 4.0 % against 4.9 % unshifted on the
same binary) and its speed within 0.15 % (2.1 %).
"""
import math

from suite import Run
from suite.readers import series
from suite.waves import crest, plot_gauge_waves, still_level

TITLE = "Inflow boundary: a solitary wave from eta(t) after 10 d (2D)"
DECK = "../../../inputs/tsunami/inflow_solitary_2d.xml"
REFERENCE = "analytic solitary wave of the inflow series: height H, celerity c = sqrt(g (d + H))."
H, D, G = 0.02, 0.1, 9.81
K = math.sqrt(3.0 * H / (4.0 * D ** 3))
C = math.sqrt(G * (D + H))
T_INFLOW = 3.8 / (K * C)  # the crest at the plane x = 0
GAUGES = {"G1": 5 * D, "G2": 10 * D, "G3": 15 * D}


def runs():
    # The deck shifts its particles; WCSPH does not offer shifting.
    out = [Run(scheme=s, spacing=0.005, quick=(s == "EISPH"),
               set={"Output/Snapshot Interval": "0", **({"Physics/Particle Shifting": "None"} if s == "WCSPH" else {})})
           for s in ("EISPH", "ISPH", "WCSPH")]
    out += [Run(scheme="EISPH", spacing=0.01, set={"Output/Snapshot Interval": "0"})]
    return out


def crest_time(x):
    return T_INFLOW + x / C


def front_time(x):
    """When the analytic wave reaches 1 % of H at x (sech^2 = 0.01)."""
    return crest_time(x) - math.acosh(10.0) / (K * C)


def gauge_waves(out_dir):
    names, d = series(out_dir, "tsunami_gauges")
    t = d[:, 0]
    waves = {}
    for g, x in GAUGES.items():
        eta = d[:, names.index(f"{g} eta[m]")]
        waves[g] = eta - still_level(t, eta, front_time(x))
    return t, waves


def metrics(run, out_dir):
    t, waves = gauge_waves(out_dir)
    found = {g: crest(t, waves[g], crest_time(x)) for g, x in GAUGES.items()}
    return {
        "height_error": abs(found["G2"][1] / H - 1.0),
        "speed_error": abs((GAUGES["G3"] - GAUGES["G1"]) / (found["G3"][0] - found["G1"][0]) / C - 1.0),
        "height_G1": found["G1"][1] / H,
        "height_G3": found["G3"][1] / H,
    }


PRIMARY = "height_error"
BOUNDS = {"height_error": 0.05, "speed_error": 0.05}


def figures(rows, fig_dir):
    import os

    import numpy as np
    done = [r for r in rows if r["status"] == "completed"]
    if not done:
        return []
    gamma = math.sqrt(3.0 * H / (4.0 * D))
    plot_gauge_waves(done, GAUGES, lambda t, x: H / np.cosh(gamma / D * C * (t - crest_time(x))) ** 2, gauge_waves,
                     lambda g, x: f"{g}: {x / D:.0f} d from the inflow plane",
                     os.path.join(fig_dir, "inflow_solitary_gauges.png"), D, 2.8)
    return [("inflow_solitary_gauges.png", "Inflow-made solitary wave at 5, 10, 15 d: the schemes against the "
             "analytic wave. `run_suite.py --build build --cases inflow_solitary`")]
