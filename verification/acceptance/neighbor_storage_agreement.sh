#!/usr/bin/env bash
# EISPH on a 3D deck gives the same sensor and gauge series, to the bit, with
# the compact neighbour storage at 1, 2, 3 and 8 ranks and with the index
# storage at 2 ranks: STEPS steps of the deck (the compact rows must visit the
# same neighbours in the same order as the index rows, on any decomposition).
#   neighbor_storage_agreement.sh NAMI DECK WORKDIR STEPS MPIEXEC [MPI FLAGS...] [-- NAMI OPTIONS...]
set -eu
nami=$1 deck=$2 work=$3 steps=$4 mpiexec=$5
shift 5
. "$(dirname "$0")/mpi_arguments.sh"
split_mpi_arguments "$@"
rm -rf "$work" && mkdir -p "$work"
run() {  # name ranks storage
  "$mpiexec" -np "$2" "${mpi_flags[@]}" "$nami" "$deck" --set "Scheme/Name=EISPH" --set "Neighbors/Storage=$3" \
    --set "Time/Maximum Steps=$steps" --set "Output/Snapshot Interval=0" --set "Output/Directory=$work/$1" \
    "${options[@]}" > "$work/$1.log"
}
run compact_np1 1 Compact
run compact_np2 2 Compact
run compact_np3 3 Compact
run compact_np8 8 Compact
run indices_np2 2 Indices
series=()
for f in pressure_sensors.csv water_levels.csv tsunami_gauges.csv runup.csv; do
  [ -f "$work/compact_np1/$f" ] && series+=("$f")
done
[ ${#series[@]} -gt 0 ] || { echo "FAIL: the deck writes no probe series to compare"; exit 1; }
for run in compact_np2 compact_np3 compact_np8 indices_np2; do
  for f in "${series[@]}"; do
    cmp "$work/compact_np1/$f" "$work/$run/$f" || { echo "FAIL: $f differs between compact_np1 and $run"; exit 1; }
  done
done
grep -h "peak memory" "$work/compact_np2.log" "$work/indices_np2.log" | sed 's/^/  /'
echo "EISPH: ${series[*]}: $(wc -l < "$work/compact_np1/${series[0]}") rows each; identical for compact storage at 1, 2, 3, 8 ranks and index storage at 2"
echo PASS
