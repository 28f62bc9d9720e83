"""Deep water: hydrostatic columns N = 25, 50, 100, 200 particles deep
(dx = 10 mm, H = N dx, a tank 20 dx wide), for 10 sqrt(H/g), with alpha = 0,
1e-4, 5e-4 (the default) and 2e-3. The DESIGN expects a slowly growing
long-wave mode in EISPH for alpha above about (pi h / 2 H)^2 / 4, which
falls as 1/N^2: 5.6e-3 at N = 25, 3.5e-4 at N = 100, 8.7e-5 at N = 200.
Unstable as in verification/suite/stability.py, the kinetic energy bounded
by 1 % of M g H / 2. ISPH runs at alpha = 0 and the default only, and to
N = 100 (an N = 200 ISPH run takes about 10 minutes here). WCSPH, which has
no alpha, runs to N = 50 without density diffusion and with its default
delta = 0.1 (c0 = 20 sqrt(g H) for each column). The quick runs check the
default at N = 50 for EISPH and ISPH.
"""
import math

from suite import Run
from suite.plots import stability_map
from suite.stability import classify

TITLE = "Stability: deep water columns"
DECK = "../../../inputs/hydrostatic_2d.xml"
REFERENCE = "criterion in verification/suite/stability.py; EISPH limit alpha < (pi h / 2 H)^2 / 4 (DESIGN)."
DX, WIDTH = 0.01, 0.2
DEPTHS = (25, 50, 100, 200)
ALPHAS = (0.0, 1e-4, 5e-4, 2e-3)
DELTAS = (0.0, 0.1)  # WCSPH's density diffusion: none, and the default


def column(n, alpha):
    H = n * DX
    return {"Scene/Tank/Inner Upper Corner": f"{{{WIDTH}, {1.3 * H:g}}}",
            "Scene/Water Column/Upper Corner": f"{{{WIDTH}, {H:g}}}",
            "Domain/Upper Corner": f"{{{WIDTH + 0.1}, {1.5 * H:g}}}",
            "Probes/Pressure Sensors/Positions": f"{{{WIDTH / 2}, 0, 0, {H / 2:g}}}",
            "Probes/Water Level Gauges/Positions": f"{{{WIDTH / 2}}}",
            "Probes/Water Level Gauges/Top": f"{1.3 * H:g}",
            "Scheme/Density Relaxation": f"{alpha:g}",
            "Time/End Time": f"{10 * math.sqrt(H / 9.81):.4g}", "Output/Snapshot Interval": "0",
            "Stability/Guard": "Off"}


def runs():
    out = []
    for s in ("EISPH", "ISPH"):
        for n in DEPTHS if s == "EISPH" else DEPTHS[:-1]:
            for a in ALPHAS if s == "EISPH" else (0.0, 5e-4):
                out.append(Run(scheme=s, spacing=DX, quick=(n == 50 and a == 5e-4), tag=f"N{n}-alpha{a:g}",
                               set=column(n, a)))
    for n in DEPTHS[:-2]:  # N = 100 takes 77,000 acoustic steps (c0 = 20 sqrt(g H)): about 4 minutes here
        for d in DELTAS:
            wcsph = {k: v for k, v in column(n, 0.0).items() if k != "Scheme/Density Relaxation"}
            out.append(Run(scheme="WCSPH", spacing=DX, tag=f"N{n}-delta{d:g}",
                           set=dict(wcsph, **{"Scheme/Density Diffusion": f"{d:g}"})))
    return out


def metrics(run, out_dir):
    n = int(run.tag.split("-")[0][1:])
    H = n * DX
    m = classify(out_dir, 1000.0 * WIDTH * H * 9.81 * H / 2, 0.01)
    m["depth_particles"] = float(n)
    if run.scheme == "WCSPH":
        m["delta"] = float(run.set["Scheme/Density Diffusion"])
        return m
    m["alpha"] = float(run.set["Scheme/Density Relaxation"])
    m["alpha_limit"] = (math.pi * 1.5 * DX / (2 * H)) ** 2 / 4
    return m


BOUNDS = {"unstable": 0.5}


def figures(rows, fig_dir):
    shown = []
    for r in rows:
        a, d = r["metrics"].get("alpha"), r["metrics"].get("delta")
        if a is not None:
            shown.append(dict(r, series=f"alpha {a:g}"))
        elif d is not None:
            shown.append(dict(r, series=f"delta {d:g}"))
    stability_map(shown, "depth_particles", f"{fig_dir}/stability_deep_water.png",
                  "Hydrostatic columns, 10 sqrt(H/g)", "column depth in particles N = H / dx")
    return [("stability_deep_water.png", "Stability of deep columns per scheme and alpha (WCSPH: delta). "
             "`run_suite.py --build build --cases stability_deep_water`")]
