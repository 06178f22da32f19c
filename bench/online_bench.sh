#!/usr/bin/env bash
# `visemelab export-jspsych` on the full seed design (bench/README.md, "Online study archive"):
# the bundled 264 test + 27 practice words, two talkers (528 test trials in 4 sessions of 5 + 132),
# 12 participants. Clips: one 640x480, 1.0 s H.264+AAC clip made with ffmpeg, copied to all
# 291 x 2 names with 16 distinct bytes appended, so every clip has its own hash and the size of a
# real rendered stimulus. Baseline, same run: `tar` writing the same stimulus folders to one file.
#   bash bench/online_bench.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$build/app/visemelab"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
"$cli" plan --words "$src/wordlists/test_words.txt" --practice "$src/wordlists/practice_words.txt" \
  --talkers natural,synthetic --participants 12 --seed 7 -o plan >/dev/null 2>&1
ffmpeg -loglevel error -f lavfi -i "testsrc=s=640x480:r=30:d=1" -f lavfi -i "sine=frequency=440:duration=1" \
  -c:v libx264 -preset veryfast -pix_fmt yuv420p -c:a aac -shortest one.mp4
words=$(grep -hv '^\s*#' "$src/wordlists/test_words.txt" "$src/wordlists/practice_words.txt" | grep -v '^\s*$')
for talker in natural synthetic; do
  mkdir -p "stim/$talker"
  {
    echo "word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version"
    for w in $words; do
      { cat one.mp4; printf '%-16s' "$talker$w" | head -c 16; } > "stim/$talker/$w.mp4"
      echo "$w,$talker,$w.mp4,,$(sha256sum "stim/$talker/$w.mp4" | cut -d' ' -f1),1,30,30,,,bench"
    done
  } > "stim/$talker/manifest.csv"
done
t0=$(date +%s.%N)
tar -cf baseline.tar stim
t1=$(date +%s.%N)
"$cli" export-jspsych --plan plan --stimuli stim/natural,stim/synthetic -o study.jzip 2>/dev/null
t2=$(date +%s.%N)
base=$(echo "$t1 - $t0" | bc -l)
export_s=$(echo "$t2 - $t1" | bc -l)
printf 'clips: %d x %d bytes\n' "$(ls stim/*/*.mp4 | wc -l)" "$(stat -c %s one.mp4)"
printf 'baseline (tar of the stimuli): %.3f s, %d bytes\n' "$base" "$(stat -c %s baseline.tar)"
printf 'export-jspsych:                %.3f s, %d bytes (%.1f MB), ratio %.1f\n' "$export_s" "$(stat -c %s study.jzip)" \
  "$(echo "$(stat -c %s study.jzip) / 1000000" | bc -l)" "$(echo "$export_s / $base" | bc -l)"
