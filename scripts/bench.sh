#!/usr/bin/env bash
# Runs every benchmark in bench/ and prints each against its same-run baseline.
#   bash scripts/bench.sh            # all
#   bash scripts/bench.sh synthesis  # only bench/synthesis_bench
#   bash scripts/bench.sh startup    # only bench/startup_bench.sh (CLI start-up and batch forms)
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
# Benchmarks that time whole processes are scripts (bench/<name>_bench.sh BUILD_DIR).
for script in "$here"/bench/*_bench.sh; do
  name=$(basename "$script" _bench.sh)
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  echo "== $name"
  bash "$script" "$here/build"
done
