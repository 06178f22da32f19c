#!/usr/bin/env bash
# Runs every benchmark in bench/ and prints each against its same-run baseline.
#   bash scripts/bench.sh            # all
#   bash scripts/bench.sh synthesis  # only bench/synthesis_bench
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ -x "$here/build/app/visemelab" ] || bash "$here/scripts/setup.sh"
cmake --build "$here/build" -j"$(nproc)" >/dev/null
for exe in "$here"/build/bench/*_bench; do
  name=$(basename "$exe" _bench)
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  echo "== $name"
  "$exe" --benchmark_counters_tabular=true
done
