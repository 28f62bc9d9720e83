"""A solitary wave in a flat tank runs into a sponge (deck.xml).

The wave (Scene/Solitary Wave: H = 0.015 m on d = 0.1 m, H/d = 0.15, crest at
x = 1 m, travelling towards +x; Titov & Synolakis 1995) crosses tsunami gauges
G1, G2, G3 at x = 1.5, 2.0, 2.5 m and enters the sponge of Boundaries/Sponge
(x = 3.5 to 5.5 m, the tank's far wall, alpha_max = 10 1/s). The reference is
the analytic wave, which nobody here computed: celerity c = sqrt(g (d + H)),
height H, and no reflection.

Metrics (from tsunami_gauges.csv, sampled every 0.01 s). The free surface
settles in the first 0.1 s: the gauges' still-water reading drops by about a
third of a spacing as the surface particles rearrange, so eta is read from
the settled still water, the mean of G3 over t = 0.1-0.5 s (before the front
arrives: the analytic eta there is below 0.5 % of H).
  speed_error       |c_m / c - 1|, c_m = 1 m / (crest time at G3 - at G1), each
                    crest the highest within 0.5 s of the analytic crest time
  height_error      |crest height at G2 / H - 1| (G2: after 10 d of travel)
                    (crest time and height: the vertex of the least-squares parabola
                    through the samples within 0.1 s of the highest one)
  reflection        max |eta| at G3 after the incident wave has passed (from its crest
                    time plus (d / gamma) acosh(sqrt(50)) / c, when its profile has
                    fallen to 2 % of H, to the end), over H, of eta averaged over
                    0.2 s (the incident wave is 0.5 s wide at half height; the mean
                    removes the gauge's particle noise, about 5 % of H, not a wave)

Bounds: the issue's, 5 % on each. The case has no quick run: at d/dx = 20
(H/dx = 3) the run to 7 s takes 1360 s on 2 ranks here, more than the quick
suite's whole budget. The full suite also runs a control (tag nosponge): no
sponge and the far wall at x = 3.5 m, which reflects the wave back past G3
before 5 s; its reflection metric shows what the sponge removes.

Measured (EISPH, 2 ranks; verification/findings.md): speed 1.3 % slow; crest
15.2 mm at G1 (5 d of travel), 12.9 mm at G2 (10 d), 13.4 mm at G3 (15 d):
height_error 14 %; reflection 28 % of H with the sponge. Two known defects,
recorded, not loosened. The reflection is mostly the wave's mass: a
velocity-damping sponge stops the water but cannot remove it, and in a closed
tank the wave's volume 2 H d / gamma = 0.0089 m^2 comes back as a long hump
(spread over the 5.5 m tank it alone would raise the level by 1.6 mm,
11 % of H). Absorbing a solitary wave needs the mass to leave (an outflow
behind the sponge) or a relaxation of eta as well as u (Jacobsen's relaxation
zones).
"""
import math

import numpy as np

from suite import Run
from suite.readers import series
from suite.waves import crest

TITLE = "Solitary wave into a sponge (2D)"
DECK = "deck.xml"
REFERENCE = "analytic solitary wave: c = sqrt(g (d + H)), height H, no reflection."
H, D, G, CREST = 0.015, 0.1, 9.81, 1.0
GAUGES = {"G1": 1.5, "G2": 2.0, "G3": 2.5}


def runs():
    control = {"Boundaries/Sponge/Enabled": "false", "Scene/Tank/Inner Upper Corner": "{3.5, 0.2}",
               "Scene/Water Column/Upper Corner": "{3.5, 0.1}", "Time/End Time": "5.0"}
    return [Run(scheme="EISPH", spacing=0.005),
            Run(scheme="ISPH", spacing=0.005),
            Run(scheme="EISPH", spacing=0.005, tag="nosponge", set=control)]


def metrics(run, out_dir):
    names, d = series(out_dir, "tsunami_gauges")
    t = d[:, 0]
    raw = {g: d[:, names.index(f"{g} eta[m]")] for g in GAUGES}
    still = raw["G3"][(t >= 0.1) & (t <= 0.5)].mean()
    eta = {g: r - still for g, r in raw.items()}
    c = math.sqrt(G * (D + H))
    (t1, _), (t2, h2), (t3, _) = (crest(t, eta[g], (GAUGES[g] - CREST) / c) for g in ("G1", "G2", "G3"))
    gamma = math.sqrt(3.0 * H / (4.0 * D))
    window = t >= t3 + D / gamma * math.acosh(math.sqrt(50.0)) / c
    width = max(1, int(round(0.2 / (t[1] - t[0]))))
    smooth = np.convolve(eta["G3"], np.ones(width) / width, mode="same")
    inside = window & (t <= t[-1] - 0.1)  # the mean is complete there
    return {
        "speed_error": abs((GAUGES["G3"] - GAUGES["G1"]) / (t3 - t1) / c - 1.0),
        "height_error": abs(h2 / H - 1.0),
        "reflection": float(np.abs(smooth[inside]).max() / H) if inside.any() else float("nan"),
    }


PRIMARY = "height_error"
BOUNDS = {"speed_error": 0.05, "height_error": 0.05, "reflection": 0.05}
# At d/dx = 20 the wave loses 14 % of its height by 10 d of travel, and the
# closed tank returns the wave's mass past G3 (28 % of H): see the docstring
# and verification/findings.md.
KNOWN_DEFECTS = {"height_error": 0.05, "reflection": 0.05}
