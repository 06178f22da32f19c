#!/usr/bin/env bash
# The online study in a real browser (CTest: online_browser_test). A small plan, a few tiny
# clips made with ffmpeg, `visemelab export-jspsych`, the archive unpacked and served on
# loopback, one session typed by a scripted participant in Debian's chromium (participant.js:
# a refused non-word, a correction, valid words, a reload in the middle, a new study run after trial 3), the recorded results
# in JATOS's layout imported with `visemelab import-jatos`; the CSV must hold what was typed,
# trial by trial, in the plan's order (compare.js).
# Usage: browser_test.sh VISEMELAB WORK_DIR [SCREENSHOT_DIR]. Exit 77 (skipped) without chromium.
set -euo pipefail
visemelab="$1"
work="$2"
shots="${3:-$work}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
web="$(dirname "$here")"
chromium="${CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium" ]; then
  echo "SKIPPED: $chromium is not installed (Debian package chromium, scripts/debian-packages.txt)" >&2
  exit 77
fi
if [ ! -d "$web/node_modules/puppeteer-core" ]; then
  echo "FAILED: $web/node_modules is missing: run scripts/setup.sh (npm ci)" >&2
  exit 1
fi
rm -rf "$work"
mkdir -p "$work" "$shots"
cd "$work"

printf 'bat\nfin\nsoup\nwell\n' > test.txt
printf 'cat\nnose\n' > practice.txt
"$visemelab" plan --words test.txt --practice practice.txt --talkers natural,synthetic --participants 2 \
  --seed 3 --sessions 2 --practice-per-session 1 -o plan

# Tiny clips (0.8 s, 160x120, a tone): one per word and talker, each talker a colour, each word
# its own pitch, so every clip has its own hash. Indexed in a manifest (docs/formats.md §6.1).
for talker in natural synthetic; do
  mkdir -p "stim/$talker"
  colour=$([ "$talker" = natural ] && echo 0x806040 || echo 0x406080)
  {
    echo "word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version"
    pitch=300
    for w in bat fin soup well cat nose; do
      pitch=$((pitch + 40))
      ffmpeg -loglevel error -y -f lavfi -i "color=c=$colour:s=160x120:r=25:d=0.8" \
        -f lavfi -i "sine=frequency=$pitch:duration=0.8" -c:v libx264 -pix_fmt yuv420p -c:a aac -shortest \
        "stim/$talker/$w.mp4"
      echo "$w,$talker,$w.mp4,,$(sha256sum "stim/$talker/$w.mp4" | cut -d' ' -f1),0.8,20,25,,,test"
    done
  } > "stim/$talker/manifest.csv"
done

"$visemelab" export-jspsych --plan plan --stimuli stim/natural,stim/synthetic -o study.jzip
mkdir unpacked
python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' study.jzip unpacked
jas="$(ls unpacked/*.jas)"
assets="unpacked/$(basename "$jas" .jas)"

# Session 1 of P01: trial 1 gets a non-word, then a correction (Backspace) to a word; trial 2
# an upper-case entry with spaces; the rest plain words (wrong or right, it does not matter).
n=$(($(wc -l < plan/P01.csv) - 1))
node -e '
  const n = Number(process.argv[1]) / 2;
  const a = [["xqzt", "bzt\b\b\bbat"], ["  FIN "], ["zzkq", "soup"], ["well"], ["nose"]];
  require("fs").writeFileSync("answers.json", JSON.stringify(a.slice(0, n)));' "$n"
node "$here/participant.js" --assets "$assets" --jas "$jas" --participant P01 --session 1 \
  --answers answers.json --reload-after 2 --new-run-after 3 --results results --screenshots "$shots" --typed typed.json

"$visemelab" import-jatos results --study study.jzip -o trials.csv --browser-times browser.csv
node "$here/compare.js" plan/P01.csv trials.csv typed.json 1 browser.csv
echo "online_browser_test: passed ($work)"
