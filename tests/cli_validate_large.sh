#!/usr/bin/env bash
# The exact validator takes one layout of 100,000 placements (the documented
# stream limit) without crashing: packed online, then checked exactly.
set -euo pipefail
GP=$1
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT
# 100,000 items of 5-20 mm from a fixed LCG: the same file everywhere.
awk 'BEGIN { s = 12345; print "length_mm,width_mm";
  for (i = 0; i < 100000; i++) { s = (s * 1103515245 + 12345) % 2147483648; a = 5 + s % 16;
                                 s = (s * 1103515245 + 12345) % 2147483648; b = 5 + s % 16; print a "," b } }' > "$D/items.csv"
"$GP" pack --stream "$D/items.csv" --tray 4500x4500 --algorithm skyline_bl --validate --no-timing \
    --out "$D/out.csv" > "$D/log.txt" 2>&1 || { cat "$D/log.txt"; exit 1; }
grep -q "validated 1 layouts (100000 placements) exactly: 0 failed" "$D/log.txt" || { cat "$D/log.txt"; exit 1; }
echo "validated 100,000 placements"
