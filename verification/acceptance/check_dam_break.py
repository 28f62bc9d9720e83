#!/usr/bin/python3
"""Lobovsky (2014) dam-break acceptance check at sensor 1 (issue: schemes).

EISPH against ISPH: impact time within 5 %, peak within 20 %, mean over the
post-impact plateau t sqrt(g/H) in [3, 5] within 10 %. Both schemes against
the experiment's plateau within 25 %.
Usage: check_dam_break.py EISPH_CSV ISPH_CSV EXPERIMENT_SENSOR_1 [--schemes | --experiment]
--schemes checks only EISPH against ISPH, --experiment only both against the
experiment; without either, all five checks.
Impact: the first time p/(rho g H) exceeds 0.2 (half a hydrostatic metre of
the 0.3 m column would be 1).
"""
import sys

import numpy as np

eisph_csv, isph_csv, experiment = sys.argv[1:4]
only_schemes = "--schemes" in sys.argv
only_experiment = "--experiment" in sys.argv


def sensor(path, column):
    d = np.loadtxt(path, delimiter=",", comments="#")
    return d[:, 1], d[:, column]


def metrics(t, p):
    impact = t[np.argmax(p > 0.2)]
    plateau = p[(t >= 3.0) & (t <= 5.0)].mean()
    return {"impact": impact, "peak": p.max(), "plateau": plateau}


# Columns: time[s], t*sqrt(g/H), 4 x Pa, then 4 x p/(rho g H): sensor 1 is column 6.
e = metrics(*sensor(eisph_csv, 6))
i = metrics(*sensor(isph_csv, 6))
data = np.loadtxt(experiment, comments="#")
x = metrics(data[:, 0], data[:, 1])
print(f"{'':8s} {'impact':>8s} {'peak':>8s} {'plateau':>8s}   (t sqrt(g/H), p/(rho g H))")
for name, m in (("EISPH", e), ("ISPH", i), ("exp.", x)):
    print(f"{name:8s} {m['impact']:8.3f} {m['peak']:8.3f} {m['plateau']:8.3f}")
checks = [
    ("EISPH vs ISPH impact time", abs(e["impact"] - i["impact"]) / i["impact"], 0.05),
    ("EISPH vs ISPH peak", abs(e["peak"] - i["peak"]) / i["peak"], 0.20),
    ("EISPH vs ISPH plateau", abs(e["plateau"] - i["plateau"]) / i["plateau"], 0.10),
    ("EISPH vs experiment plateau", abs(e["plateau"] - x["plateau"]) / x["plateau"], 0.25),
    ("ISPH vs experiment plateau", abs(i["plateau"] - x["plateau"]) / x["plateau"], 0.25),
]
if only_schemes:
    checks = checks[:3]
if only_experiment:
    checks = checks[3:]
failed = False
for name, value, bound in checks:
    ok = value < bound
    failed |= not ok
    print(f"  {name}: {100 * value:.1f} % (bound {100 * bound:.0f} %) {'ok' if ok else 'FAIL'}")
if failed:
    sys.exit(1)
print("PASS")
