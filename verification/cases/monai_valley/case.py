"""NTHMP benchmark 7: the 1:400 laboratory model of the Monai valley
(inputs/tsunami/monai_valley_3d.xml, 3D). The incident wave of the
benchmark (a leading depression, then a 16 mm crest) enters at x = 0
through the inflow boundary, crosses 4.5 m of shoaling bathymetry and runs
up the valley behind the small island; the walls at y = 0, y = 3.402 m and
x = 5.488 m reflect.

Reference: the laboratory (Matsuyama & Tanaka 2001), nobody's run:
  - the measured surface at gauges 5, 7 and 9 (x = 4.521 m; y = 1.196,
    1.696, 2.196 m), output_ch5-7-9.csv;
  - the highest run-up measured in six repetitions at three points,
    OBS_RUNUP.txt: 0.08-0.10 m at (5.1575, 1.88) in the gully,
    0.0525-0.0675 m at (5.03, 2.2062), 0.0525-0.0575 m at (4.9975, 2.32).

Metrics:
  gauge5_error, gauge7_error, gauge9_error
      mean |eta - eta_lab| / (max eta_lab - min eta_lab) over t = 8-22.5 s,
      the model's eta interpolated to the laboratory's times. A gauge dry in
      the model reads the bed's elevation there (the stage convention of the
      shallow-water codes: at this spacing the 3-12 mm of still water at the
      gauges is less than a particle, so they start dry).
  gauge_error   the largest of the three.
  crest_delay5/7/9   arrival of the first crest, model minus laboratory (s):
      the first local maximum (over +-0.25 s) after the series first passes
      half its largest value in the window.
  crest_height5/7/9  that crest's height over the laboratory's, minus 1.
  runup_gully   the highest run-up along the gully transect (y = 1.85 m,
      x = 4.6-5.45 m; probes/RunUp.hpp) over the run, in m above still water.
  runup_gully_error  |runup_gully / mean of the six measurements at
      (5.1575, 1.88) - 1|; the measurements spread over +-11 % of their mean.
  site1-3_stage  the highest stage in the map cell over each measured point
      (max depth plus the cell's mean bed): the envelope at the point, as the
      shallow-water codes check it.

Bounds: 10 % on each gauge's error, the shallow-water community's pass mark
(GeoscienceAustralia/ptha's BP07 test uses it), and 20 % on the gully's
run-up (about twice the spread of the repetitions).

Runs (full suite only): EISPH at dx = 0.025 m, Cell Size 0.05 m (176,808
particles, 66,338 fluid), what this 2-core machine runs within a session
(about 46 minutes alone, from the rate of its first 200 steps). That puts
0.65 particles across the 16 mm incident crest and less than one across the
still water at the gauges; the benchmark's own resolutions (5, 4 and 3 mm)
are cluster runs (doc/performance.md gives their cost). ISPH at this
spacing would take about four times as long (bore_on_a_wall measures 3.6
times) and is left out here.
"""
import math
import os

import numpy as np

from suite import Run
from suite.readers import series

TITLE = "Monai valley, NTHMP benchmark 7: gauges and run-up against the laboratory (3D)"
DECK = "../../../inputs/tsunami/monai_valley_3d.xml"
REFERENCE = ("laboratory, Matsuyama & Tanaka (2001): surface at gauges 5, 7, 9 (output_ch5-7-9.csv) and the "
             "highest run-up of six repetitions at three points (OBS_RUNUP.txt).")
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "nthmp_bp07")
WINDOW = (8.0, 22.5)
GAUGES = {"ch5": (4.521, 1.196), "ch7": (4.521, 1.696), "ch9": (4.521, 2.196)}
CREST_HALF_WIDTH = 0.25  # s: a crest is the largest value within this of itself


def runs():
    return [Run(scheme="EISPH", spacing=0.025, set={"Output/Inundation Maps/Cell Size": "0.05"})]


def laboratory_gauges():
    """t (s) and {gauge: eta (m)} of output_ch5-7-9.csv (centimetres in the file)."""
    d = np.loadtxt(os.path.join(DATA, "output_ch5-7-9.csv"), delimiter=",", skiprows=1)
    return d[:, 0], {name: d[:, 1 + k] / 100.0 for k, name in enumerate(GAUGES)}


def laboratory_runup():
    """[(x, y, [six run-ups])] of OBS_RUNUP.txt: the rows of five or more numbers."""
    points = []
    with open(os.path.join(DATA, "OBS_RUNUP.txt")) as f:
        for line in f:
            words = line.split()
            try:
                values = [float(w) for w in words]
            except ValueError:
                continue
            if len(values) == 8:
                points.append((values[0], values[1], values[2:]))
    if len(points) != 3:
        raise ValueError(f"OBS_RUNUP.txt: expected 3 rows of 8 numbers, found {len(points)}")
    return points


def bathymetry():
    """x (nx), y (ny) and the bed elevation z[ny, nx] (m, up) of the benchmark's grid."""
    d = np.loadtxt(os.path.join(DATA, "Benchmark_2_Bathymetry.txt"), skiprows=1)
    x, y = np.unique(d[:, 0]), np.unique(d[:, 1])
    z = np.full((y.size, x.size), np.nan)
    z[np.searchsorted(y, d[:, 1]), np.searchsorted(x, d[:, 0])] = -d[:, 2]
    return x, y, z


def bed_at(x, y, z, px, py):
    """Bilinear bed elevation at points (arrays)."""
    px, py = np.asarray(px, float), np.asarray(py, float)
    i = np.clip(np.searchsorted(x, px) - 1, 0, x.size - 2)
    j = np.clip(np.searchsorted(y, py) - 1, 0, y.size - 2)
    fx = (px - x[i]) / (x[i + 1] - x[i])
    fy = (py - y[j]) / (y[j + 1] - y[j])
    return ((1 - fx) * (1 - fy) * z[j, i] + fx * (1 - fy) * z[j, i + 1] + (1 - fx) * fy * z[j + 1, i]
            + fx * fy * z[j + 1, i + 1])


def model_gauges(out_dir, beds):
    """t and {gauge: eta}, a dry sample (NaN eta) reading the bed's elevation."""
    names, g = series(out_dir, "tsunami_gauges")
    out = {}
    for name in GAUGES:
        eta = g[:, names.index(f"{name} eta[m]")].copy()
        eta[~np.isfinite(eta)] = beds[name]
        out[name] = eta
    return g[:, 0], out


def first_crest(t, eta):
    """(time, height) of the first local maximum after eta first passes half its largest value."""
    k0 = int(np.nonzero(eta > 0.5 * eta.max())[0][0])
    dt = t[1] - t[0]
    h = max(1, int(round(CREST_HALF_WIDTH / dt)))
    for k in range(k0, eta.size):
        if eta[k] == eta[max(0, k - h):k + h + 1].max():
            return t[k], eta[k]
    return math.nan, math.nan


def maps(out_dir):
    """max_depth [ny, nx] and the cell centres' x (nx), y (ny) of inundation.h5."""
    import h5py
    with h5py.File(os.path.join(out_dir, "inundation.h5"), "r") as f:
        depth = f["max_depth"][...]
        cell, x0, y0 = (float(f.attrs[k]) for k in ("cell", "x0", "y0"))
    return depth, x0 + cell * (np.arange(depth.shape[1]) + 0.5), y0 + cell * (np.arange(depth.shape[0]) + 0.5), cell


def cell_stage(depth, cx, cy, cell, bed, px, py):
    """Max depth plus the mean bed (4 x 4 samples) of the map cell holding (px, py); NaN where it stayed dry."""
    i, j = int((px - (cx[0] - cell / 2)) // cell), int((py - (cy[0] - cell / 2)) // cell)
    h = depth[j, i]
    if not (h > 0):
        return math.nan
    s = (np.arange(4) + 0.5) / 4 - 0.5
    sx, sy = np.meshgrid(cx[i] + s * cell, cy[j] + s * cell)
    return float(h + bed_at(*bed, sx.ravel(), sy.ravel()).mean())


def metrics(run, out_dir):
    bed = bathymetry()
    beds = {n: float(bed_at(*bed, p[0], p[1])) for n, p in GAUGES.items()}
    t_lab, lab = laboratory_gauges()
    t, model = model_gauges(out_dir, beds)
    inside = (t_lab >= WINDOW[0]) & (t_lab <= WINDOW[1])
    if t[-1] < WINDOW[1]:
        raise ValueError(f"the run ends at t = {t[-1]:g} s, before the window's end {WINDOW[1]:g} s")
    out = {}
    for name in GAUGES:
        k = name[2:]
        obs = lab[name][inside]
        sim = np.interp(t_lab[inside], t, model[name])
        out[f"gauge{k}_error"] = float(np.mean(np.abs(sim - obs)) / (obs.max() - obs.min()))
        tc_lab, hc_lab = first_crest(t_lab[inside], obs)
        in_model = (t >= WINDOW[0]) & (t <= WINDOW[1])
        tc, hc = first_crest(t[in_model], model[name][in_model])
        out[f"crest_delay{k}"] = tc - tc_lab
        out[f"crest_height{k}"] = hc / hc_lab - 1.0
    out["gauge_error"] = max(out[f"gauge{n[2:]}_error"] for n in GAUGES)
    names, r = series(out_dir, "runup")
    runup = r[:, names.index("gully run-up[m]")]
    out["runup_gully"] = float(np.nanmax(runup))
    site = laboratory_runup()
    out["runup_gully_error"] = abs(out["runup_gully"] / np.mean(site[0][2]) - 1.0)
    depth, cx, cy, cell = maps(out_dir)
    for k, (px, py, _) in enumerate(site, start=1):
        out[f"site{k}_stage"] = cell_stage(depth, cx, cy, cell, bed, px, py)
    return out


PRIMARY = "gauge_error"
BOUNDS = {"gauge5_error": 0.10, "gauge7_error": 0.10, "gauge9_error": 0.10, "runup_gully_error": 0.20}


def figures(rows, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed"]
    if not done:
        return []
    bed = bathymetry()
    beds = {n: float(bed_at(*bed, p[0], p[1])) for n, p in GAUGES.items()}
    t_lab, lab = laboratory_gauges()
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for ax, name in zip(axes, GAUGES):
        ax.plot(t_lab, 100 * lab[name], "k", lw=1.2, label="laboratory")
        for r in done:
            t, model = model_gauges(r["out_dir"], beds)
            ax.plot(t, 100 * model[name], lw=1.0, label=f"{r['scheme']} dx {r['spacing']:g} m")
        ax.axvspan(*WINDOW, color="0.93")
        ax.set_ylabel(f"gauge {name[2:]}: eta (cm)")
        ax.set_xlim(0, 25)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="upper left")
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "monai_valley_gauges.png"), dpi=120)
    plt.close(fig)

    r = done[0]
    depth, cx, cy, cell = maps(r["out_dir"])
    bx, by, bz = bed
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [1.6, 1]})
    wet = np.where(depth > 0, depth, np.nan)
    extent = (cx[0] - cell / 2, cx[-1] + cell / 2, cy[0] - cell / 2, cy[-1] + cell / 2)
    for ax, xlim, ylim in ((a, (0, 5.488), (0, 3.402)), (b, (4.6, 5.45), (1.4, 2.5))):
        im = ax.imshow(100 * wet, origin="lower", extent=extent, cmap="Blues", vmin=0,
                       vmax=np.nanpercentile(100 * wet, 99))
        ax.contour(bx, by, bz, levels=[0.0], colors="k", linewidths=0.9)
        ax.contour(bx, by, bz, levels=np.arange(0.02, 0.13, 0.02), colors="0.55", linewidths=0.4)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    fig.colorbar(im, ax=a, label="maximum depth (cm)")
    for name, (gx, gy) in GAUGES.items():
        a.plot(gx, gy, "r^", ms=5)
        a.annotate(name[2:], (gx, gy), xytext=(3, 3), textcoords="offset points", color="r", fontsize=8)
    b.plot([4.6, 5.45], [1.85, 1.85], "m--", lw=1, label="gully transect")
    for k, (px, py, values) in enumerate(laboratory_runup(), start=1):
        b.plot(px, py, "ko", ms=5)
        b.annotate(f"lab {min(values) * 100:.1f}-{max(values) * 100:.1f} cm", (px, py), xytext=(4, -10),
                   textcoords="offset points", fontsize=8)
    names, ru = series(r["out_dir"], "runup")
    shore = ru[:, names.index("gully shoreline[m]")]
    if np.isfinite(shore).any():
        k = int(np.nanargmax(ru[:, names.index("gully run-up[m]")]))
        b.plot(shore[k], 1.85, "m*", ms=10, label=f"highest run-up, t = {ru[k, 0]:.1f} s")
    b.legend(fontsize=8, loc="lower left")
    a.set_title(f"{r['scheme']} dx {r['spacing']:g} m: maximum depth; black: the still-water shoreline", fontsize=9)
    b.set_title("the gully", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "monai_valley_runup_map.png"), dpi=120)
    plt.close(fig)
    command = "`run_suite.py --build build --cases monai_valley`"
    return [("monai_valley_gauges.png", "Surface at gauges 5, 7 and 9 against the laboratory; the error window grey. "
             + command),
            ("monai_valley_runup_map.png", "Maximum depth over the basin (gauges red) and in the gully, with the "
             "measured run-up points and their range over six repetitions. " + command)]
