#!/usr/bin/env bash
# align_bench.sh BUILD_DIR: `visemelab align` for all 291 list words (test + practice) against
# recordings of them by Festival (kal_diphone, normal rate), timed against the baseline
# `visemelab phonemes --words` on the same words (espeak-ng's rendering alone, which align
# also does). The recordings are made before timing. Figures in bench/README.md.
set -euo pipefail
build=$1
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$build/app/visemelab"
source "$here/bench/festival.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep -hv '^#' "$here/wordlists/test_words.txt" "$here/wordlists/practice_words.txt" | grep . > "$work/words.txt"
n=$(wc -l < "$work/words.txt")
festival_speak "$work/words.txt" "$work/rec"

seconds() {  # seconds COMMAND...: wall time of one run, best of three
  local best=""
  for _ in 1 2 3; do
    local t0 t1
    t0=$(date +%s.%N)
    "$@" > /dev/null 2> "$work/stderr" || { cat "$work/stderr"; exit 1; }
    t1=$(date +%s.%N)
    best=$(echo "$t0 $t1 ${best:-1e9}" | awk '{d = $2 - $1; print (d < $3 ? d : $3)}')
  done
  echo "$best"
}
base=$(seconds "$cli" phonemes --words "$work/words.txt")
align=$(seconds "$cli" align --words "$work/words.txt" --recordings "$work/rec" -o "$work/out")
flagged=$(tail -n +2 "$work/out/alignment.csv" | grep -vc ',ok,' || true)
echo "words: $n (Festival recordings, 16 kHz), flagged: $flagged"
echo "baseline: phonemes --words (espeak-ng rendering alone): ${base} s"
echo "align --words --recordings:                            ${align} s"
awk -v a="$align" -v b="$base" -v n="$n" 'BEGIN {
  printf "ratio align / baseline: %.1f; %.1f ms per word; bound 10 s for all: %s\n", a / b, 1000 * a / n, (a <= 10 ? "met" : "NOT MET")
}'
