#!/usr/bin/env bash
# expect_input_error.sh NAMI DECK OUTDIR PATTERN...
# Runs `nami DECK` in OUTDIR and passes when it exits with status 2 (input
# error), prints every PATTERN (extended regex) and wrote nothing in OUTDIR.
set -u
nami=$1 deck=$2 outdir=$3
shift 3
rm -rf "$outdir" && mkdir -p "$outdir" && cd "$outdir" || exit 1
output=$("$nami" "$deck" 2>&1)
status=$?
echo "$output"
[ "$status" -eq 2 ] || { echo "FAIL: exit status $status, expected 2"; exit 1; }
for pattern in "$@"; do
  grep -Eq -- "$pattern" <<<"$output" || { echo "FAIL: message lacks /$pattern/"; exit 1; }
done
[ -z "$(ls -A .)" ] || { echo "FAIL: files written despite the input error: $(ls -A .)"; exit 1; }
echo "PASS"
