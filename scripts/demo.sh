#!/usr/bin/env bash
# The main job on the bundled defaults: two synthetic talkers (the bundled baseline and revised
# parameter sets; no natural recordings ship), stimulus sets for the test and practice lists,
# what a speechreader can see in every clip (observe), a 12-participant plan, participants
# simulated by the visible observer (answers from the clips' features, its noise calibrated on
# baseline), and the analysis report.
#   bash scripts/demo.sh [OUT_DIR]      (default: demo/)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-$here/demo}")"
bash "$here/scripts/setup.sh"
vl="$here/build/app/visemelab"
cd "$here"
mkdir -p "$out"

step() { echo; echo "== $*" >&2; }

step "tracks for the test list (Cohen-Massaro, baseline set)"
"$vl" tracks --words wordlists/test_words.txt -o "$out/tracks"
echo "$(ls "$out/tracks" | wc -l) track files in $out/tracks" >&2

for set in baseline revised; do
  step "stimulus set: $set"
  "$vl" stimuli --words wordlists/test_words.txt --words wordlists/practice_words.txt \
    --talker "$set=synthetic:data/parameter_sets/$set.json" -o "$out/stimuli/$set"
done

step "visible-speech features of both sets"
"$vl" observe --stimuli "$out/stimuli/baseline,$out/stimuli/revised" -o "$out/features"

step "plan: 12 participants"
"$vl" plan --words wordlists/test_words.txt --practice wordlists/practice_words.txt \
  --talkers baseline,revised --participants 12 --seed 7 -o "$out/plan"

step "simulated participants (the visible observer, calibrated on baseline to .652)"
"$vl" simulate --plan "$out/plan" --all --observer "visible:$out/features" --reference-talker baseline \
  --stimuli "$out/stimuli/baseline,$out/stimuli/revised" -o "$out/trials.csv"

step "analysis"
"$vl" analyze "$out/trials.csv" --reference baseline -o "$out/report"
echo
echo "report: $out/report/report.html"
