#!/usr/bin/env bash
# Start-up and batch benchmark of the CLI, every figure against a baseline measured in the same run.
#   bash bench/startup_bench.sh [BUILD_DIR]        (default build/; VL_BENCH_RUNS=N rounds, default 31)
# 1. Median wall time of N interleaved rounds of: a trivial C++ program (bench/startup_trivial.cpp),
#    `visemelab --version`, `visemelab tracks --text stew -o x.csv`, `visemelab phonemes stew`, and
#    `visemelab render --help` (the heavy render stage: what every command paid when one
#    executable linked everything).
# 2. The 264-word test list: `tracks --words` and `phonemes --words` (one process) against one
#    process per word, and the trivial program started 264 times.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
vl="$build/app/visemelab"
trivial="$build/bench/startup_trivial"
words="$here/wordlists/test_words.txt"
runs="${VL_BENCH_RUNS:-31}"
for f in "$vl" "$trivial"; do [ -x "$f" ] || { echo "startup_bench: $f is not built" >&2; exit 1; }; done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

now_us() { local t=${EPOCHREALTIME//[.,]/}; echo $((10#$t)); }
# run_us CMD...: wall microseconds of one run; the command must succeed.
run_us() {
  local t0 t1
  t0=$(now_us)
  "$@" >/dev/null 2>"$tmp/err" || { echo "startup_bench: failed: $*" >&2; cat "$tmp/err" >&2; exit 1; }
  t1=$(now_us)
  echo $((t1 - t0))
}
median_ms() { sort -n | awk '{a[NR] = $1} END {m = NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%.2f", m / 1000}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.1f", a / b}'; }

names=(trivial version tracks phonemes render_help)
declare -A cmd
cmd[trivial]="$trivial"
cmd[version]="$vl --version"
cmd[tracks]="$vl tracks --text stew -o $tmp/x.csv"
cmd[phonemes]="$vl phonemes stew"
cmd[render_help]="$vl render --help"
for n in "${names[@]}"; do : >"$tmp/$n.us"; done
"$vl" render --help >/dev/null 2>&1 || names=(trivial version tracks phonemes)  # partial builds
for ((i = 0; i < runs; i++)); do
  for n in "${names[@]}"; do
    # shellcheck disable=SC2086  # the command lines are word-split on purpose
    run_us ${cmd[$n]} >>"$tmp/$n.us"
  done
done
declare -A ms
for n in "${names[@]}"; do ms[$n]=$(median_ms <"$tmp/$n.us"); done

echo "start-up, median wall of $runs interleaved rounds:"
printf '  %-44s %8s ms  %7s\n' "trivial C++ program (baseline)" "${ms[trivial]}" "1"
printf '  %-44s %8s ms  %7s\n' "visemelab --version" "${ms[version]}" "$(ratio "${ms[version]}" "${ms[trivial]}")"
printf '  %-44s %8s ms  %7s\n' "visemelab tracks --text stew -o x.csv" "${ms[tracks]}" "$(ratio "${ms[tracks]}" "${ms[trivial]}")"
printf '  %-44s %8s ms  %7s\n' "visemelab phonemes stew" "${ms[phonemes]}" "$(ratio "${ms[phonemes]}" "${ms[trivial]}")"
if [ -n "${ms[render_help]:-}" ]; then
  printf '  %-44s %8s ms  %7s\n' "visemelab render --help (heavy stage)" "${ms[render_help]}" "$(ratio "${ms[render_help]}" "${ms[trivial]}")"
fi
echo "shared objects loaded (ldd):"
for exe in "$vl" "$build"/app/visemelab-*; do printf '  %-24s %4d\n' "$(basename "$exe")" "$(ldd "$exe" | wc -l)"; done

count=$(grep -cEv '^[[:space:]]*(#|$)' "$words")
batch_runs=5
: >"$tmp/tw.us"; : >"$tmp/pw.us"
for ((i = 0; i < batch_runs; i++)); do
  rm -rf "$tmp/batch"
  run_us "$vl" tracks --words "$words" -o "$tmp/batch" >>"$tmp/tw.us"
  run_us "$vl" phonemes --words "$words" >>"$tmp/pw.us"
done
tracks_words_ms=$(median_ms <"$tmp/tw.us")
phonemes_words_ms=$(median_ms <"$tmp/pw.us")
list=$(grep -Ev '^[[:space:]]*(#|$)' "$words")
t0=$(now_us); for w in $list; do "$trivial" >/dev/null; done; trivial_each_ms=$(( ($(now_us) - t0) / 1000 ))
t0=$(now_us); for w in $list; do "$vl" tracks --text "$w" -o "$tmp/each.csv" 2>/dev/null; done
tracks_each_ms=$(( ($(now_us) - t0) / 1000 ))
t0=$(now_us); for w in $list; do "$vl" phonemes "$w" >/dev/null; done; phonemes_each_ms=$(( ($(now_us) - t0) / 1000 ))
echo "the $count-word test list (batch: median of $batch_runs runs; per word: one pass):"
printf '  %-44s %8s ms\n' "trivial C++ program x $count (baseline)" "$trivial_each_ms"
printf '  %-44s %8s ms  batch is %sx faster\n' "tracks --text, one process per word" "$tracks_each_ms" \
  "$(ratio "$tracks_each_ms" "$tracks_words_ms")"
printf '  %-44s %8s ms\n' "tracks --words LIST -o DIR" "$tracks_words_ms"
printf '  %-44s %8s ms  batch is %sx faster\n' "phonemes WORD, one process per word" "$phonemes_each_ms" \
  "$(ratio "$phonemes_each_ms" "$phonemes_words_ms")"
printf '  %-44s %8s ms\n' "phonemes --words LIST" "$phonemes_words_ms"
