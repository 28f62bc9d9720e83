#!/usr/bin/env bash
# EISPH gives the same sensor and gauge series, to the bit, at 1, 2 and 3 ranks.
#   eisph_rank_independence.sh NAMI DECK WORKDIR MPIEXEC [MPI FLAGS...]
set -eu
nami=$1 deck=$2 work=$3 mpiexec=$4
shift 4
rm -rf "$work" && mkdir -p "$work"
for np in 1 2 3; do
  "$mpiexec" -np $np "$@" "$nami" "$deck" --set "Time/Maximum Steps=1200" --set "Output/Snapshot Interval=0" \
    --set "Output/Directory=$work/np$np" > "$work/np$np.log"
done
for np in 2 3; do
  for f in pressure_sensors.csv water_levels.csv; do
    cmp "$work/np1/$f" "$work/np$np/$f" || { echo "FAIL: $f differs between 1 and $np ranks"; exit 1; }
  done
done
echo "rows: $(wc -l < "$work/np1/pressure_sensors.csv"); identical at 1, 2 and 3 ranks"
echo PASS
