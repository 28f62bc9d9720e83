"""Density-relaxation sweep: the hydrostatic tank at H/dx = 20 for 3 s, with
the alpha of the seed's eq. (9) from 0 to 1. Still water must stay still:
unstable (verification/suite/stability.py) when, besides a blow-up or a 10 %
density error, the kinetic energy passes 1 % of the column's potential energy
M g H / 2 (the settling of the default runs reaches 3e-3). The DESIGN predicts a slowly
growing long-wave mode in EISPH for alpha above about (pi h / 2 H)^2 / 4 =
3.5e-3 at this depth (h = 1.5 dx). The quick runs check the default alpha.
WCSPH has no alpha; its counterpart, the delta of its density diffusion
(Scheme/Density Diffusion, default 0.1), is swept from 0 to 1 on the same
tank with the same criterion.
"""
from suite import Run
from suite.plots import stability_map
from suite.stability import classify

TITLE = "Stability: density relaxation alpha (WCSPH: density diffusion delta)"
DECK = "../../../inputs/hydrostatic_2d.xml"
REFERENCE = "criterion in verification/suite/stability.py (blow-up, density error > 10 %, energy growth)."
ALPHAS = (0.0, 1e-4, 5e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0)
ENERGY = 1000.0 * 0.6 * 0.3 * 9.81 * 0.15
DEFAULT = 5e-4
DELTAS = (0.0, 0.025, 0.05, 0.1, 0.2, 0.5, 1.0)


def runs():
    return [Run(scheme=s, spacing=0.015, quick=(a == DEFAULT), tag=f"alpha{a:g}",
                set={"Scheme/Density Relaxation": f"{a:g}", "Time/End Time": "3.0", "Output/Snapshot Interval": "0",
                     "Stability/Guard": "Off"})
            for s in ("EISPH", "ISPH") for a in ALPHAS] + \
        [Run(scheme="WCSPH", spacing=0.015, tag=f"delta{d:g}",
             set={"Scheme/Density Diffusion": f"{d:g}", "Time/End Time": "3.0", "Output/Snapshot Interval": "0",
                  "Stability/Guard": "Off"})
         for d in DELTAS]


def metrics(run, out_dir):
    m = classify(out_dir, ENERGY, 0.01)
    if run.scheme == "WCSPH":
        m["delta"] = float(run.set["Scheme/Density Diffusion"])
        return m
    m["alpha"] = float(run.set["Scheme/Density Relaxation"])
    return m


BOUNDS = {"unstable": 0.5}


def figures(rows, fig_dir):
    projection = [r for r in rows if "alpha" in r["metrics"]]
    shown = [dict(r, metrics=dict(r["metrics"], alpha=max(r["metrics"]["alpha"], 3e-5))) for r in projection]
    stability_map(shown, "alpha", f"{fig_dir}/stability_alpha.png",
                  "Hydrostatic tank H/dx = 20, 3 s (alpha = 0 drawn at 3e-5)", "density relaxation alpha")
    out = [("stability_alpha.png", "Stability against alpha. `run_suite.py --build build --cases stability_alpha`")]
    diffusion = [r for r in rows if "delta" in r["metrics"]]
    if diffusion:
        shown = [dict(r, metrics=dict(r["metrics"], delta=max(r["metrics"]["delta"], 0.01))) for r in diffusion]
        stability_map(shown, "delta", f"{fig_dir}/stability_density_diffusion.png",
                      "Hydrostatic tank H/dx = 20, 3 s (delta = 0 drawn at 0.01)", "WCSPH density diffusion delta")
        out.append(("stability_density_diffusion.png", "WCSPH: stability against its density diffusion delta. "
                    "`run_suite.py --build build --cases stability_alpha`"))
    return out
