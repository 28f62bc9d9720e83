#!/usr/bin/python3
"""Runs the verification suite: every case folder, every run, then the report.

    /usr/bin/python3 verification/run_suite.py --build build [--quick] [--cases a,b] [--reuse]

--quick runs the subset CI runs and checks each case's bounds (exit 1 when a
metric passes its bound or a run fails); the full suite also writes
doc/verification/README.md, its figures and results/<case>.csv. See
verification/README.md.
"""
import argparse
import shutil
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from suite.harness import ROOT, check_bounds, discover, execute, known_defects, read_csv, write_csv  # noqa: E402
from suite.report import write_report  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(ROOT / "build"), help="build folder holding drivers/nami")
    ap.add_argument("--quick", action="store_true", help="only the quick runs, with bounds checked (CI)")
    ap.add_argument("--cases", default="", help="comma-separated case folders (default: all)")
    ap.add_argument("--out", default=None, help="folder for the runs (default BUILD/verification-results)")
    ap.add_argument("--reuse", action="store_true", help="keep runs whose summary.json exists for the same command")
    ap.add_argument("--report", default=None,
                    help="folder for the report (default doc/verification for the full suite, OUT/report for --quick)")
    ap.add_argument("--no-report", action="store_true")
    ap.add_argument("--report-only", action="store_true",
                    help="run nothing: write the report from the CSVs already in OUT")
    ap.add_argument("--timeout", type=float, default=3600.0, help="seconds a single run may take")
    args = ap.parse_args()

    nami = Path(args.build).resolve() / "drivers" / "nami"
    if not nami.is_file():
        sys.exit(f"no driver at {nami}: build first (bash scripts/setup.sh) or pass --build")
    mpiexec = shutil.which("mpiexec") or shutil.which("mpirun")
    if not mpiexec:
        sys.exit("mpiexec not found: install Open MPI (bash scripts/setup.sh)")
    out = Path(args.out or Path(args.build) / ("verification-quick" if args.quick else "verification-results"))
    cases = discover([c for c in args.cases.split(",") if c])

    rows_by_case, failures, defects = {}, [], []
    start = time.time()
    for case in cases if not args.report_only else []:
        runs = [r for r in case.runs() if r.quick or not args.quick]
        rows = []
        for run in runs:
            row = execute(case, run, nami, mpiexec, out.resolve(), args.reuse, args.timeout)
            rows.append(row)
            shown = ", ".join(f"{k} {v:.4g}" for k, v in row["metrics"].items())
            wall = row.get("wall_seconds")
            print(f"{case.NAME}/{row['run_id']}: {row['status']}"
                  f"{f', {wall:.1f} s' if wall else ''}{': ' + shown if shown else ''}"
                  f"{' [' + row['metric_error'] + ']' if 'metric_error' in row else ''}", flush=True)
            if row["status"] == "failed":
                print(f"  {row['message']}\n  command: {row['command']}", flush=True)
            if args.quick:
                for f in check_bounds(case, row):
                    print("  FAIL " + f, flush=True)
                    failures.append(f)
                for d in known_defects(case, row):
                    print("  KNOWN DEFECT " + d, flush=True)
                    defects.append(d)
        rows_by_case[case.NAME] = rows
        write_csv(out / f"{case.NAME}.csv", rows)
    print(f"{sum(len(v) for v in rows_by_case.values())} runs in {time.time() - start:.0f} s; results in {out}/")

    if not args.no_report:
        # Every case in the report: those run now, and the others from their CSV of an earlier invocation.
        every = discover(None)
        for case in every:
            if case.NAME not in rows_by_case and (out / f"{case.NAME}.csv").is_file():
                rows_by_case[case.NAME] = read_csv(out / f"{case.NAME}.csv")
        shown = [c for c in every if c.NAME in rows_by_case]
        report = Path(args.report) if args.report else (out / "report" if args.quick else ROOT / "doc" / "verification")
        write_report(shown, rows_by_case, report, "/usr/bin/python3 verification/run_suite.py --build build"
                     + (" --quick" if args.quick else ""))
        print(f"report: {report / 'README.md'}")
    if defects:
        print(f"{len(defects)} known defect(s), recorded in verification/findings.md:\n  " + "\n  ".join(defects))
    if failures:
        print(f"{len(failures)} bound(s) failed:\n  " + "\n  ".join(failures))
        sys.exit(1)
    if args.quick:
        print("PASS: every quick run within its case's bounds")


if __name__ == "__main__":
    main()
