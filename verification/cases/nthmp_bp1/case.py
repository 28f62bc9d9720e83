"""NTHMP benchmark 1, the analytic case H/d = 0.019: a non-breaking solitary
wave runs up the 1:19.85 beach (inputs/tsunami/solitary_beach_2d.xml with
H = 0.019 d, d = 0.15 m, the flat part lengthened to hold the wider wave).
Reference: the solution of the nonlinear shallow-water equations
(verification/data/nthmp_bp01; Synolakis 1987, Titov & Synolakis 1995),
tau = sqrt(d/g), and the run-up law R/d = 2.831 sqrt(cot beta) (H/d)^(5/4)
of the same theory (Synolakis 1987, eq. 30; 0.0884 here).

The wave is 0.29 spacings high at d/dx = 15 and 0.57 at 30: SPH needs about
H/dx = 5 for a clean wave, d/dx = 263 here (costs in the report).

Metrics, from tsunami_gauges.csv (gauges every d/2 from x = -2 d to 20 d,
and at 0.25 d and 9.95 d; eta above the still level from the water's
volume in the gauge's column, so finer than a spacing):
  profile_T     mean |eta - eta_ref| / (range of eta_ref) over the wet
                points of the analytic profile at t/tau = T (35, 45, 55, 65;
                the data hold no profile at 25), eta interpolated linearly
                between gauges, a dry gauge reading the bed
  series_0.25, series_9.95   the same for the series at x/d = 0.25, 9.95,
                to t/tau = 70 (the run's end; the data go on to 120)
  profile_error the mean of the four profiles
  runup_error   |R_max / R_law - 1|, R_max from runup.csv
Bounds: 10 % on each (NOAA OAR PMEL-135's for laboratory gauges and the
run-up; the analytic case has no measurement noise to allow for).

Measured (2 ranks, 2026-12-16): EISPH at d/dx = 15 (15,467 particles,
9,900 steps, 63 s): profile error 55 %, series 46 % and 56 %, run-up
0.021 d (76 % low); at d/dx = 30 (611 s): 18 %, 35 % and 23 %, run-up
0.077 d (13 % low): observed orders 1.6 (profiles) and 2.5 (run-up). ISPH
at 15 (243 s): 33 %, 46 % and 27 %, run-up 0.060 d. At these resolutions
the wave, 0.29 and 0.57 spacings high, is smaller than the surface's
settling at the start (the still level sinks by about 0.015 d, a quarter
spacing at d/dx = 15) and its particle noise; none meets the bounds.
H/dx = 5 is d/dx = 263: from the d/dx = 15 run, 307 times the particles
(4.8 M) and 17.5 times the steps (173,000), 8e11 particle-steps, about 95
hours at this machine's 2.4e6 particle-steps/s.
"""
from pathlib import Path

import numpy as np

from suite import Run
from suite.readers import series, summary

TITLE = "NTHMP benchmark 1: solitary wave on a simple beach, H/d = 0.019, analytic (2D)"
DECK = "../../../inputs/tsunami/solitary_beach_2d.xml"
REFERENCE = ("nonlinear shallow-water solution, NTHMP benchmark 1 (verification/data/nthmp_bp01); "
             "run-up law R/d = 2.831 sqrt(cot beta) (H/d)^1.25 (Synolakis 1987).")
DATA = Path(__file__).resolve().parents[2] / "data" / "nthmp_bp01"
D, G, RATIO, COT = 0.15, 9.81, 0.019, 19.85
TAU = np.sqrt(D / G)
TIMES = (35, 45, 55, 65)
RUNUP_LAW = 2.831 * np.sqrt(COT) * RATIO ** 1.25
GAMMA = np.sqrt(0.75 * RATIO)
CREST = COT * D + D * np.arccosh(np.sqrt(20.0)) / GAMMA  # X1 = X0 + L (m)
GAUGE_X = sorted(set(np.round(np.arange(-2.0, 20.01, 0.5), 2)) | {0.25, 9.95})
NAMES = [f"x{x:+.2f}d" for x in GAUGE_X]


def run_settings():
    return {
        "Scene/Solitary Wave/Height": f"{RATIO * D:.6g}",
        "Scene/Solitary Wave/Crest Position": f"{CREST:.6f}",
        "Scene/Terrain/Profile X": "{-1.5, 2.9775, 9.5}",
        "Domain/Upper Corner": "{9.6, 0.4}",
        "Time/End Time": f"{70 * TAU:.6f}",
        "Output/Snapshot Interval": "0",
        "Probes/Tsunami Gauges/Names": "{" + ", ".join(NAMES) + "}",
        "Probes/Tsunami Gauges/Positions": "{" + ", ".join(f"{x * D:.6g}" for x in GAUGE_X) + "}",
    }


def runs():
    # Not in the quick suite: at the resolutions affordable here the wave is a
    # fraction of a spacing and no bound is met (see the docstring).
    out = [Run(scheme="EISPH", spacing=0.01, set=run_settings())]
    out += [Run(scheme="ISPH", spacing=0.01, set=run_settings())]
    # d/dx = 30: 4 times the particles and twice the steps of d/dx = 15.
    out += [Run(scheme="EISPH", spacing=0.005, set=run_settings())]
    return out


def reference_profiles():
    d = np.genfromtxt(DATA / "canonical_profiles.txt", skip_header=5)
    return d[:, 0], {T: d[:, 1 + (T - 35) // 5] for T in TIMES}


def reference_series():
    """{x/d: (t/tau, eta/d)} of canonical_ts.txt, whose second series is shorter."""
    a, b = [], []
    with open(DATA / "canonical_ts.txt") as f:
        for line in f:
            try:
                v = [float(w) for w in line.split()]
            except ValueError:  # the header lines
                continue
            if len(v) >= 2:
                a.append(v[:2])
            if len(v) >= 4:
                b.append(v[2:4])
    return {0.25: np.array(a), 9.95: np.array(b)}


def bed(x):
    """Bed elevation over d at x/d: the 1:19.85 beach, flat at -1 beyond X0."""
    return np.maximum(-np.asarray(x) / COT, -1.0)


def gauge_eta(out_dir):
    """Times (over tau) and eta over d at every gauge (columns in GAUGE_X
    order); a dry gauge (NaN) reads the bed: the surface is the ground."""
    names, d = series(out_dir, "tsunami_gauges")
    eta = np.stack([d[:, names.index(f"{n} eta[m]")] for n in NAMES], axis=1) / D
    dry = np.isnan(eta)
    eta[dry] = np.broadcast_to(bed(GAUGE_X), eta.shape)[dry]
    return d[:, 0] / TAU, eta


def relative_error(run, ref):
    wet = np.isfinite(ref)
    return float(np.mean(np.abs(run[wet] - ref[wet])) / (ref[wet].max() - ref[wet].min()))


def metrics(run, out_dir):
    t, eta = gauge_eta(out_dir)
    m = {}
    x_ref, profiles = reference_profiles()
    for T in TIMES:
        k = int(np.argmin(np.abs(t - T)))
        m[f"profile_{T}"] = relative_error(np.interp(x_ref, GAUGE_X, eta[k]), profiles[T])
    m["profile_error"] = float(np.mean([m[f"profile_{T}"] for T in TIMES]))
    for x, ref in reference_series().items():
        ref = ref[ref[:, 0] <= t[-1]]  # the run ends at 70 tau, the data at 120
        column = GAUGE_X.index(x)
        m[f"series_{x:g}"] = relative_error(np.interp(ref[:, 0], t, eta[:, column]), ref[:, 1])
    m["max_runup"] = summary(out_dir).get("max run-up", float("nan")) / D
    m["runup_error"] = abs(m["max_runup"] / RUNUP_LAW - 1.0)
    return m


PRIMARY = "profile_error"
BOUNDS = {**{f"profile_{T}": 0.10 for T in TIMES}, "series_0.25": 0.10, "series_9.95": 0.10, "runup_error": 0.10}


def figures(rows, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed"]
    if not done:
        return []
    colours = {"EISPH": "tab:blue", "ISPH": "tab:red", "WCSPH": "tab:green"}
    x_ref, profiles = reference_profiles()
    fig, axes = plt.subplots(len(TIMES) + 2, 1, figsize=(9, 12))
    for ax, T in zip(axes, TIMES):
        ax.plot(x_ref, profiles[T], "k-", lw=1.5, label="analytic (NSW)")
        for r in sorted(done, key=lambda r: (r["scheme"], -r["spacing"])):
            t, eta = gauge_eta(r["out_dir"])
            k = int(np.argmin(np.abs(t - T)))
            ax.plot(GAUGE_X, eta[k], lw=0.9, color=colours.get(r["scheme"]),
                    alpha=1.0 if r["spacing"] < 0.01 else 0.5, label=f"{r['scheme']} d/dx {D / r['spacing']:.0f}")
        ax.set_xlim(-2, 20)
        ax.set_ylabel("eta / d")
        ax.set_title(f"t / tau = {T}", fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=2)
    for ax, (x, ref) in zip(axes[len(TIMES):], reference_series().items()):
        ax.plot(ref[:, 0], ref[:, 1], "k-", lw=1.5)
        ax.set_xlim(0, 70)
        for r in sorted(done, key=lambda r: (r["scheme"], -r["spacing"])):
            t, eta = gauge_eta(r["out_dir"])
            ax.plot(t, eta[:, GAUGE_X.index(x)], lw=0.9, color=colours.get(r["scheme"]),
                    alpha=1.0 if r["spacing"] < 0.01 else 0.5)
        ax.set_ylabel("eta / d")
        ax.set_xlabel("t / tau")
        ax.set_title(f"series at x / d = {x:g}", fontsize=9)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(Path(fig_dir) / "nthmp_bp1.png", dpi=110)
    plt.close(fig)
    return [("nthmp_bp1.png", "NTHMP benchmark 1, H/d = 0.019: profiles and series against the analytic "
             "solution. `run_suite.py --build build --cases nthmp_bp1`")]
