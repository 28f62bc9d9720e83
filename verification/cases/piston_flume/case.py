"""A solitary wave made by a piston wave maker (inputs/tsunami/piston_flume_2d.xml).

The flume's left wall moves by Goring's (1978) solitary-wave paddle law
(Boundaries/Moving Wall, boundaries/WallMotion.hpp) for H = 0.02 m on
d = 0.1 m (H/d = 0.2): stroke S = 0.103 m in 1.90 s, the crest leaving the
paddle at t = 0.952 s from x = S / 2. Tsunami gauges G1, G2, G3 stand 5, 10
and 15 d from there. The reference is the analytic solitary wave the paddle
is driven for, which nobody here computed: height H, celerity
c = sqrt(g (d + H)).

Metrics (from tsunami_gauges.csv, sampled every 0.01 s). Each gauge's eta
is taken from its own still-water reading over the 0.3 s before the
analytic wave reaches 1 % of H there: the free surface settles as the run
starts (EISPH's reading sinks by 1.3 mm, a quarter spacing, in the first
second; ISPH's swings by 3 mm), so a level read elsewhere or earlier would
count that settling as wave height.
  height_error   |crest height at G2 / H - 1| (after 10 d of travel)
  speed_error    |c_m / c - 1|, c_m = 10 d / (crest time at G3 - at G1)
  height_G1, height_G3   the crest heights at 5 and 15 d, over H (reported)
(crest time and height: suite/waves.py).

Bounds: the issue's, 5 % on each. Quick run: EISPH at d/dx = 20 (105 s on
2 ranks here, beside other work).

Measured (2026-12-16, 2 ranks; verification/findings.md): at d/dx = 20 the
crest at G1, G2, G3 is 0.95, 0.95, 0.96 H (EISPH), 0.92, 0.98, 0.91 H (ISPH)
and 0.95, 0.92, 0.87 H (WCSPH); the speed is within 0.5 % (EISPH), 4.7 %
(ISPH) and 3.3 % (WCSPH). EISPH at d/dx = 10: 0.79, 0.86, 0.90 H. The height
at 10 d is a known defect (EISPH 5.5 %, WCSPH 7.7 %): recorded, not loosened.
(Those runs gave the wall X'(t + dt); with the step's displacement velocity,
the code now, EISPH's quick run is 5.8 % low.)

With the deck's particle shifting (interior particles, since 2026-12-17;
verification/findings.md, "Lake at rest on terrain") EISPH's quick run gives
1.060, 0.954, 1.022 H at G1, G2, G3 (height error 4.6 %, within the bound by
less than its sensitivity to summation order, about 6 % of the value) and
its speed within 0.2 %; unshifted, on the same binary, 0.965, 0.929 and
0.955 H (7.1 %) and 1.7 %.
"""
import math

from suite import Run
from suite.readers import series
from suite.waves import crest, plot_gauge_waves, still_level

TITLE = "Piston wave maker: a solitary wave after 10 d (2D)"
DECK = "../../../inputs/tsunami/piston_flume_2d.xml"
REFERENCE = "analytic solitary wave of the paddle law: height H, celerity c = sqrt(g (d + H))."
H, D, G = 0.02, 0.1, 9.81
K = math.sqrt(3.0 * H / (4.0 * D ** 3))
C = math.sqrt(G * (D + H))
STROKE = 2.0 * H * math.tanh(3.8) / (D * K)
CREST_TIME = (3.8 / K) / C + H * math.tanh(3.8) / (C * D * K)  # the paddle at s = 0: half its motion
GAUGES = {"G1": STROKE / 2 + 5 * D, "G2": STROKE / 2 + 10 * D, "G3": STROKE / 2 + 15 * D}


def runs():
    # The deck shifts its particles; WCSPH does not offer shifting.
    out = [Run(scheme=s, spacing=0.005, quick=(s == "EISPH"),
               set={"Output/Snapshot Interval": "0", **({"Physics/Particle Shifting": "None"} if s == "WCSPH" else {})})
           for s in ("EISPH", "ISPH", "WCSPH")]
    # d/dx = 40 (0.0025) would take about 10 minutes here: not in the suite yet.
    out += [Run(scheme="EISPH", spacing=0.01, set={"Output/Snapshot Interval": "0"})]
    return out


def crest_time(x):
    """When the analytic crest passes x."""
    return CREST_TIME + (x - STROKE / 2) / C


def front_time(x):
    """When the analytic wave reaches 1 % of H at x (sech^2 = 0.01)."""
    return crest_time(x) - math.acosh(10.0) / (K * C)


def gauge_waves(out_dir):
    """Times and each gauge's eta from its own still level."""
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
# WCSPH's crest is 7.7 % low after 10 d at d/dx = 20 (it does not shift): see the docstring
# and verification/findings.md.
KNOWN_DEFECTS = {"height_error": (0.05, "WCSPH")}


def figures(rows, fig_dir):
    import os

    import numpy as np
    done = [r for r in rows if r["status"] == "completed"]
    if not done:
        return []
    gamma = math.sqrt(3.0 * H / (4.0 * D))
    plot_gauge_waves(done, GAUGES, lambda t, x: H / np.cosh(gamma / D * C * (t - crest_time(x))) ** 2, gauge_waves,
                     lambda g, x: f"{g}: {(x - STROKE / 2) / D:.0f} d from the paddle's crest position",
                     os.path.join(fig_dir, "piston_flume_gauges.png"), D, 2.8)
    return [("piston_flume_gauges.png", "Piston-made solitary wave at 5, 10, 15 d: the schemes against the analytic "
             "wave. `run_suite.py --build build --cases piston_flume`")]
