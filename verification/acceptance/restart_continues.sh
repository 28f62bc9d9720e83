#!/usr/bin/env bash
# A run restarted from a checkpoint, on another rank count, continues to the
# same sensor series and inundation maps (where the deck asks for them) as the
# uninterrupted run (EISPH and WCSPH: to the bit).
#   restart_continues.sh NAMI DECK WORKDIR MPIEXEC [MPI FLAGS...] [-- NAMI OPTIONS...]
set -eu
nami=$1 deck=$2 work=$3 mpiexec=$4
shift 4
. "$(dirname "$0")/mpi_arguments.sh"
split_mpi_arguments "$@"
rm -rf "$work" && mkdir -p "$work"
common=(--set "Output/Snapshot Interval=0" --set "Output/Checkpoint Interval=800" "${options[@]}")
# Uninterrupted: 1200 steps on 2 ranks, a checkpoint at step 800.
"$mpiexec" -np 2 "${mpi_flags[@]}" "$nami" "$deck" "${common[@]}" --set "Time/Maximum Steps=1200" \
  --set "Output/Directory=$work/whole" > "$work/whole.log"
# Interrupted: the same output as it stood, restarted at step 800 on 3 ranks for 400 steps.
cp -r "$work/whole" "$work/restarted"
"$mpiexec" -np 3 "${mpi_flags[@]}" "$nami" "$deck" "${common[@]}" --set "Time/Maximum Steps=400" \
  --set "Output/Directory=$work/restarted" --restart "$work/restarted/checkpoint.h5" > "$work/restarted.log"
series=()  # the probe series the deck has (at least one)
for f in pressure_sensors.csv water_levels.csv tsunami_gauges.csv runup.csv; do
  [ -f "$work/whole/$f" ] && series+=("$f")
done
[ ${#series[@]} -gt 0 ] || { echo "FAIL: the deck writes no probe series to compare"; exit 1; }
for f in "${series[@]}"; do
  cmp "$work/whole/$f" "$work/restarted/$f" || { echo "FAIL: $f differs after the restart"; exit 1; }
done
maps=()  # the inundation maps, where the deck asks for them
for f in "$work"/whole/*.asc; do
  [ -f "$f" ] && maps+=("$(basename "$f")")
done
for f in "${maps[@]}"; do
  cmp "$work/whole/$f" "$work/restarted/$f" || { echo "FAIL: the map $f differs after the restart"; exit 1; }
done
[ ${#maps[@]} -eq 0 ] || grep -q "resumed" "$work/restarted.log" ||
  { echo "FAIL: the restarted run did not take the inundation maps back"; exit 1; }
echo "restart at step 800 on 3 ranks reproduces ${series[*]}, $(wc -l < "$work/whole/${series[0]}") rows," \
  "${#maps[@]} inundation maps, to the bit"
echo PASS
