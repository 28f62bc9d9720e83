"""Lake at rest on terrain (issue 11): still water over the 1:19.85 beach of
NTHMP benchmark 4 (inputs/tsunami/lake_at_rest_2d.xml, d = 0.15 m, 5 s) and
over a crop of the Monai valley bathymetry (inputs/tsunami/lake_at_rest_3d.xml,
d = 0.075-0.085 m, 2 s). Both start from the hydrostatic pressure; at rest the
water must stay so.

Metrics, from the last snapshot (fluid particles):
  rms_speed, max_speed  RMS and largest speed over sqrt(g d_max)
  pressure_L2           || p - rho g (0 - z) || / || rho g (0 - z) ||, the
                        still-water level at z = 0
  below_bed             fluid particles below the bed (2D: the deck's
                        piecewise-linear profile; 3D: the raster, bilinear)
  deepest_below_bed     how far below the bed the deepest of them is, in dx

Bounds: the issue's RMS < 1 %, max < 5 %, L2 < 2 %, no particle below the
bed. Runs: EISPH and ISPH, 2D and 3D at dx = 0.01 m (d/dx = 15 and 8), as
the decks are (shifted), unshifted, and with the tangential near-surface
shift; the quick run is EISPH in 2D (about 15 s on 2 ranks). Measured in
verification/findings.md ("Lake at rest on terrain", "Still water with
particle shifting").
"""
from pathlib import Path

import numpy as np

from suite import Run
from suite.readers import last_snapshot

TITLE = "Lake at rest on terrain (2D beach, 3D Monai crop)"
DECK = "../../../inputs/tsunami/lake_at_rest_2d.xml"
DECK_3D = "../../../inputs/tsunami/lake_at_rest_3d.xml"
REFERENCE = "analytic: u = 0, p = rho g (0 - z), the bed untouched."
RHO0, G = 1000.0, 9.81
BEACH_X, BEACH_Z = (-0.5, 2.9775, 4.0), (0.0251889, -0.15, -0.15)
MONAI = Path(__file__).resolve().parents[2] / "data" / "nthmp_bp07" / "Benchmark_2_Bathymetry.txt"
MONAI_CROP, MONAI_OFFSET = ((1.6, 2.0), (1.5, 1.9)), (1.6, 1.5)


def runs():
    # The decks shift (Physics/Particle Shifting = Fickian, interior particles
    # only); the "unshifted" series is the same run without it, and
    # "tangential" the near-surface rule of Lind et al. (2012).
    out = []
    variants = (("", {}), ("unshifted", {"Physics/Particle Shifting": "None"}),
                ("tangential", {"Physics/Shifting Near Surface": "Tangential"}))
    for tag, extra in variants:
        for scheme in ("EISPH", "ISPH"):
            out.append(Run(scheme=scheme, spacing=0.01, tag=tag, set=dict(extra),
                           quick=(scheme == "EISPH" and not tag)))
            out.append(Run(scheme=scheme, spacing=0.01, deck=DECK_3D, tag="-".join(filter(None, ("3d", tag))),
                           set=dict(extra)))
    return out


def monai_bed():
    """Bilinear bed z(x, y) of the 3D deck's crop, in its local coordinates (z up)."""
    d = np.loadtxt(MONAI, skiprows=1)
    xs, ys = np.unique(d[:, 0]), np.unique(d[:, 1])
    grid = np.full((xs.size, ys.size), np.nan)
    grid[np.searchsorted(xs, d[:, 0]), np.searchsorted(ys, d[:, 1])] = -d[:, 2]

    def bed(x, y):
        gx, gy = x + MONAI_OFFSET[0], y + MONAI_OFFSET[1]
        i = np.clip(np.searchsorted(xs, gx) - 1, 0, xs.size - 2)
        j = np.clip(np.searchsorted(ys, gy) - 1, 0, ys.size - 2)
        tx = (gx - xs[i]) / (xs[i + 1] - xs[i])
        ty = (gy - ys[j]) / (ys[j + 1] - ys[j])
        return ((1 - tx) * (1 - ty) * grid[i, j] + tx * (1 - ty) * grid[i + 1, j]
                + (1 - tx) * ty * grid[i, j + 1] + tx * ty * grid[i + 1, j + 1])
    return bed


def metrics(run, out_dir):
    s = last_snapshot(out_dir)
    fluid = s["kind"] == 0
    three_d = run.deck == DECK_3D
    x = s["position"][fluid][:, :3 if three_d else 2]
    z = x[:, -1]
    if three_d:
        bed = monai_bed()(x[:, 0], x[:, 1])
        gx = np.linspace(0, 0.4, 81)
        d_max = -monai_bed()(*np.meshgrid(gx, gx)).min()
    else:
        bed = np.interp(x[:, 0], BEACH_X, BEACH_Z)
        d_max = -min(BEACH_Z)
    u0 = np.sqrt(G * d_max)
    speeds = np.sqrt((s["velocity"][fluid] ** 2).sum(axis=1)) / u0
    exact = RHO0 * G * np.maximum(-z, 0.0)
    p = s["pressure"][fluid]
    below = bed - z
    return {
        "rms_speed": float(np.sqrt(np.mean(speeds ** 2))),
        "max_speed": float(speeds.max()),
        "pressure_L2": float(np.linalg.norm(p - exact) / np.linalg.norm(exact)),
        "below_bed": int((below > 0).sum()),
        "deepest_below_bed": float(max(below.max(), 0.0) / run.spacing),
    }


PRIMARY = "rms_speed"
BOUNDS = {"rms_speed": 0.01, "max_speed": 0.05, "pressure_L2": 0.02, "below_bed": 0.5}
# Not met by either scheme, shifted or not (verification/findings.md, "Lake
# at rest on terrain"): EISPH's quick run (2D, shifted) gives RMS 1.7 %, max
# 10 %, L2 4.6 % and 8 particles below the bed by at most 0.17 dx. Recorded,
# not loosened: the quick run fails once one of them is within its bound.
KNOWN_DEFECTS = {"rms_speed": (0.01, "EISPH"), "max_speed": (0.05, "EISPH"), "pressure_L2": (0.02, "EISPH"),
                 "below_bed": (0.5, "EISPH")}


def figures(rows, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from suite.readers import series
    done = [r for r in rows if r["status"] == "completed"]
    if not done:
        return []
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    styles = {"": "-", "unshifted": ":", "tangential": "--"}
    colours = {"EISPH": "tab:blue", "ISPH": "tab:red"}
    for ax, three_d in zip(axes, (False, True)):
        for r in done:
            tag = r["tag"] or ""
            if tag.startswith("3d") != three_d:
                continue
            variant = tag[3:] if three_d else tag
            names, d = series(r["out_dir"], "diagnostics")
            ax.semilogy(d[:, 0], np.maximum(d[:, names.index("kinetic energy[J]")], 1e-8), styles[variant],
                        color=colours[r["scheme"]], lw=1.0, label=f"{r['scheme']} {variant or 'shifted'}")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("kinetic energy (J/m)" if not three_d else "kinetic energy (J)")
        ax.set_title("3D Monai crop" if three_d else "2D beach (NTHMP 4)", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(Path(fig_dir) / "lake_at_rest_energy.png", dpi=110)
    plt.close(fig)
    return [("lake_at_rest_energy.png", "Lake at rest: the fluid's kinetic energy, which should stay 0, with the decks' "
             "shifting (interior particles), unshifted and with the tangential near-surface shift. "
             "`run_suite.py --build build --cases lake_at_rest`")]
