"""SPHERIC test 2 (Kleefsman et al. 2005, MARIN): a 3D dam break hitting a box
(inputs/dam_break_3d.xml; sensors on the box's centre line, y = 0.5, as in
AQUAgpusph), to t = 2 s. Against the experiment
(verification/data/spheric_tc2): for P1 and P3 the impact time (first
p > 0.2 rho g H, H = 0.55 m) and the peak as a ratio to the experiment's;
the RMS difference of P1-P8 over t in [0.3, 2] s relative to rho g H (the
experiment smoothed over 1 ms); the RMS difference of the gauges H1-H4 over
[0, 2] s relative to H. The data file's H1 and H3 columns are swapped (the
first gauge to rise must be H3, the one nearest the reservoir); the case
checks the arrival order and swaps them.

Bounds (quick run: EISPH at dx = 0.55/12 to 1 s): P1 impact time within 10 %
(measured 4.9 % before the wall contact, 8.3 % with it: the onset is a
precursor of a few particles, the main rise comes at 0.425-0.433 s either
way), the RMS of gauges H2-H4 <= 0.06 H (measured 0.030 H; 0.086 H before
the gauges ignored splash above the water column), and the fluid the run
removed (summary.json's fluid lost fraction) at most 0.5 % of the fluid:
0 by 1 s and 0.17 % by 2 s with the wall contact and the tank on one
lattice, 0.9 % by 1 s and 12 % by 2 s before (verification/findings.md). At this
resolution the impact is resolved by a few particles only; peaks are
reported, not bounded. H1, between the box and the end wall, is reported on
its own: the splash over the box lands there as sheets before the bore
arrives, and the gauge, which reads the top of the lowest wet stretch of its
line (WaterLevelGauges.hpp), counts a sheet over the dry floor as water from
the floor up. At dx = 0.55/12 and t = 0.9-1.0 s it reads 0.57-0.68 m
(EISPH) and up to 0.38 m (ISPH), where the experiment's gauge reads
0-0.15 m, so its RMS (0.29-0.40 H) measures the splash, not the bore.
"""
import os
from pathlib import Path

import numpy as np

from suite import Run
from suite.readers import series, summary

TITLE = "SPHERIC test 2: 3D dam break on a box"
DECK = "../../../inputs/dam_break_3d.xml"
REFERENCE = "experiment, Kleefsman et al. (2005) / SPHERIC test case 2: pressures P1-P8, water heights H1-H4."
DATA = Path(__file__).resolve().parents[2] / "data" / "spheric_tc2" / "test_case_2_exp_data.dat"
H, RHO0, G = 0.55, 1000.0, 9.81


def runs():
    out = [Run(scheme="EISPH", spacing=0.55 / 12, quick=True, tag="t1",
               set={"Time/End Time": "1.0", "Output/Snapshot Interval": "0"})]
    # Both schemes at two resolutions; ISPH at 0.55/20 is the longest run of the suite (about 40 minutes
    # on 2 cores, 7.7 times the particle-steps of 0.55/12).
    # WCSPH with the deck's settings (no SPS model in the deck) at dx = 0.55/12 only: it took 239 s there,
    # 5 times EISPH's; at 0.55/20 it would take about 20 minutes.
    for spacing in (0.55 / 12, 0.55 / 20):
        for scheme in ("EISPH", "ISPH", "WCSPH") if spacing == 0.55 / 12 else ("EISPH", "ISPH"):
            out.append(Run(scheme=scheme, spacing=spacing, set={"Output/Snapshot Interval": "0"}))
    return out


def experiment():
    d = np.loadtxt(DATA, skiprows=1)
    t, p, h = d[:, 0], d[:, 1:9], d[:, 9:13].copy()
    first = [t[np.argmax(h[:, k] > 0.02)] for k in range(3)]
    if first[0] < first[2]:  # H1 rises before H3: the columns are swapped
        h[:, [0, 2]] = h[:, [2, 0]]
    return t, p, h


def smooth(t, p, width=0.001):
    n = max(1, int(round(width / np.median(np.diff(t)))))
    return np.convolve(p, np.ones(n) / n, mode="same")


def impact(t, p):
    above = np.nonzero(p > 0.2 * RHO0 * G * H)[0]
    return t[above[0]] if len(above) else np.nan


def rms(t_run, v_run, t_ref, v_ref, lo, hi):
    m = (t_run >= lo) & (t_run <= hi) & (t_run <= t_ref.max())
    return float(np.sqrt(np.mean((v_run[m] - np.interp(t_run[m], t_ref, v_ref)) ** 2)))


def load(out_dir):
    names, ps = series(out_dir, "pressure_sensors")
    p = ps[:, [names.index(f"P{k}[Pa]") for k in range(1, 9)]]
    names, gs = series(out_dir, "water_levels")
    h = gs[:, [names.index(f"H{k}[m]") for k in range(1, 5)]]
    return ps[:, 0], p, gs[:, 0], h


def metrics(run, out_dir):
    t, p, tg, h = load(out_dir)
    te, pe, he = experiment()
    end = t.max()
    m = {}
    for k in (0, 2):
        m[f"P{k + 1}_impact_error"] = abs(impact(t, p[:, k]) - impact(te, pe[:, k])) / impact(te, pe[:, k])
        m[f"P{k + 1}_peak_ratio"] = p[:, k].max() / pe[te <= end, k].max()
    m["pressure_rms"] = float(np.mean([rms(t, p[:, k], te, smooth(te, pe[:, k]), 0.3, end) for k in range(8)])) / (
        RHO0 * G * H)
    g = [rms(tg, h[:, k], te, he[:, k], 0.0, end) / H for k in range(4)]
    m["gauge_rms"] = float(np.mean(g))
    m["gauge_rms_H1"] = g[0]
    m["gauge_rms_H2_H4"] = float(np.mean(g[1:]))
    m["fluid_lost_fraction"] = float(summary(out_dir)["fluid lost fraction"])
    return m


PRIMARY = "pressure_rms"
BOUNDS = {"P1_impact_error": 0.10, "gauge_rms_H2_H4": 0.06, "fluid_lost_fraction": 0.005}


COLOURS = {"EISPH": "tab:blue", "ISPH": "tab:red", "WCSPH": "tab:green"}


def figures(rows, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed" and not r.get("tag")]
    picks = []
    for label in ("EISPH", "ISPH", "WCSPH"):
        mine = [r for r in done if r["scheme"] == label]
        if mine:
            picks.append(max(mine, key=lambda r: 1.0 / r["spacing"]))
    if not picks:
        return []
    te, pe, he = experiment()
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5))
    panels = [("P1", 0, "p"), ("P3", 2, "p"), ("H1", 0, "h"), ("H2", 1, "h"), ("H3", 2, "h"), ("H4", 3, "h")]
    for ax, (name, k, what) in zip(axes.flat, panels):
        ax.plot(te, pe[:, k] if what == "p" else he[:, k], color="0.55", lw=0.6, label="experiment")
        for r in picks:
            t, p, tg, h = load(r["out_dir"])
            color = COLOURS[r["scheme"]]
            ax.plot(t if what == "p" else tg, p[:, k] if what == "p" else h[:, k], lw=1.0, color=color,
                    label=f"{r['scheme']} dx {r['spacing']:.4g}")
        ax.set_title(name, fontsize=9)
        ax.set_xlim(0, 2.0)
        ax.set_ylabel("Pa" if what == "p" else "m")
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "spheric_p1_p3_gauges.png"), dpi=110)
    plt.close(fig)
    return [("spheric_p1_p3_gauges.png", "SPHERIC test 2: P1, P3 and gauges H1-H4, EISPH, ISPH and WCSPH at their "
             "finest spacing in the suite, and the experiment. `run_suite.py --build build --cases dam_break_spheric`")]
