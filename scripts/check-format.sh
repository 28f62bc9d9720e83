#!/usr/bin/env bash
# Fails when a C++ file of Nami's own code differs from what clang-format
# (.clang-format at the root) makes of it; lists the files that drift.
#   scripts/check-format.sh          check
#   scripts/check-format.sh --fix    reformat in place
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
format=${CLANG_FORMAT:-clang-format}
command -v "$format" >/dev/null || { echo "check-format: '$format' not found (Debian package clang-format)" >&2; exit 2; }
mapfile -t files < <(find packages drivers unit_tests verification \( -name '*.cpp' -o -name '*.hpp' \) | sort)
if [ "${1:-}" = --fix ]; then
  "$format" -i "${files[@]}"
  exit 0
fi
drift=()
for f in "${files[@]}"; do
  "$format" --dry-run -Werror "$f" >/dev/null 2>&1 || drift+=("$f")
done
if [ ${#drift[@]} -gt 0 ]; then
  echo "check-format: ${#drift[@]} of ${#files[@]} files differ from clang-format ($("$format" --version)):" >&2
  printf '  %s\n' "${drift[@]}" >&2
  echo "run scripts/check-format.sh --fix" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format"
