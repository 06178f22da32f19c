#!/usr/bin/env bash
# observe against stimuli on the same set, in the same run (bench/README.md "Visible-speech
# features"): renders a stimulus set of the test and practice lists from the baseline parameter
# set at 640x480 (the demo's sets), then measures its features twice, with the lip geometry (the
# ID render) and without, and prints each time as a fraction of the render's.
#   bash bench/observe_bench.sh BUILD_DIR [OUT_DIR]     (VL_BENCH_WORDS=12: the first 12 test words only)
set -euo pipefail
build="$(realpath "$1")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${2:-$build/bench/observe_bench}")"
vl="$build/app/visemelab"
rm -rf "$out"
mkdir -p "$out"
words=("--words" "$here/wordlists/test_words.txt" "--words" "$here/wordlists/practice_words.txt")
if [ -n "${VL_BENCH_WORDS:-}" ]; then
  grep -v '^#' "$here/wordlists/test_words.txt" | grep . | head -n "$VL_BENCH_WORDS" > "$out/words.txt"
  words=("--words" "$out/words.txt")
fi
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" 2>>"$out/log"; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
render_s=$(seconds "$vl" stimuli "${words[@]}" --talker baseline=synthetic:"$here/data/parameter_sets/baseline.json" -o "$out/stim")
clips=$(($(wc -l < "$out/stim/manifest.csv") - 1))
full_s=$(seconds "$vl" observe --stimuli "$out/stim" -o "$out/features")
appearance_s=$(seconds "$vl" observe --stimuli "$out/stim" --no-geometry -o "$out/features-appearance")
printf '%d clips: stimuli %.1f s (baseline); observe %.1f s = %.3f of it; observe --no-geometry %.1f s = %.3f of it\n' \
  "$clips" "$render_s" "$full_s" "$(echo "$full_s / $render_s" | bc -l)" "$appearance_s" "$(echo "$appearance_s / $render_s" | bc -l)"
