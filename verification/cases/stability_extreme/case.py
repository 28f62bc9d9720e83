"""Stiff and extreme starts, each scheme, at the default time-step rule and
alpha (guard on, as a user would run them):

  violent     a column 1.2 m tall and 0.3 m wide in the Lobovsky tank
              (1.61 x 1.5 m), dx = 15 mm, to 0.8 s: the surge hits the far
              wall at about sqrt(2 g 1.2) = 4.9 m/s
  perturbed   the hydrostatic tank (H/dx = 20) with every fluid particle
              moved by up to 0.25 dx per axis (Scene/Perturbation), 2 s
  close       the same with 0.5 dx: pairs closer than 0.1 dx exist
  splash      the Lobovsky dam break (H/dx = 20) with three isolated fluid
              particles high above the water (Scene/Extra Fluid Particles),
              thrown at 2-3 m/s, with almost no neighbours, to 0.6 s

Unstable as in verification/suite/stability.py; the kinetic-energy bound is
the column's potential energy M g H / 2 for the dam breaks and 5 % of it for
the perturbed tanks, whose lattice relaxes from its disorder (a still,
unperturbed tank stays below 1e-4). The quick runs are the close-particle
tank and the splash, EISPH and ISPH. WCSPH runs every scenario without the
SPS model, which it lacks.
"""
import os

from suite import Run
from suite.stability import classify

TITLE = "Stability: violent impact, perturbed and close particles, splash"
DECK = "../../../inputs/dam_break_2d.xml"
REFERENCE = "criterion in verification/suite/stability.py (blow-up, density error > 10 %, energy created)."
HYDROSTATIC = "../../../inputs/hydrostatic_2d.xml"
SCENARIOS = ("violent", "perturbed", "close", "splash")


def scenario(name):
    if name == "violent":
        return 0.015, {"Scene/Tank/Inner Upper Corner": "{1.61, 1.5}", "Scene/Water Column/Upper Corner": "{0.3, 1.2}",
                       "Domain/Upper Corner": "{1.72, 2.0}", "Probes/Reference Height": "1.2",
                       "Probes/Water Level Gauges/Top": "1.5", "Time/End Time": "0.8"}
    if name in ("perturbed", "close"):
        return 0.015, {"Scene/Perturbation/Amplitude": "0.25" if name == "perturbed" else "0.5",
                       "Time/End Time": "2.0"}
    return 0.015, {"Scene/Extra Fluid Particles/Positions": "{1.2, 0.5, 0.9, 0.55, 1.4, 0.45}",
                   "Scene/Extra Fluid Particles/Velocities": "{-2, 2, 1, 2, -1, -2}", "Time/End Time": "0.6"}



def runs():
    out = []
    for s in ("EISPH", "ISPH", "WCSPH"):
        for name in SCENARIOS:
            dx, overrides = scenario(name)
            overrides = dict(overrides, **{"Output/Snapshot Interval": "0"})
            if s == "WCSPH":  # without the SPS model, which WCSPH lacks
                overrides["Physics/Turbulence Model"] = "None"
            out.append(Run(scheme=s, spacing=dx, quick=name in ("close", "splash") and s != "WCSPH", tag=name,
                           set=overrides,
                           deck=HYDROSTATIC if name in ("perturbed", "close") else ""))
    return out


def metrics(run, out_dir):
    if run.tag in ("perturbed", "close"):
        energy, bound = 1000.0 * 0.6 * 0.3 * 9.81 * 0.15, 0.05
    elif run.tag == "violent":
        energy, bound = 1000.0 * 0.3 * 1.2 * 9.81 * 0.6, 1.0
    else:
        energy, bound = 1000.0 * 0.6 * 0.3 * 9.81 * 0.15, 1.0
    m = classify(out_dir, energy, bound)
    m["scenario"] = float(SCENARIOS.index(run.tag))
    return m


BOUNDS = {"unstable": 0.5}


def figures(rows, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 0.7 + 0.45 * max(len({r["scheme"] for r in rows}), 2)))
    labels = sorted({r["scheme"] for r in rows})
    for k, label in enumerate(labels):
        for r in rows:
            if r["scheme"] != label or "unstable" not in r["metrics"]:
                continue
            x = r["metrics"]["scenario"]
            if r["metrics"]["unstable"] > 0.5:
                ax.plot(x, k, "x", color="tab:red", markersize=9, mew=2)
            else:
                ax.plot(x, k, "o", color="tab:green", markersize=8)
    ax.set_xticks(range(len(SCENARIOS)))
    ax.set_xticklabels(SCENARIOS)
    ax.set_yticks(range(len(labels)))
    ax.set_yticklabels(labels)
    ax.set_xlim(-0.5, len(SCENARIOS) - 0.5)
    ax.set_ylim(-0.7, len(labels) - 0.3)
    ax.set_title("Extreme starts (o stable, x unstable)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "stability_extreme.png"), dpi=110)
    plt.close(fig)
    return [("stability_extreme.png", "Stability of the extreme starts. "
             "`run_suite.py --build build --cases stability_extreme`")]
