#!/usr/bin/env bash
# Regenerates the head stills in docs/ (each phoneme at its Cohen-Massaro peak, baseline set,
# front view, 640x480) with the built renderer. Run after changing the head or the sets.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
vl="$here/build/app/visemelab"
tmp="$(mktemp -d)"
for w in bin:b father:aa stew:uw fin:f thin:th; do
  word=${w%%:*} ph=${w##*:}
  "$vl" render --text "$word" --still "$ph" --still neutral --no-frames -o "$tmp/$word" >/dev/null 2>&1
  cp "$tmp/$word/still-$ph.png" "$here/docs/head-$word-$ph.png"
done
cp "$tmp/bin/still-neutral.png" "$here/docs/head-neutral.png"
rm -rf "$tmp"
echo "stills written to $here/docs/head-*.png"
