"""The ISPH baseline's tolerance, chosen from data: ISPH with CG on the
symmetric system (Dirichlet columns eliminated, schemes/PressureMatrix.hpp)
at relative residual tolerances 1e-4 to 1e-10, on the hydrostatic tank
(H/dx = 40, to the deck's end time, 2 s) and the Lobovsky dam break (H/dx = 40,
to t sqrt(g/H) = 7). Errors against the references of those two cases
(analytic hydrostatic pressure; the experiment's sensors), and on Lobovsky
also against the tightest tolerance's sensor-1 trace (RMS of the 17 ms moving
averages over t* in [2, 7], rho g H), beside the wall time: the default is
the loosest tolerance whose errors match the tight runs'. The preconditioners
are compared at the default tolerance: CG + Chebyshev (degree 6), GMRES +
MueLu (its defaults: plain aggregation, Chebyshev smoother; CG stagnates
with MueLu on 2 ranks) and GMRES + Chebyshev on the same matrix (Belos'
default restart, 300).

No bounds: the case measures, it gates nothing (its choice is the default in
packages/schemes/SchemeParameters.cpp).
"""
from pathlib import Path

from suite import Run
from suite.harness import load_case

TITLE = "ISPH solver tolerance and preconditioner"
DECK = "../../../inputs/hydrostatic_2d.xml"
LOBOVSKY_DECK = "../../../inputs/dam_break_2d.xml"
REFERENCE = "as the hydrostatic and Lobovsky cases; on Lobovsky also the tightest tolerance (1e-10)."
TOLERANCES = ("1e-10", "1e-8", "1e-6", "1e-5", "1e-4")
DEFAULT_TOLERANCE = "1e-5"
SPACING = 0.0075  # H/dx = 40 on both decks

HERE = Path(__file__).resolve().parent
HYDROSTATIC = load_case(HERE.parent / "hydrostatic")
LOBOVSKY = load_case(HERE.parent / "dam_break_lobovsky")

PRECONDITIONERS = {
    "cheb": {"Scheme/Preconditioner/Type": "CHEBYSHEV", "Scheme/Preconditioner/chebyshev: degree": "6",
             "Scheme/Preconditioner/chebyshev: max eigenvalue": "2"},
    "muelu": {"Scheme/Preconditioner/Type": "MueLu"},
}


def solver(kind, tolerance):
    out = {"Scheme/Linear Solver/Type": "CG" if kind == "cheb" else "GMRES",
           "Scheme/Linear Solver/Convergence Tolerance": tolerance,
           "Scheme/Linear Solver/Maximum Iterations": "2000"}
    if kind == "gmres":
        out.update(PRECONDITIONERS["cheb"])
    else:
        out.update(PRECONDITIONERS[kind])
    return out


def runs():
    out = []
    for deck, extra in ((DECK, {"Output/Snapshot Interval": "0.5"}), (LOBOVSKY_DECK, {"Output/Snapshot Interval": "0"})):
        name = "hydro" if deck == DECK else "lobovsky"
        for tol in TOLERANCES:  # the tightest first: the others compare with it
            out.append(Run(scheme="ISPH", spacing=SPACING, deck=deck, tag=f"{name}-cheb-tol{tol}",
                           set={**extra, **solver("cheb", tol)}))
        for kind in ("muelu", "gmres"):
            out.append(Run(scheme="ISPH", spacing=SPACING, deck=deck, tag=f"{name}-{kind}-tol{DEFAULT_TOLERANCE}",
                           set={**extra, **solver(kind, DEFAULT_TOLERANCE)}))
    return out


def metrics(run, out_dir):
    if run.tag.startswith("hydro"):
        m = HYDROSTATIC.metrics(run, out_dir)
        return {k: m[k] for k in ("pressure_L2", "bottom_error", "rms_speed", "max_speed")}
    m = LOBOVSKY.metrics(run, out_dir)
    out = {k: m[k] for k in ("pressure_rms", "s1_plateau", "s1_impact_error")}
    tight = Path(out_dir).parent / f"ISPH-dx{run.spacing:.6g}-lobovsky-cheb-tol{TOLERANCES[0]}"
    if (tight / "pressure_sensors.csv").is_file():
        t, p = LOBOVSKY.load(out_dir)
        tt, pt = LOBOVSKY.load(tight)
        w = LOBOVSKY.WINDOW
        out["vs_tight_s1_rms"] = LOBOVSKY.rms_against(t, LOBOVSKY.smooth(t, p[:, 0], w)[1], tt,
                                                      LOBOVSKY.smooth(tt, pt[:, 0], w)[1], 2.0, 7.0)
    return out


PRIMARY = "pressure_L2"
BOUNDS = {}


def figures(rows, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed" and r.get("wall_seconds")]
    if not done:
        return []
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    panels = (("hydro", "pressure_L2", "hydrostatic: pressure L2 / (rho g H)"),
              ("lobovsky", "pressure_rms", "Lobovsky: sensors 1-4 RMS vs experiment"),
              ("lobovsky", "vs_tight_s1_rms", "Lobovsky: sensor 1 RMS vs tol 1e-10"))
    for ax, (deck, metric, title) in zip(axes, panels):
        for r in done:
            if not r["tag"].startswith(deck) or metric not in r["metrics"]:
                continue
            kind, tol = r["tag"].split("-")[1], r["tag"].split("tol")[-1]
            color = {"cheb": "tab:blue", "muelu": "tab:green", "gmres": "tab:red"}[kind]
            ax.scatter(r["wall_seconds"], max(r["metrics"][metric], 1e-6), color=color, s=18)
            ax.annotate(f"{kind} {tol}", (r["wall_seconds"], max(r["metrics"][metric], 1e-6)), fontsize=6)
        ax.set_xlabel("wall time (s, 2 ranks)")
        ax.set_title(title, fontsize=9)
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(Path(fig_dir) / "isph_tolerance.png", dpi=110)
    plt.close(fig)
    return [("isph_tolerance.png", "ISPH error against wall time by tolerance and preconditioner (CG unless "
             "'gmres'). `run_suite.py --build build --cases isph_tolerance`")]
