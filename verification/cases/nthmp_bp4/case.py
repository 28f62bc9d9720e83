"""NTHMP benchmark 4, the breaking case H/d = 0.3: a solitary wave runs up the
1:19.85 beach of the Caltech tank (inputs/tsunami/solitary_beach_2d.xml,
d = 0.15 m). Reference: the laboratory surface profiles at t/tau = 15, 20,
25, 30 (verification/data/nthmp_bp04, Synolakis 1987), tau = sqrt(d/g).

Metrics, from the snapshots (every 5 tau; the one nearest each profile time):
  profile_T      mean |eta - eta_lab| / (range of eta_lab) over the laboratory
                 points of time T, eta the run's surface above the still-water
                 level at the point: the highest fluid particle within half a
                 spacing of it (in x) plus dx/2, or the bed where no fluid is
                 (dry land: the surface is the ground)
  profile_error  the mean of the four
  max_runup      the run's largest run-up over d (runup.csv; Probes/Run-up),
                 reported: the benchmark data here hold no measured run-up

Bounds: 10 % on each profile's error, the upper end of the laboratory
tolerance the NTHMP guidelines give for gauges (5-10 %, NOAA OAR PMEL-135).
Runs: EISPH at d/dx = 15 (quick, 28 s on 2 ranks) and 30; ISPH at 15 and 30
(full suite: 292 s at 15 on a loaded machine); WCSPH at 15 (full suite).

Measured at d/dx = 15 (2 ranks, 2026-12-15): EISPH profile errors 11.8, 12.2,
16.9, 10.1 % at t/tau = 15, 20, 25, 30, run-up R/d = 0.431; ISPH 10.2, 10.8,
15.6, 9.5 %, R/d = 0.366. The wave's shape, its breaking by t/tau = 20 and
the run-up tongue follow the laboratory's (figure); what the metric counts
most is the surface's particle noise and the splash above it (single
particles read as surface), and at t/tau = 25 the bore's front on the dry
beach. EISPH's four were recorded as known defects until a finer run or a
smoother surface reading says which part is the scheme's.

With the wall contact (Boundaries/Wall Contact = 0.75 dx, the default since
2026-12-16; doc/theory.md) the same EISPH run gives 11.6, 13.3, 18.2 and
9.5 % (without it, on the same binary: 11.8, 12.2, 16.9, 10.1 %): t/tau = 30
is bounded from then on, the other three stay known defects. The run-up
falls from R/d = 0.431 to 0.359, beside ISPH's 0.366 without the contact;
the contact changed 38,344 of the run's 4.1e7 fluid particle-steps, at the
run-up tongue, and removes the approach to the bed inelastically (e = 0).
The benchmark data hold no measured run-up to say which is right.

With the deck's particle shifting (interior particles only, since
2026-12-17; verification/findings.md, "Lake at rest on terrain") the same
EISPH run gives 9.8, 12.3, 16.8 and 7.9 % and R/d = 0.391: t/tau = 15 and 30
are bounded, 20 and 25 stay known defects. With the tangential near-surface
shift of Lind et al. (2012) instead the still shoreline crept 0.2 m up the
dry beach before the wave came, and R/d was 0.792.
"""
from pathlib import Path

import numpy as np

from suite import Run
from suite.readers import snapshot, snapshot_paths, summary

TITLE = "NTHMP benchmark 4: solitary wave on a simple beach, H/d = 0.3 (2D)"
DECK = "../../../inputs/tsunami/solitary_beach_2d.xml"
REFERENCE = "laboratory profiles, Synolakis (1987), NTHMP benchmark 4 (verification/data/nthmp_bp04)."
DATA = Path(__file__).resolve().parents[2] / "data" / "nthmp_bp04" / "profiles"
D, G = 0.15, 9.81
TAU = np.sqrt(D / G)
TIMES = (15, 20, 25, 30)
QUICK = 0.01


def runs():
    out = []
    # ISPH at d/dx = 30 would take about 40 minutes here (292 s at 15, 8 times the particle-steps).
    for dx in (0.01, 0.005):
        for scheme in ("EISPH", "ISPH") if dx == 0.01 else ("EISPH",):
            out.append(Run(scheme=scheme, spacing=dx, quick=(dx == QUICK and scheme == "EISPH")))
    out.append(Run(scheme="WCSPH", spacing=0.01, set={"Physics/Particle Shifting": "None"}))  # WCSPH does not shift
    return out


def laboratory(T):
    d = np.loadtxt(DATA / f"Case0_3.t={T}")
    return d[:, 0], d[:, 1]


def bed(x):
    """Bed elevation over d at x/d (z up, still water 0): the 1:19.85 beach, flat at -1 beyond X0."""
    return np.maximum(-x / 19.85, -1.0)


def surface(snap, xd, dx):
    fluid = snap["kind"] == 0
    x = snap["position"][fluid, 0] / D
    z = snap["position"][fluid, 1] / D
    out = np.empty_like(xd)
    for k, xk in enumerate(xd):
        near = np.abs(x - xk) <= 0.5 * dx / D
        out[k] = z[near].max() + 0.5 * dx / D if near.any() else bed(xk)
    return out


def nearest_snapshot(out_dir, t):
    paths = snapshot_paths(out_dir)
    times = [snapshot(p, fields=())["time"] for p in paths]
    return paths[int(np.argmin(np.abs(np.array(times) - t)))]


def metrics(run, out_dir):
    m = {}
    errors = []
    for T in TIMES:
        xl, el = laboratory(T)
        snap = snapshot(nearest_snapshot(out_dir, T * TAU), fields=("position", "kind"))
        e = surface(snap, xl, run.spacing)
        err = float(np.mean(np.abs(e - el)) / (el.max() - el.min()))
        m[f"profile_{T}"] = err
        errors.append(err)
    m["profile_error"] = float(np.mean(errors))
    m["max_runup"] = summary(out_dir).get("max run-up", float("nan")) / D
    return m


PRIMARY = "profile_error"
BOUNDS = {f"profile_{T}": 0.10 for T in TIMES}
KNOWN_DEFECTS = {f"profile_{T}": (0.10, "EISPH") for T in (20, 25)}


def figures(rows, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed"]
    if not done:
        return []
    fig, axes = plt.subplots(len(TIMES), 1, figsize=(9, 9), sharex=True)
    colours = {"EISPH": "tab:blue", "ISPH": "tab:red", "WCSPH": "tab:green"}
    for ax, T in zip(axes, TIMES):
        xl, el = laboratory(T)
        xs = np.linspace(-8, 14, 400)
        ax.fill_between(xs, bed(xs), -1.05, color="0.85")
        ax.plot(xl, el, "k.", ms=3, label="laboratory")
        for label in ("EISPH", "ISPH", "WCSPH"):
            mine = [r for r in done if r["scheme"] == label]
            if not mine:
                continue
            r = min(mine, key=lambda r: r["spacing"])
            snap = snapshot(nearest_snapshot(r["out_dir"], T * TAU), fields=("position", "kind"))
            xd = np.linspace(-8, 14, 441)
            ax.plot(xd, surface(snap, xd, r["spacing"]), lw=1.0, color=colours[label],
                    label=f"{label} d/dx {D / r['spacing']:.0f}")
        ax.set_ylim(-0.2, 0.6)
        ax.set_ylabel("eta / d")
        ax.set_title(f"t / tau = {T}", fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("x / d (seaward)")
    fig.tight_layout()
    fig.savefig(Path(fig_dir) / "nthmp_bp4_profiles.png", dpi=110)
    plt.close(fig)
    return [("nthmp_bp4_profiles.png", "NTHMP benchmark 4, H/d = 0.3: surface profiles against the laboratory's. "
             "`run_suite.py --build build --cases nthmp_bp4`")]
