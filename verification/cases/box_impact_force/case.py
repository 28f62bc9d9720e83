"""The force of a dam-break bore on a box: SPHERIC test 2 (Kleefsman et al.
2005, MARIN; inputs/dam_break_3d.xml), the Tank's obstacle measured as a
building (building_forces.csv, probes/BuildingForces.hpp).

Reference: the laboratory's pressures on the box face that looks at the
water (verification/data/spheric_tc2: P1-P4 at z = 0.021, 0.061, 0.101,
0.141 m on the face 0.161 m high and W = 0.403 m wide), integrated to a
force F_lab(t) = W * integral of p dz: the trapezoidal rule between the
sensors, P1 held from the floor to z = 0.021 and P4 from 0.141 to the top.
Assumptions: the pressure is uniform across the face's width (the sensors
stand on its centre line; the flow turning round the box's edges lowers the
pressure there, so F_lab is an upper estimate), and the box's other faces
take no x-force while the window lasts (its back face is dry until the
water that wraps round the sides fills in behind it; the side faces are
normal to y). Nobody's run.

Metrics, over the impact window t = 0.35-0.60 s (the bore reaches the box at
0.40 s; F_lab peaks at 470 N at 0.455 s), the signals averaged over 5 ms:
  impulse_error  |integral of -Fx dt / integral of F_lab dt - 1|
  peak_error     |max -Fx / max F_lab - 1|
  sensor_force_ratio  integral of -Fx over the integral of the same rule
      applied to the run's own sensors P1-P4 (reported): how far the
      force's spread across the face and the other faces move a force from
      centre-line pressures, in the run itself.

Bounds: 15 % on the impulse (the width assumption of the reference; the
run's sensor_force_ratio measures it), 25 % on the peak (an impact peak
rests on a few particles at these spacings; the SPHERIC case reports P1's
peak without a bound).

Runs (full suite only), to t = 0.7 s: EISPH at dx = 0.55/12 and 0.55/20,
ISPH at 0.55/12.

Measured (2 ranks, 2026-12-17, sharing the machine with another run): the
impulse 57 % short (EISPH 0.55/12), 59 % (ISPH 0.55/12) and 39 % (EISPH
0.55/20), order 0.75 in dx; the peak 11, 7 and 9 % low. The runs' own
sensors integrated give 1.49, 1.54 and 1.15 times their force on the box:
at these spacings the centre-line pressure overstates the face's mean, so
part of the gap is the reference's width assumption; the rest is the
pressure, which arrives 25-30 ms late and stays at 60-70 % of the
laboratory's after the impact (verification/findings.md).
"""
import os
from pathlib import Path

import numpy as np

from suite import Run
from suite.readers import series

TITLE = "A bore's force on a box: SPHERIC test 2 against the laboratory's integrated face pressures (3D)"
DECK = "../../../inputs/dam_break_3d.xml"
REFERENCE = ("laboratory, Kleefsman et al. (2005) / SPHERIC test case 2: pressures P1-P4 on the box's front face, "
             "integrated over the face (uniform across its width).")
DATA = Path(__file__).resolve().parents[2] / "data" / "spheric_tc2" / "test_case_2_exp_data.dat"
HEIGHTS = np.array([0.021, 0.061, 0.101, 0.141])
FACE_HEIGHT, FACE_WIDTH = 0.161, 0.7015 - 0.2985
WINDOW = (0.35, 0.60)
AVERAGE = 0.005  # s


def runs():
    # ISPH at 0.55/20 would take some 500 s more; EISPH is run at both spacings.
    return [Run(scheme=s, spacing=dx, set={"Time/End Time": "0.7", "Output/Snapshot Interval": "0"})
            for s, dx in (("EISPH", 0.55 / 12), ("ISPH", 0.55 / 12), ("EISPH", 0.55 / 20))]


def face_force(p):
    """W * integral of p dz over the face from the four sensors' pressures p[:, 0:4] (Pa), in N."""
    inner = ((p[:, :-1] + p[:, 1:]) / 2 * np.diff(HEIGHTS)).sum(axis=1)
    return FACE_WIDTH * (p[:, 0] * HEIGHTS[0] + inner + p[:, 3] * (FACE_HEIGHT - HEIGHTS[3]))


def averaged(t, f):
    """f averaged over AVERAGE around each sample (a running mean over the samples it spans)."""
    dt = np.median(np.diff(t))
    n = max(1, int(round(AVERAGE / dt)))
    return np.convolve(f, np.ones(n) / n, mode="same")


def laboratory():
    d = np.loadtxt(DATA, skiprows=1)
    return d[:, 0], face_force(d[:, 1:5])


def model(out_dir):
    names, f = series(out_dir, "building_forces")
    t, force = f[:, 0], -f[:, names.index("obstacle Fx[N]")]
    pnames, p = series(out_dir, "pressure_sensors")
    sensors = face_force(np.column_stack([p[:, pnames.index(f"P{k}[Pa]")] for k in range(1, 5)]))
    return t, force, p[:, 0], sensors


def window_stats(t, f):
    inside = (t >= WINDOW[0]) & (t <= WINDOW[1])
    fa = averaged(t, f)
    return np.trapz(f[inside], t[inside]), fa[inside].max()


def metrics(run, out_dir):
    tl, fl = laboratory()
    t, force, tp, sensors = model(out_dir)
    if t[-1] < WINDOW[1]:
        raise ValueError(f"the run ends at t = {t[-1]:g} s, before the window's end {WINDOW[1]:g} s")
    impulse_lab, peak_lab = window_stats(tl, fl)
    impulse, peak = window_stats(t, force)
    impulse_sensors, _ = window_stats(tp, sensors)
    return {
        "impulse_error": abs(impulse / impulse_lab - 1.0),
        "peak_error": abs(peak / peak_lab - 1.0),
        "sensor_force_ratio": impulse / impulse_sensors,
        "impulse": impulse,
        "peak_force": peak,
    }


PRIMARY = "impulse_error"
BOUNDS = {"impulse_error": 0.15, "peak_error": 0.25}


def figures(rows, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed"]
    if not done:
        return []
    tl, fl = laboratory()
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(tl, averaged(tl, fl), "k", lw=1.4, label="laboratory: W x integral of P1-P4 over the face")
    for r in done:
        t, force, tp, sensors = model(r["out_dir"])
        line, = ax.plot(t, averaged(t, force), lw=1.0, label=f"{r['scheme']} dx {r['spacing']:.4g}: force on the box")
        ax.plot(tp, averaged(tp, sensors), "--", color=line.get_color(), lw=0.8,
                label=f"{r['scheme']} dx {r['spacing']:.4g}: its sensors integrated")
    ax.axvspan(*WINDOW, color="0.93")
    ax.set_xlim(0.3, 0.7)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("-Fx on the box (N), 5 ms means")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "box_impact_force.png"), dpi=120)
    plt.close(fig)
    return [("box_impact_force.png", "Force on the box against the laboratory's face pressures integrated over the "
             "face; dashed: each run's own sensors integrated the same way. "
             "`run_suite.py --build build --cases box_impact_force`")]
