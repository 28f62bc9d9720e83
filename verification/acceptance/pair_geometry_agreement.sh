#!/usr/bin/env bash
# A projection scheme gives the same sensor and gauge series, to the bit, with
# the pair geometry stored (formed once a step, operators/PairGeometry.hpp)
# and recomputed by every pass, for each scheme named: STEPS steps of DECK at
# 2 ranks; EISPH's stored run also at 3 ranks, which must agree too (ISPH's
# Krylov sums depend on the rank count, so it is compared at 2 only).
#   pair_geometry_agreement.sh NAMI DECK WORKDIR STEPS "SCHEMES" MPIEXEC [MPI FLAGS...] [-- NAMI OPTIONS...]
set -eu
nami=$1 deck=$2 work=$3 steps=$4 schemes=$5 mpiexec=$6
shift 6
. "$(dirname "$0")/mpi_arguments.sh"
split_mpi_arguments "$@"
rm -rf "$work" && mkdir -p "$work"
run() {  # name ranks scheme geometry
  "$mpiexec" -np "$2" "${mpi_flags[@]}" "$nami" "$deck" --set "Scheme/Name=$3" --set "Neighbors/Pair Geometry=$4" \
    --set "Time/Maximum Steps=$steps" --set "Output/Snapshot Interval=0" --set "Output/Directory=$work/$1" \
    "${options[@]}" > "$work/$1.log"
}
for scheme in $schemes; do
  run "${scheme}_stored_np2" 2 "$scheme" Stored
  run "${scheme}_recomputed_np2" 2 "$scheme" Recomputed
  others=("${scheme}_recomputed_np2")
  if [ "$scheme" = EISPH ]; then
    run "${scheme}_stored_np3" 3 "$scheme" Stored
    others+=("${scheme}_stored_np3")
  fi
  series=()
  for f in pressure_sensors.csv water_levels.csv tsunami_gauges.csv runup.csv building_forces.csv; do
    [ -f "$work/${scheme}_stored_np2/$f" ] && series+=("$f")
  done
  [ ${#series[@]} -gt 0 ] || { echo "FAIL: the deck writes no probe series to compare"; exit 1; }
  for other in "${others[@]}"; do
    for f in "${series[@]}"; do
      cmp "$work/${scheme}_stored_np2/$f" "$work/$other/$f" ||
        { echo "FAIL: $f differs between ${scheme}_stored_np2 and $other"; exit 1; }
    done
  done
  grep -q "scheme (pressure rows, solver, stored pair geometry)" "$work/${scheme}_stored_np2.log" ||
    { echo "FAIL: no memory line in the stored run's summary"; exit 1; }
  echo "$scheme: ${series[*]}: $(wc -l < "$work/${scheme}_stored_np2/${series[0]}") rows each; identical: ${scheme}_stored_np2 and ${others[*]}"
  grep -h "wall time" "$work/${scheme}_stored_np2.log" "$work/${scheme}_recomputed_np2.log" | sed 's/^/  /'
done
echo PASS
