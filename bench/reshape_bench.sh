#!/usr/bin/env bash
# `visemelab reshape` end to end on the 555,264-triangle target of reshape_bench (written by
# `reshape_bench --write-target`), as OBJ and as binary PLY, against reading the same file's
# bytes (cat > /dev/null: the I/O floor), same run. Wall time of the whole process.
#   bash bench/reshape_bench.sh BUILD_DIR
set -euo pipefail
build="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$build/bench/reshape_bench" --write-target "$tmp"
now() { date +%s.%N; }
for ext in obj ply; do
  t0=$(now); cat "$tmp/target.$ext" > /dev/null; t1=$(now)
  "$build/app/visemelab" reshape --target "$tmp/target.$ext" --landmarks "$tmp/landmarks.json" -o "$tmp/talker.json" >/dev/null 2>"$tmp/err"
  t2=$(now)
  python3 - "$ext" "$t0" "$t1" "$t2" "$(stat -c %s "$tmp/target.$ext")" <<'PY'
import sys
ext, t0, t1, t2, size = sys.argv[1], *map(float, sys.argv[2:5]), int(sys.argv[5])
base, run = t1 - t0, t2 - t1
print(f"reshape {ext} ({size / 1e6:.1f} MB, 555,264 triangles): baseline cat {base * 1000:.1f} ms, visemelab reshape {run:.2f} s ({run / base:.0f}x)")
PY
done
tail -n +1 "$tmp/err" | head -3
