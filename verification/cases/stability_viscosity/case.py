"""Viscosity sweep: the Lobovsky dam break at H/dx = 20 to t = 0.6 s, laminar
(no turbulence model), with nu from water's 1e-6 to 1 m^2/s under the
default time-step rule (which includes the explicit viscous limit
dt <= 0.125 h^2 / nu), and at nu = 1 m^2/s, where that limit is the one
that binds (below the CFL step for every number tried), with the viscous
number from 1/16 to 1 to find where the explicit viscous step fails.
Unstable as in verification/suite/stability.py, kinetic energy bounded by
M g H / 2. The quick runs check water and nu = 0.1 at the default rule
(EISPH and ISPH). WCSPH's step is also bounded by its acoustic limit
0.2 h / (c0 + |u|) (about 1.1e-4 s here), below the viscous limit for
viscous numbers above about 0.3 at nu = 1.
"""
from suite import Run
from suite.plots import stability_map
from suite.stability import classify

TITLE = "Stability: viscosity and the explicit viscous limit"
DECK = "../../../inputs/dam_break_2d.xml"
REFERENCE = "criterion in verification/suite/stability.py (blow-up, density error > 10 %, energy created)."
NUS = (1e-6, 1e-4, 1e-3, 1e-2, 0.1, 1.0)
NUMBERS = (0.0625, 0.125, 0.25, 0.5, 1.0)
ENERGY = 1000.0 * 0.6 * 0.3 * 9.81 * 0.15
BASE = {"Time/End Time": "0.6", "Output/Snapshot Interval": "0", "Physics/Turbulence Model": "None",
        "Stability/Guard": "Off"}


def runs():
    out = [Run(scheme=s, spacing=0.015, quick=nu in (1e-6, 0.1) and s != "WCSPH", tag=f"nu{nu:g}",
               set=dict(BASE, **{"Physics/Kinematic Viscosity": f"{nu:g}"})) for s in ("EISPH", "ISPH", "WCSPH") for nu in NUS]
    out += [Run(scheme=s, spacing=0.015, tag=f"nu1-vn{v:g}",
                set=dict(BASE, **{"Physics/Kinematic Viscosity": "1", "Time/Viscous Number": f"{v:g}"}))
            for s in ("EISPH", "ISPH", "WCSPH") for v in NUMBERS if v != 0.125]
    return out


def metrics(run, out_dir):
    m = classify(out_dir, ENERGY, 1.0)
    m["nu"] = float(run.set["Physics/Kinematic Viscosity"])
    m["viscous_number"] = float(run.set.get("Time/Viscous Number", 0.125))
    return m


BOUNDS = {"unstable": 0.5}


def figures(rows, fig_dir):
    default = [r for r in rows if "vn" not in (r.get("tag") or "")]
    limit = [r for r in rows if r["metrics"].get("nu") == 1.0]
    stability_map(default, "nu", f"{fig_dir}/stability_viscosity.png",
                  "Dam break H/dx = 20, default dt rule", "kinematic viscosity nu (m^2/s)")
    stability_map(limit, "viscous_number", f"{fig_dir}/stability_viscous_number.png",
                  "Dam break H/dx = 20, nu = 1 m^2/s", "viscous number (dt = number h^2 / nu)")
    return [("stability_viscosity.png", "Stability against viscosity under the default time-step rule. "
             "`run_suite.py --build build --cases stability_viscosity`"),
            ("stability_viscous_number.png", "Stability against the viscous number at nu = 1 m^2/s. "
             "`run_suite.py --build build --cases stability_viscosity`")]
