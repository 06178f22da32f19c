#!/usr/bin/env bash
# Regenerates the head stills in docs/ (baseline set, front view, 640x480) with the built
# renderer. Run after changing the head or the sets.
#   head-WORD-PH.png                 PH at its Cohen-Massaro peak in WORD (`render --still PH`)
#   head-WORD-PH-onset.png, -offglide.png
#                                    a diphthong's two targets: the frames nearest its onset and
#                                    offglide peaks (the fractions of the set's offglide block),
#                                    from a clip rendered at 100 frames/s
#   head-cutaway-velum.png           the mid-sagittal cutaway (`--view cutaway`, 800x600, cropped
#                                    to the mouth) at velum_opening 0, 0.5 and 1, side by side
#                                    (ImageMagick)
#   tutor-PH-views.png, tutor-ch-phases.png
#                                    the tutor's four views inside the mouth at /s sh t l/'s
#                                    targets; /ch/'s closure and its release into /sh/
#   head-reshape-triptych.png        seed Figure 14: the canonical head, a differently
#                                    proportioned target (555,264 triangles) and the canonical head
#                                    reshaped to it, three-quarter view (build/render/vl_reshape_triptych)
#   head-asymmetric-aa.png           /aa/ of the asymmetric example set (lips per side) with and
#                                    without the midline compromise, mouth crops side by side
#   articulation-PH.png              for /t k s sh l iy aa/ held 0.4 s: the mid-sagittal cutaway
#                                    (tongue against the palate) beside the synthetic EPG
#                                    palatogram at the segment's midpoint (`visemelab epg`)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
vl="$here/build/app/visemelab"
set_json="$here/data/parameter_sets/baseline.json"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for w in bin:b father:aa stew:uw fin:f vat:v thin:th; do
  word=${w%%:*} ph=${w##*:}
  "$vl" render --text "$word" --still "$ph" --still neutral --no-frames -o "$tmp/$word" >/dev/null 2>&1
  cp "$tmp/$word/still-$ph.png" "$here/docs/head-$word-$ph.png"
done
cp "$tmp/bin/still-neutral.png" "$here/docs/head-neutral.png"
for w in bite:ay bout:aw; do
  word=${w%%:*} ph=${w##*:}
  "$vl" render --text "$word" --fps 100 -o "$tmp/$word" >/dev/null 2>&1
  # Frame k shows time k / fps; the peaks are the offglide block's fractions of the segment.
  python3 - "$tmp/$word" "$ph" "$set_json" <<'EOF'
import json, shutil, sys
folder, ph, set_path = sys.argv[1:4]
clip = json.load(open(folder + "/clip.json"))
block = json.load(open(set_path))["segments"][ph]["offglide"]
seg = next(s for s in clip["segments"] if s["phoneme"] == ph)
for label, fraction in (("onset", block["onset_peak_fraction"]), ("offglide", block["peak_fraction"])):
    t = seg["start_s"] + fraction * (seg["end_s"] - seg["start_s"])
    frame = round(t * clip["fps"])
    shutil.copy(f"{folder}/frames/{frame:05d}.png", f"{folder}/{label}.png")
EOF
  cp "$tmp/$word/onset.png" "$here/docs/head-$word-$ph-onset.png"
  cp "$tmp/$word/offglide.png" "$here/docs/head-$word-$ph-offglide.png"
done
# The cutaway at three velum openings: the baseline set with velum_opening's neutral changed.
printf 'phoneme,start_s,end_s\nsil,0,0.2\n' > "$tmp/rest.csv"
tiles=()
for v in 0 0.5 1; do
  python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); d["parameters"]["velum_opening"]["neutral"] = float(sys.argv[2]); json.dump(d, open(sys.argv[3], "w"))' \
    "$set_json" "$v" "$tmp/velum-$v.json"
  "$vl" render --segments "$tmp/rest.csv" --params "$tmp/velum-$v.json" --view cutaway --size 800x600 \
    --still neutral --no-frames -o "$tmp/cutaway-$v" >/dev/null 2>&1
  convert "$tmp/cutaway-$v/still-neutral.png" -crop 650x410+145+45 +repage -resize 66% "$tmp/tile-$v.png"
  tiles+=("$tmp/tile-$v.png")
done
convert "${tiles[@]}" +append +repage "$here/docs/head-cutaway-velum.png"
# Each phoneme held long enough to reach its targets: cutaway still and palatogram side by side.
for ph in t k s sh l iy aa; do
  printf 'phoneme,start_s,end_s\nsil,0,0.2\n%s,0.2,0.6\nsil,0.6,0.8\n' "$ph" > "$tmp/$ph.csv"
  "$vl" render --segments "$tmp/$ph.csv" --view cutaway --size 800x600 --still "$ph" --no-frames \
    -o "$tmp/cut-$ph" >/dev/null 2>&1
  "$vl" epg --segments "$tmp/$ph.csv" -o "$tmp/$ph.epg.csv" --palatograms "$tmp/pal-$ph" >/dev/null 2>&1
  convert "$tmp/cut-$ph/still-$ph.png" -crop 650x410+145+45 +repage -resize 66% "$tmp/cut-$ph.png"
  convert "$tmp"/pal-"$ph"/02_"$ph"_*.png -resize x230 -gravity center -background white -extent 300x230 \
    -gravity north -splice 0x34 -font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf -pointsize 22 \
    -annotate +0+4 "/$ph/" "$tmp/pal-$ph.png"
  convert "$tmp/cut-$ph.png" "$tmp/pal-$ph.png" -background white -gravity center +append +repage \
    "$here/docs/articulation-$ph.png"
done
# Sides (Figure 13): the asymmetric example set's /aa/ in "father", a crop of the mouth, with
# the midline compromise (8 mm) and without it (0: the halves part at the midline), side by side.
asym="$here/data/parameter_sets/asymmetric-example.json"
for blend in 8 0; do
  "$vl" render --text father --params "$asym" --midline-blend "$blend" --size 800x600 --still aa --no-frames \
    -o "$tmp/asym-$blend" >/dev/null 2>&1
  convert "$tmp/asym-$blend/still-aa.png" -crop 360x240+220+300 +repage -gravity north -splice 0x34 \
    -font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf -pointsize 20 -annotate +0+6 "midline blend $blend mm" "$tmp/asym-$blend.png"
done
convert "$tmp/asym-8.png" "$tmp/asym-0.png" -background white +append +repage "$here/docs/head-asymmetric-aa.png"
# The speech tutor's views inside the mouth (`visemelab tutor --pictures`), each phoneme at its
# targets: front, side, side cut and top in one picture; /ch/ in its two phases.
"$vl" tutor --pictures "$tmp/tutor" --phoneme s --phoneme sh --phoneme t --phoneme l --phoneme ch \
  --size 320x240 >/dev/null 2>&1
for ph in s sh t l; do cp "$tmp/tutor/$ph-views.png" "$here/docs/tutor-$ph-views.png"; done
cp "$tmp/tutor/ch-phases.png" "$here/docs/tutor-ch-phases.png"
# Reshaping (seed section 6, Figure 14): canonical, target, reshaped.
"$here/build/render/vl_reshape_triptych" "$here/docs/head-reshape-triptych.png" 2>/dev/null
echo "stills written to $here/docs/head-*.png, docs/articulation-*.png and docs/tutor-*.png"
