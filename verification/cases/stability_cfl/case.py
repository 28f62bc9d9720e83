"""Time-step sweep: the Lobovsky dam break at H/dx = 20 (dx = 15 mm) through
the impact and run-up, to t = 0.6 s (t sqrt(g/H) = 3.4), with the advective
CFL number dt = CFL h / max(U_ref, max |u|) from 0.02 to 1 (U_ref = sqrt(2 g H);
the force limit 0.25 sqrt(h/g) binds only above CFL 1.3 here). Unstable as
defined in verification/suite/stability.py, with the kinetic energy bound at
the column's initial potential energy M g H / 2 (a dam break can only lose
energy). The quick runs check that the default, CFL = 0.1, is stable for
both schemes. WCSPH sweeps its acoustic number instead, dt = CFL min(sqrt(h/|a|),
h / (c0 + |u|)) (Scheme/Acoustic CFL Number, default 0.2), with the advective
number raised to 1 so that the acoustic limit, always the smaller, is the one
swept; it runs without the SPS model, which it lacks.
"""
from suite import Run
from suite.plots import stability_map
from suite.stability import classify

TITLE = "Stability: advective CFL number"
DECK = "../../../inputs/dam_break_2d.xml"
REFERENCE = "criterion in verification/suite/stability.py (blow-up, density error > 10 %, energy created)."
CFLS = (0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0)
ACOUSTIC = (0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.75, 1.0)
ENERGY = 1000.0 * 0.6 * 0.3 * 9.81 * 0.15  # M g H / 2 per metre of depth (J/m)


def runs():
    return [Run(scheme=s, spacing=0.015, quick=(c == 0.1), tag=f"cfl{c:g}",
                set={"Time/CFL Number": f"{c:g}", "Time/End Time": "0.6", "Output/Snapshot Interval": "0",
                     "Stability/Guard": "Off"})
            for s in ("EISPH", "ISPH") for c in CFLS] + \
        [Run(scheme="WCSPH", spacing=0.015, tag=f"acoustic{c:g}",
             set={"Scheme/Acoustic CFL Number": f"{c:g}", "Time/CFL Number": "1", "Time/End Time": "0.6",
                  "Output/Snapshot Interval": "0", "Stability/Guard": "Off", "Physics/Turbulence Model": "None"})
         for c in ACOUSTIC]


def metrics(run, out_dir):
    m = classify(out_dir, ENERGY, 1.0)
    m["cfl"] = float(run.set.get("Scheme/Acoustic CFL Number", run.set["Time/CFL Number"]))
    return m


BOUNDS = {"unstable": 0.5}


def figures(rows, fig_dir):
    rows = [dict(r, series="acoustic") if r["scheme"] == "WCSPH" else r for r in rows]
    stability_map(rows, "cfl", f"{fig_dir}/stability_cfl.png", "Dam break H/dx = 20 to t* = 3.4",
                  "CFL number (dt = CFL h / U; WCSPH acoustic: dt = CFL h / (c0 + U))")
    return [("stability_cfl.png", "Stability against the CFL number. `run_suite.py --build build --cases stability_cfl`")]
