#!/usr/bin/env bash
# An explicit scheme (EISPH, WCSPH) gives the same sensor and gauge series, to
# the bit, at 1, 2 and 3 ranks: 1200 steps of the deck.
#   rank_independence.sh NAMI DECK WORKDIR SCHEME MPIEXEC [MPI FLAGS...] [-- NAMI OPTIONS...]
set -eu
nami=$1 deck=$2 work=$3 scheme=$4 mpiexec=$5
shift 5
. "$(dirname "$0")/mpi_arguments.sh"
split_mpi_arguments "$@"
rm -rf "$work" && mkdir -p "$work"
for np in 1 2 3; do
  "$mpiexec" -np $np "${mpi_flags[@]}" "$nami" "$deck" --set "Scheme/Name=$scheme" \
    --set "Time/Maximum Steps=1200" --set "Output/Snapshot Interval=0" --set "Output/Directory=$work/np$np" \
    "${options[@]}" > "$work/np$np.log"
done
# The probe series the deck has (at least one).
series=()
for f in pressure_sensors.csv water_levels.csv tsunami_gauges.csv runup.csv; do
  [ -f "$work/np1/$f" ] && series+=("$f")
done
[ ${#series[@]} -gt 0 ] || { echo "FAIL: the deck writes no probe series to compare"; exit 1; }
for np in 2 3; do
  for f in "${series[@]}"; do
    cmp "$work/np1/$f" "$work/np$np/$f" || { echo "FAIL: $scheme: $f differs between 1 and $np ranks"; exit 1; }
  done
done
echo "$scheme: ${series[*]}: $(wc -l < "$work/np1/${series[0]}") rows each; identical at 1, 2 and 3 ranks"
echo PASS
