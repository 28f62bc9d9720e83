"""The consumer's scheme against ISPH on the still tank.

usage: compare_with_isph.py SCHEME_RUN ISPH_RUN TOLERANCE

Reads each run's pressure_sensors.csv and summary.json; over the second half
of the run (t >= 0.5 s, the column settled) the mean of each sensor's
p/(rho g H) must agree between the runs within TOLERANCE, and the scheme's
run must have completed under its own name. Prints the figures; exits 1 when
a check fails.
"""
import csv
import json
import sys


def sensor_means(run):
    with open(run + "/pressure_sensors.csv") as f:
        rows = [r for r in csv.reader(f)]
    header = [h.strip() for h in rows[0]]
    header[0] = header[0].lstrip("# ")
    columns = [i for i, h in enumerate(header) if h.endswith("[p/(rho*g*H)]")]
    data = [[float(v) for v in r] for r in rows[1:] if r]
    late = [r for r in data if r[0] >= 0.5]
    if not late:
        return {header[i]: float("nan") for i in columns}
    return {header[i]: sum(r[i] for r in late) / len(late) for i in columns}


def main():
    scheme_run, isph_run, tolerance = sys.argv[1], sys.argv[2], float(sys.argv[3])
    summary = json.load(open(scheme_run + "/summary.json"))
    ok = summary["status"] == "completed" and summary["scheme"] == "Relaxed Jacobi"
    print(f"scheme run: status {summary['status']}, scheme {summary['scheme']}, steps {summary['steps']}")
    mine, isph = sensor_means(scheme_run), sensor_means(isph_run)
    for name in mine:
        difference = abs(mine[name] - isph[name])
        good = difference <= tolerance  # False for NaN (a run that ended early)
        ok = ok and good
        print(f"{name}: Relaxed Jacobi {mine[name]:.4f}, ISPH {isph[name]:.4f}, |difference| {difference:.4f} "
              f"(tolerance {tolerance}) {'ok' if good else 'FAIL'}")
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
