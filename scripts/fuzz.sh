#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan, build-fuzz/) and runs each on its
# committed seed corpus for a bounded time (README, "Sanitizers and fuzzing").
#   bash scripts/fuzz.sh                  # every target, FUZZ_SECONDS (default 15) each
#   bash scripts/fuzz.sh textgrid 600     # one target, ten minutes
# A finding (crash, leak, undefined behaviour, an input taking over 10 s, or an exception other
# than vl::InputError) stops with exit 1; the input is saved under build-fuzz/findings/<target>/.
# New interesting inputs go to build-fuzz/corpus/<target>/ (not committed; copy a finding into
# fuzz/corpus/<target>/ with its fix so that every later run replays it).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/preset_build.sh"
seconds="${2:-${FUZZ_SECONDS:-15}}"
build="$here/build-fuzz"

configure_preset fuzz
cmake --build "$build" -j"$jobs" --target fuzzers

if [ $# -ge 1 ]; then
  targets=("$1")
else
  targets=()
  for d in "$here"/fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
fi

export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/findings/$t"
  echo "fuzz: $t for ${seconds} s" >&2
  # -timeout: an input taking over 10 s is a hang; -rss_limit_mb: 2 GB is an out-of-memory.
  if ! "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -dict="$here/fuzz/values.dict" -print_final_stats=1 -artifact_prefix="$build/findings/$t/" \
      "$build/corpus/$t" "$here/fuzz/corpus/$t" >"$build/findings/$t/log.txt" 2>&1; then
    failed+=("$t")
    tail -n 60 "$build/findings/$t/log.txt" >&2
  else
    grep -E '^stat::(number_of_executed_units|new_units_added)' "$build/findings/$t/log.txt" | tr '\n' ' ' >&2
    echo >&2
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in: ${failed[*]} (inputs in $build/findings/)" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, no findings" >&2
