#!/usr/bin/env bash
# ISPH gives the same sensor series at 1, 2 and 3 ranks within its solver
# tolerance: the dam break through its first 1100 steps (t = 0.45 s, past the
# impact on the right wall), each solve to a relative residual of TOL = 1e-10,
# the sensor and gauge series compared with a bound of 100 TOL = 1e-8 of
# rho g H (pressure) and of H (levels). A rank count changes the order of the
# Krylov sums and the preconditioner's set-up, so the bits differ; the
# solution may differ only as far as the solve leaves it. Measured (2D deck,
# largest difference against 1 rank, pressure / levels): TOL 1e-8: 1.1e-7 /
# 8.7e-10; TOL 1e-10: 1.3e-9 / 1.5e-10; TOL 1e-12: 3.9e-10 / 1.0e-10. The
# pressure difference is 11-13 TOL down to the round-off floor below 1e-9, so
# 100 TOL leaves a factor 7 and fails a run solved only to 1e-8; a
# distributed error (a stale ghost, a wrong row) is orders of magnitude larger.
#   isph_rank_agreement.sh NAMI DECK WORKDIR MPIEXEC [MPI FLAGS...]
set -eu
nami=$1 deck=$2 work=$3 mpiexec=$4
shift 4
tol=1e-10
rm -rf "$work" && mkdir -p "$work"
for np in 1 2 3; do
  "$mpiexec" -np $np "$@" "$nami" "$deck" --set Scheme/Name=ISPH --set "Time/Maximum Steps=1100" \
    --set "Scheme/Linear Solver/Convergence Tolerance=$tol" --set "Output/Snapshot Interval=0" \
    --set "Output/Directory=$work/np$np" > "$work/np$np.log"
done
/usr/bin/python3 - "$work" "$tol" <<'PY'
import sys
import numpy as np
work, tol = sys.argv[1], float(sys.argv[2])
worst = {}
for name, first in (("pressure_sensors", 6), ("water_levels", 6)):
    ref = np.loadtxt(f"{work}/np1/{name}.csv", delimiter=",", comments="#")
    for np_ in (2, 3):
        d = np.loadtxt(f"{work}/np{np_}/{name}.csv", delimiter=",", comments="#")
        assert d.shape == ref.shape, f"{name}: {d.shape} rows at {np_} ranks, {ref.shape} at 1"
        worst[(name, np_)] = float(np.abs(d[:, first:] - ref[:, first:]).max())
bound = 100 * tol
for (name, np_), w in worst.items():
    print(f"{name}: largest difference 1 vs {np_} ranks {w:.3g} (non-dimensional; bound {bound:g})")
if max(worst.values()) > bound:
    print("FAIL")
    sys.exit(1)
print("PASS")
PY
