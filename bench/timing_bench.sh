#!/usr/bin/env bash
# timing_bench.sh BUILD_DIR: a synthetic stimulus set timed to the natural talker (`stimuli
# --timing-from NATURAL --audio-from`) against the same words untimed (espeak-ng's timing), in
# the same run. The natural talker is Festival (kal_diphone): each of 36 list words (every 8th
# of the test and practice lists whose alignment is `ok`) is spoken, made a 30 fps video with
# that sound by ffmpeg and indexed as the natural set, all before timing. Figures in
# bench/README.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/bench/festival.sh"
cli="$1/app/visemelab"
params="$here/data/parameter_sets/baseline.json"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep -hv '^#' "$here/wordlists/test_words.txt" "$here/wordlists/practice_words.txt" | grep . | awk 'NR % 4 == 1' \
  > "$work/candidates.txt"
festival_speak "$work/candidates.txt" "$work/wav"
mkdir -p "$work/rec"
# Words whose Festival recording aligns `ok` (a timed set refuses the others), 36 of them.
"$cli" align --words "$work/candidates.txt" --recordings "$work/wav" -o "$work/aligned" 2>/dev/null
tail -n +2 "$work/aligned/alignment.csv" | awk -F, '$4 == "ok" {print $1}' | awk 'NR % 2 == 1' | head -36 > "$work/words.txt"
n=$(wc -l < "$work/words.txt")
while read -r w; do
  ffmpeg -nostdin -y -loglevel error -f lavfi -i testsrc=size=320x240:rate=30 -i "$work/wav/$w.wav" \
    -c:v libx264 -preset ultrafast -bf 0 -pix_fmt yuv420p -c:a aac -b:a 64k -shortest "$work/rec/$w.mov"
done < "$work/words.txt"
"$cli" stimuli --words "$work/words.txt" --talker natural=video:"$work/rec" -o "$work/natural" 2>/dev/null

seconds() {  # seconds OUT COMMAND...: wall time of one run into a fresh folder OUT
  local out=$1
  shift
  rm -rf "$out"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" -o "$out" > /dev/null 2> "$work/stderr" || { cat "$work/stderr"; exit 1; }
  t1=$(date +%s.%N)
  echo "$t0 $t1" | awk '{print $2 - $1}'
}
clip_seconds() { tail -n +2 "$1/manifest.csv" | awk -F, '{s += $6} END {printf "%.2f", s}'; }
untimed=$(seconds "$work/untimed" "$cli" stimuli --words "$work/words.txt" --talker syn=synthetic:"$params")
timed=$(seconds "$work/timed" "$cli" stimuli --words "$work/words.txt" --talker syn=synthetic:"$params" \
  --timing-from "$work/natural" --audio-from)
aligning=$(grep -o 'aligning [^)]*' "$work/stderr" || true)
cu=$(clip_seconds "$work/untimed")
ct=$(clip_seconds "$work/timed")
echo "words: $n (Festival recordings as the natural set, 640x480 at 30 fps, 2 workers)"
echo "untimed (espeak-ng timing):             ${untimed} s for ${cu} s of clips"
echo "timed --timing-from --audio-from:       ${timed} s for ${ct} s of clips ($aligning)"
awk -v t="$timed" -v u="$untimed" -v ct="$ct" -v cu="$cu" 'BEGIN {
  printf "ratio timed / untimed: %.2f; per second of clip: %.2f\n", t / u, (t / ct) / (u / cu)
}'
