#!/usr/bin/env bash
# expect_input_error.sh NAMI DECK OUTDIR PATTERN...
# Runs `nami DECK $NAMI_ARGS` in OUTDIR, under $NAMI_LAUNCH when set (e.g.
# "mpiexec -np 2 --oversubscribe"; NAMI_ARGS e.g. "--dry-run"), and passes when within 60 s it exits with status 2 (input
# error), prints the message once and every PATTERN (extended regex), and
# wrote nothing in OUTDIR.
set -u
nami=$1 deck=$2 outdir=$3
shift 3
rm -rf "$outdir" && mkdir -p "$outdir" && cd "$outdir" || exit 1
# shellcheck disable=SC2086  # NAMI_LAUNCH and NAMI_ARGS are command lines, split on purpose
output=$(timeout -k 5 60 ${NAMI_LAUNCH:-} "$nami" "$deck" ${NAMI_ARGS:-} 2>&1)
status=$?
echo "$output"
[ "$status" -ne 124 ] && [ "$status" -ne 137 ] || { echo "FAIL: still running after 60 s (a hang)"; exit 1; }
[ "$status" -eq 2 ] || { echo "FAIL: exit status $status, expected 2"; exit 1; }
count=$(grep -c '^nami: ' <<<"$output")
[ "$count" -eq 1 ] || { echo "FAIL: the message is printed $count times, expected once"; exit 1; }
for pattern in "$@"; do
  grep -Eq -- "$pattern" <<<"$output" || { echo "FAIL: message lacks /$pattern/"; exit 1; }
done
[ -z "$(ls -A .)" ] || { echo "FAIL: files written despite the input error: $(ls -A .)"; exit 1; }
echo "PASS"
