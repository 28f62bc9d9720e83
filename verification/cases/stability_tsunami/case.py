"""Stability on a tsunami case: NTHMP benchmark 4's breaking wave (H/d = 0.3,
inputs/tsunami/solitary_beach_2d.xml at d/dx = 15, to t/tau = 35) with the
advective CFL number from 0.05 to 1 (EISPH, ISPH) and EISPH's density
relaxation alpha from 0 to 0.1, the stability guard off. Unstable as defined
in verification/suite/stability.py, with the kinetic energy bound at twice
the wave's total energy E = (8 / 3 sqrt 3) rho g d^3 (H/d)^(3/2) = 8.38 J/m
(Munk 1949): a solitary wave running up a beach can only lose energy; the
factor leaves room for the settling of the still water under it, whose
particle noise carries energy of its own (at the defaults, d/dx = 15, the
largest kinetic energy is 0.93 E with EISPH and 1.27 E with ISPH, the
initial 0.61 E). The runs at the defaults (CFL
0.1, alpha 5e-4) are those the guard would leave; nthmp_bp4 runs the
defaults with the guard on.

Measured (2 ranks, 2026-12-16; verification/findings.md): EISPH is stable
at CFL 0.05 to 0.15 (the default 0.1), creates energy at 0.2 (2.5 E) and
blows up from 0.3 (by t = 0.26 s); ISPH is stable at 0.1, creates energy at
0.2 and 0.3 (2.7 and 3.8 E) and blows up from 0.5. These set the guard's
CFL limits (EISPH 0.15, ISPH 0.1; doc/theory.md section 6). EISPH is stable for alpha from 0 to 0.03 and
creates energy at 0.1 (2.5 E); alpha = 3e-3 gives the least kinetic energy
(0.63 E) and density error (2.4 %). The breaking wave halves the CFL margin
the dam break leaves (verification/cases/stability_cfl).
"""
import math

from suite import Run
from suite.plots import stability_map
from suite.stability import classify

TITLE = "Stability: CFL number and alpha on the breaking solitary wave (NTHMP 4)"
DECK = "../../../inputs/tsunami/solitary_beach_2d.xml"
REFERENCE = "criterion in verification/suite/stability.py (blow-up, density error > 10 %, energy created)."
D, RATIO = 0.15, 0.3
ENERGY = 8.0 / (3.0 * math.sqrt(3.0)) * 1000.0 * 9.81 * D ** 3 * RATIO ** 1.5
CFLS = {"EISPH": (0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 0.75, 1.0), "ISPH": (0.1, 0.2, 0.3, 0.5, 1.0)}
ALPHAS = (0.0, 5e-4, 3e-3, 1e-2, 3e-2, 0.1)
COMMON = {"Output/Snapshot Interval": "0", "Stability/Guard": "Off"}


def runs():
    out = [Run(scheme=s, spacing=0.01, tag=f"cfl{c:g}", set={**COMMON, "Time/CFL Number": f"{c:g}"})
           for s, cfls in CFLS.items() for c in cfls]
    out += [Run(scheme="EISPH", spacing=0.01, tag=f"alpha{a:g}",
                set={**COMMON, "Scheme/Density Relaxation": f"{a:g}"}) for a in ALPHAS]
    return out


def metrics(run, out_dir):
    m = classify(out_dir, ENERGY, 2.0)
    if "Time/CFL Number" in run.set:
        m["cfl"] = float(run.set["Time/CFL Number"])
    else:
        m["alpha"] = float(run.set["Scheme/Density Relaxation"])
    return m


BOUNDS = {"unstable": 0.5}


def figures(rows, fig_dir):
    out = []
    cfl = [r for r in rows if "cfl" in r["metrics"]]
    if cfl:
        stability_map(cfl, "cfl", f"{fig_dir}/stability_tsunami_cfl.png",
                      "NTHMP 4, H/d = 0.3, d/dx = 15, to t/tau = 35", "CFL number (dt = CFL h / U)")
        out.append(("stability_tsunami_cfl.png", "Stability against the CFL number on the breaking solitary wave. "
                    "`run_suite.py --build build --cases stability_tsunami`"))
    alpha = [dict(r, metrics=dict(r["metrics"], alpha=max(r["metrics"]["alpha"], 1e-4)))
             for r in rows if "alpha" in r["metrics"]]
    if alpha:
        stability_map(alpha, "alpha", f"{fig_dir}/stability_tsunami_alpha.png",
                      "NTHMP 4, H/d = 0.3, d/dx = 15 (alpha = 0 drawn at 1e-4)", "density relaxation alpha")
        out.append(("stability_tsunami_alpha.png", "EISPH: stability against alpha on the breaking solitary wave. "
                    "`run_suite.py --build build --cases stability_tsunami`"))
    return out
