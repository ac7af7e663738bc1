#!/usr/bin/env bash
# Bad input and misuse, as a new user makes them: each refused case exits 2
# with one line naming the flag or file and the problem, and creates or
# changes no file. Prints the number of cases checked.
set -euo pipefail
GP=$1
PL=${2:-}  # the test plugins (tests/plugins/), built beside the tests
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
D=$(mktemp -d) L=$(mktemp -d)
trap 'rm -rf "$D" "$L"' EXIT
cd "$D"
fail() { echo "FAIL: $*" >&2; exit 1; }
cases=0
snapshot() { find . -mindepth 1 \( -type d -printf '%p %y\n' \) -o -printf '%p %y %s %T@\n' | sort > "$L/snap.new"; }
expect_error() {  # expect_error PATTERN CMD...: exit 2, one line matching PATTERN, no file created or changed
  local pat=$1; shift
  snapshot; mv "$L/snap.new" "$L/snap"
  set +e; "$@" > "$L/out" 2> "$L/err"; local rc=$?; set -e
  [ $rc -eq 2 ] || fail "exit $rc (want 2) from: $* : $(cat "$L/err")"
  [ "$(wc -l < "$L/err")" -eq 1 ] || fail "want one error line from: $*: $(cat "$L/err")"
  grep -q -- "$pat" "$L/err" || fail "error of '$*' lacks '$pat': $(cat "$L/err")"
  snapshot
  diff "$L/snap" "$L/snap.new" > /dev/null || fail "files changed by refused: $*: $(diff "$L/snap" "$L/snap.new")"
  cases=$((cases + 1))
}
printf 'length_mm,width_mm\n120.5,80\n30,200\n' > s.csv
mkdir adir

# Conflicting and out-of-range flags name the flag.
expect_error "--class excludes --tray" "$GP" pack --class BR3 --tray 300x200
expect_error "^graspack: error: --tray: tray '300x': expected LxW" "$GP" pack --stream s.csv --tray 300x
expect_error "^graspack: error: --tray: tray '0x0': length: 0 mm is outside" "$GP" pack --stream s.csv --tray 0x0
expect_error "--margins excludes --jaw-mm" "$GP" pack --class BR1 --margins gripper --jaw-mm 3
expect_error "--stream excludes --stream-seed" "$GP" pack --stream s.csv --stream-seed 3
expect_error "--problems: range '0' in '0' is outside 1..100" "$GP" pack --class BR1 --problems 0
expect_error "--objects: range '61'" "$GP" tidy --objects 61
expect_error "^graspack: error: --friction must be a number in 0..2$" "$GP" grasp --friction -1 --trials 1
expect_error "^graspack: error: --max-opening-mm must be a number in 0.001..10000$" "$GP" tidy --max-opening-mm 0
expect_error "^graspack: error: --policy: unknown margin policy 'foo': expected paper, shared, jaws, jaws_outer$" "$GP" pack --class BR1 --policy foo
expect_error "^graspack: error: --jaw-axis: unknown jaw-axis rule 'sideways'" "$GP" pack --class BR1 --jaw-axis sideways
expect_error "policy 'shared' runs in no cell: .*one of the paper's objectives" "$GP" pack --class BR1 --margins gripper --policy shared --algorithm maxrects_bssf
# Lookahead windows: whole numbers 1..64, each once; only with an objective to compare items by; one per trace.
for k in 0 -3 65; do
  expect_error "^graspack: error: --lookahead values must be whole numbers of items in 1..64 (1: online)$" "$GP" pack --class BR1 --lookahead "$k" --out la.csv
done
expect_error "^graspack: error: --lookahead: '2.5' is not an integer$" "$GP" pack --class BR1 --lookahead 2.5 --out la.csv
expect_error "^graspack: error: --lookahead lists 2 twice$" "$GP" pack --class BR1 --lookahead 1,2,2 --out la.csv
expect_error "^graspack: error: lookahead: a window beyond 1 compares its items by the planner's objective, which 'maxrects_bssf' has not" "$GP" pack --class BR1 --lookahead 5 --algorithm maxrects_bssf --out la.csv
expect_error "^graspack: error: --lookahead-rule: unknown rule 'beam' (greedy, rollout)$" "$GP" pack --class BR1 --lookahead-rule beam --out la.csv
expect_error "^graspack: error: lookahead: a trace, regions or drawing holds the layouts of one window and rule" "$GP" pack --class BR1 --lookahead 1,5 --trace t.csv --out la.csv
expect_error "^graspack: error: --pick-order: unknown pick order 'nearest': expected paper or best_place$" "$GP" tidy --pick-order nearest --out t.csv
printf 'name = "la"\nkind = "pack"\noutput = "la.csv"\n[instances]\nclasses = "BR1"\n[pack]\nlookahead = 3\n' > la.toml
expect_error "^graspack: error: la.toml:7: 'lookahead' must be a non-empty array of window sizes 1..64$" "$GP" run la.toml
# Staging areas: B is the window B + 1, so 1..63, each once, and not beside a window.
for b in 0 -1 64; do
  expect_error "^graspack: error: --buffer values must be whole numbers of items in 1..63$" "$GP" pack --class BR1 --buffer "$b" --out la.csv
done
expect_error "^graspack: error: --buffer: '1.5' is not an integer$" "$GP" pack --class BR1 --buffer 1.5 --out la.csv
expect_error "^graspack: error: --buffer lists 2 twice$" "$GP" pack --class BR1 --buffer 2,2 --out la.csv
expect_error "^graspack: error: --lookahead excludes --buffer" "$GP" pack --class BR1 --buffer 2 --lookahead 3 --out la.csv
printf 'name = "la"\nkind = "pack"\noutput = "la.csv"\n[instances]\nclasses = "BR1"\n[pack]\nlookahead = [3]\nbuffers = [2]\n' > la.toml
expect_error "^graspack: error: la.toml:8: 'buffers' B is the window B + 1: give 'buffers' or 'lookahead', not both$" "$GP" run la.toml
expect_error "^graspack: error: --tie-seeds: 'abc' is not an integer$" "$GP" pack --class BR1 --tie-seeds abc --out ties.csv
expect_error "^graspack: error: --safety: safety '4x': a margin in mm, errors or errors:K" "$GP" tidy --safety 4x --out td.csv
expect_error "^graspack: error: --safety: safety 'errors:0': k must be in" "$GP" tidy --safety errors:0 --out td.csv
expect_error "^graspack: error: --bound-nodes must be an integer in 1..1000000$" "$GP" pack --class BR1 --knapsack-bound --bound-nodes 0 --out kb.csv
expect_error "^graspack: error: --tie-seeds: a trace, regions or drawing holds the layouts of one tie seed" "$GP" pack --class BR1 --tie-seeds 0-2 --trace t.csv --out ties.csv
"$GP" pack --class BR3 --problems 1 --trace state.csv --out state_rows.csv > /dev/null
{ head -n 3 state.csv; sed -n 2p state.csv | awk -F, -v OFS=, '{$15 = 2; print}'; } > overlap.csv
expect_error "^graspack: error: overlap.csv:4: tray item 2 (.*) overlaps tray item 0 " "$GP" pack --class BR4 --tray-state overlap.csv
"$GP" pack --class BR3 --problems 1-2 --trace two.csv --out two_rows.csv > /dev/null
expect_error "^graspack: error: two.csv:[0-9]*: holds 2 layouts; a tray state is the trace of one$" "$GP" pack --class BR4 --tray-state two.csv
sed '2s/,paper,/,loose,/' state.csv > badpolicy.csv
expect_error "^graspack: error: badpolicy.csv:2: column 'policy': expected one of paper, shared, jaws, jaws_outer, got 'loose'$" "$GP" pack --class BR4 --tray-state badpolicy.csv
expect_error "^graspack: error: state.csv:2: skyline_bl cannot start from a partly filled tray" "$GP" pack --class BR4 --tray-state state.csv --algorithm skyline_bl
expect_error "^graspack: error: state.csv:2: the tray state's tray is 587 x 233 mm, the stream's 300 x 200 mm" "$GP" pack --stream s.csv --tray 300x200 --tray-state state.csv
expect_error "s.csv:2: .*does not fit the 100 x 50 mm tray" "$GP" pack --stream s.csv --tray 100x50
expect_error "^graspack: error: --class: unknown instance class 'BR99': expected BR0..BR15$" "$GP" generate --class BR99
expect_error "^graspack: error: --class: unknown instance class 'BR99'" "$GP" pack --class BR1,BR99
# Readers: folders, endless devices, empty inputs.
expect_error "adir: is a folder, not a file" "$GP" render --scene adir --out r.png
expect_error "/dev/zero: file contains NUL bytes" "$GP" generate --from /dev/zero
head -1 s.csv > header_only.csv
expect_error "header but no items" "$GP" pack --stream header_only.csv
"$GP" pack --class BR1 --problems 1 --trace t.csv --out p.csv --no-timing > /dev/null
head -1 t.csv > empty_trace.csv
expect_error "empty_trace.csv:2: the trace has a header but no placements" "$GP" validate --trace empty_trace.csv
# Two outputs of one command on one file, refused before any work.
expect_error "--out and --trace both name 'o.csv'" "$GP" pack --class BR1 --out o.csv --trace o.csv
expect_error "--trace and --regions both name 'r.csv'" "$GP" pack --class BR1 --trace r.csv --regions r.csv
expect_error "--out and --svg both name './v.csv'" "$GP" pack --class BR1 --out v.csv --svg ./v.csv
expect_error "--out and --summary both name 'u.csv'" "$GP" tidy --out u.csv --summary u.csv
expect_error "--out and --draw both name 'g.csv'" "$GP" grasp --out g.csv --draw g.csv --trials 1
expect_error "^graspack: error: --draw-trial must be an integer in 0..4" "$GP" grasp --object box --trials 5 --draw-trial 5 --draw g.png --out g.csv
expect_error "^graspack: error: --draw-trial must be an integer in 0..4" "$GP" grasp --object box --trials 5 --draw-trial -1 --draw g.png --out g.csv
expect_error "^graspack: error: --draw-trial: .1.5. is not an integer" "$GP" grasp --object box --trials 5 --draw-trial 1.5 --draw g.png --out g.csv
expect_error "^graspack: error: --draw-trial goes with .draw." "$GP" grasp --object box --trials 5 --draw-trial 2 --out g.csv
expect_error "--out and --truth both name 'x.png'" "$GP" render --scene box --out x.png --truth x.png
# Existing outputs: refused without --force, checked before anything is written.
echo '{}' > y.json
expect_error "y.json: exists; pass --force" "$GP" render --scene box --out y.png --truth y.json
echo old > t.txt
expect_error "--draw names a file" "$GP" tidy --objects 3 --draw t.txt --out td.csv
mkdir pics && echo old > pics/step_00.png
expect_error "pics/step_00.png: --draw: pictures of an earlier run" "$GP" tidy --objects 3 --draw pics --out td.csv
mkdir scenes && echo '{}' > scenes/step_03.json
expect_error "scenes/step_03.json: --draw: pictures of an earlier run" "$GP" tidy --objects 3 --draw scenes --out td.csv
expect_error "p.csv: exists; pass --force" "$GP" pack --class BR1 --problems 1 --out p.csv
# Experiment files: bad outputs and too many cells refused when read.
cat > e1.toml <<'TOML'
name = "e1"
kind = "pack"
output = ""
[instances]
classes = "BR1"
[pack]
algorithms = "bestfitDist"
TOML
expect_error "e1.toml:3: 'output' must name a CSV file" "$GP" run e1.toml
sed 's|^output = ""|output = "out/"|' e1.toml > e2.toml
expect_error "e2.toml:3: 'output' must name a CSV file, got 'out/'" "$GP" run e2.toml
seeds=$(seq -s, 1 100)
sed "s|^output = \"\"|output = \"big.csv\"|; s|^classes = \"BR1\"|classes = \"BR1-BR7\"\nstream_seeds = [$seeds]|; s|^algorithms = \"bestfitDist\"|algorithms = \"all\"\nsplits = [\"maximal\", \"guillotine\"]\nmargins = [\"none\", \"gripper\", \"8/2/1\", \"1/1/1\"]\nreference = true|" e1.toml > big.toml
t0=$(date +%s%N)
expect_error "big.toml:.*cells, more than the 5000000" "$GP" run big.toml
[ $(( ($(date +%s%N) - t0) / 1000000 )) -lt 3000 ] || fail "the cell limit took more than 3 s to check"
# Standard output that cannot be written is an error, not exit 0 with the CSV lost.
if [ -w /dev/full ]; then
  set +e; "$GP" pack --class BR1 --problems 1 --no-timing --out - > /dev/full 2> "$L/err"; rc=$?; set -e
  [ $rc -eq 2 ] || fail "pack > /dev/full gave exit $rc (want 2)"
  grep -q "standard output: write failed" "$L/err" || fail "pack > /dev/full: $(cat "$L/err")"
  cases=$((cases + 1))
fi
expect_error "--object 'nosuch': unknown shape" "$GP" grasp --object box,nosuch --trials 1 --out gx.csv
expect_error "--object excludes --scene" "$GP" grasp --object box --scene s.json --trials 1 --out gx.csv
# Bad shapes of one's own: the file and the object named, exit 2.
printf '{"objects": [{"shape": "polygon", "points_mm": [[0, 0], [10, 10], [10, 0], [0, 4]]}]}' > bow_scene.json
expect_error "^graspack: error: bow_scene.json: scene.objects\[0\]: outline: edges 1 and 3 cross" "$GP" render --scene bow_scene.json --out bow.png
printf '{"objects": [{"shape": "polygon", "points_mm": [[0, 0], [10, 0]]}]}' > two_scene.json
expect_error "2 distinct points; a polygon needs at least 3" "$GP" render --scene two_scene.json --out two.png
printf '{"objects": [{"shape": "polygon", "points_mm": [[0, 0], [900, 0], [900, 900]], "x_mm": 0}]}' > big_scene.json
expect_error "off the table" "$GP" render --scene big_scene.json --out big.png
mkdir -p own_objects && printf '0,0\n40,0\n40,x\n' > own_objects/cup.csv
expect_error "own_objects/cup.csv:3: expected x_mm,y_mm, got '40,x'" "$GP" grasp --objects own_objects --trials 1 --out gx.csv
expect_error "^graspack: error: nosuch.png: no such image file" "$GP" grasp --image nosuch.png --out gx.csv
printf 'name = "kb"\nkind = "pack"\noutput = "kb.csv"\n[instances]\nclasses = "BR1"\nproblems = "1"\n[pack]\nalgorithms = "bestfitDist"\nknapsack_bound = true\nbound_nodes = 0\n' > kb.toml
expect_error "kb.toml:10: 'bound_nodes' must be an integer in 1..1000000" "$GP" run kb.toml
printf 'name = "ts"\nkind = "tidy"\noutput = "ts.csv"\n[tidy]\nsafety = ["4", "errors:x"]\n' > ts.toml
expect_error "ts.toml:5: .*safety 'errors:x': a margin in mm, errors or errors:K" "$GP" run ts.toml
expect_error "^graspack: error: --safety: safety 'errors:nan': k must be in" "$GP" tidy --safety errors:nan --out td.csv
expect_error "^graspack: error: --loop: unknown tray loop 'closed': expected open, observe or correct" "$GP" tidy --loop open,closed --out td.csv
expect_error "^graspack: error: --policy: policy 'tight': expected paper, shared, jaws or jaws_outer" "$GP" tidy --policy shared,tight --out td.csv
printf 'name = "tp"\nkind = "tidy"\noutput = "tp.csv"\n[tidy]\npolicy = ["jaws", "jawz"]\n' > tp.toml
expect_error "tp.toml:5: .*policy 'jawz': expected paper, shared, jaws or jaws_outer" "$GP" run tp.toml
expect_error "^graspack: error: --faults: faults 'slip:2': slip must be a probability in \[0, 1\]" "$GP" tidy --faults slip:2 --out td.csv
expect_error "^graspack: error: --faults: faults 'drop': expected slip:P, drop:P and noise:P" "$GP" tidy --faults drop --out td.csv
expect_error "^graspack: error: --faults: faults 'noise:nan'" "$GP" tidy --faults noise:nan --out td.csv
expect_error "^graspack: error: --pile: range '0' in '0' is outside 1..12" "$GP" model --pile 0 --out pm.csv
expect_error "^graspack: error: --pile: expected N or MIN-MAX" "$GP" model --pile 2,5 --out pm.csv
printf 'name = "pl"\nkind = "model"\noutput = "pl.csv"\n[model]\npile = [6, 3]\n' > pl.toml
expect_error "pl.toml:5: 'pile': expected \\[min, max\\]" "$GP" run pl.toml
printf 'name = "tl"\nkind = "tidy"\noutput = "tl.csv"\n[tidy]\nloop = ["open", "shut"]\n' > tl.toml
expect_error "tl.toml:5: .*unknown tray loop 'shut'" "$GP" run tl.toml
printf 'name = "tf"\nkind = "tidy"\noutput = "tf.csv"\n[tidy]\nfaults = "slip:0.1,wobble:1"\n' > tf.toml
expect_error "tf.toml:5: .*faults 'slip:0.1,wobble:1'" "$GP" run tf.toml
printf 'name = "g"\nkind = "grasp"\noutput = "g.csv"\n[grasp]\nobjects = "box"\nscene = "s.json"\n' > g.toml
expect_error "g.toml:6: give 'objects' or 'scene', not both" "$GP" run g.toml
# [instances] stream = a file of one's own (beside the experiment), with its tray.
mkdir exp && printf 'length_mm,width_mm\n120.5,80\n30,200\n' > exp/items.csv
printf 'name = "own_pack"\nkind = "pack"\noutput = "own_pack.csv"\n[instances]\nstream = "items.csv"\ntray = "300x250"\n[pack]\nalgorithms = "bestfitDist"\n' > exp/p.toml
sed 's|^stream = "items.csv"|stream = "items.csv"\nclasses = "BR1"|' exp/p.toml > exp/p1.toml
expect_error "p1.toml:6: 'classes' applies to generated classes, not to a 'stream' file" "$GP" run exp/p1.toml
sed 's|^stream = "items.csv"|stream = "nothere.csv"|' exp/p.toml > exp/p2.toml
expect_error "exp/nothere.csv: cannot open file for reading" "$GP" run exp/p2.toml
sed 's|^tray = "300x250"|tray = "100x50"|' exp/p.toml > exp/p3.toml
expect_error "exp/items.csv:2: .*does not fit the 100 x 50 mm tray" "$GP" run exp/p3.toml
sed 's|^tray = "300x250"|tray = "300x250"\nproblems = "2"|' exp/p.toml > exp/p4.toml
expect_error "p4.toml:7: 'problems' selects no stream of exp/items.csv" "$GP" run exp/p4.toml
printf 'name = "t"\nkind = "pack"\noutput = "t.csv"\n[instances]\nclasses = "BR1"\ntray = "300x250"\n[pack]\nalgorithms = "bestfitDist"\n' > exp/p5.toml
expect_error "p5.toml:6: 'tray' applies to a 'stream' file" "$GP" run exp/p5.toml
# graspack compare: bad columns and duplicate observations name file and line; --out is checked first.
printf 'problem,algorithm,density\n1,a,0.5\n1,a,0.6\n1,b,0.7\n' > cmp.csv
expect_error "cmp.csv:1: missing column 'nope' in the header" "$GP" compare cmp.csv --factor nope
expect_error "cmp.csv:3: a second row for algorithm = a with the same key columns as line 2" "$GP" compare cmp.csv --factor algorithm
expect_error "cmp.csv:2: column 'algorithm': expected a number, got 'a'" "$GP" compare cmp.csv --factor problem --metric algorithm
expect_error "s.csv: exists; pass --force" "$GP" compare cmp.csv --factor algorithm --out s.csv
expect_error "adir: is a folder" "$GP" compare cmp.csv --factor algorithm --out adir
# Levels measured on different problems: nothing pairs, an error (and no --out file).
printf 'problem,stream_seed,algorithm,density\n1,1,a,0.5\n1,2,a,0.6\n2,1,b,0.7\n2,2,b,0.8\n' > cmp2.csv
expect_error "cmp2.csv: no observation has a value under two levels of algorithm with the same key columns (problem,stream_seed)" "$GP" compare cmp2.csv --factor algorithm --out c2.csv
# ---- Hostile input: each class of the adversarial suite (issue 40) ----
PY=python3; [ -x /usr/bin/python3 ] && PY=/usr/bin/python3
# Images: tiny, truncated, claiming a huge size, not an image, too large.
"$PY" - <<'PYEOF'
import struct, zlib
def png(w, h, fill=128, raw=None):
    raw = raw or b"".join(b"\x00" + bytes([fill]) * (w * 3) for _ in range(h))
    def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
for w, h in [(1, 1), (7, 7), (640, 1), (5, 480), (8193, 40), (40, 32)]:
    open(f"tiny_{w}x{h}.png", "wb").write(png(w, h))
open("blank_mask.png", "wb").write(png(640, 480, fill=0))
def noise(w, h):  # every pixel its own grey: no smooth region, no table
    x, rows = 7, []
    for _ in range(h):
        row = bytearray(b"\x00")
        for _ in range(w * 3):
            x = (1103515245 * x + 12345) % 2**31
            row.append(x >> 23)
        rows.append(bytes(row))
    return png(w, h, raw=b"".join(rows))
open("noise.png", "wb").write(noise(640, 480))
whole = png(64, 64)
open("truncated.png", "wb").write(whole[: len(whole) // 2])
head = b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + b"IHDR" + struct.pack(">IIBBBBB", 20000, 20000, 8, 2, 0, 0, 0)
open("claims_huge.png", "wb").write(head + b"\x00" * 64)
open("notimage.png", "wb").write(b"hello, I am text\n")
PYEOF
for wh in 1x1 7x7 640x1 5x480; do
  expect_error "^graspack: error: tiny_$wh.png: the PNG image is ${wh/x/ x } px; images must be 32..8192 px on each side$" "$GP" grasp --image "tiny_$wh.png" --out img.csv
done
expect_error "^graspack: error: tiny_8193x40.png: the PNG image is 8193 x 40 px" "$GP" grasp --image tiny_8193x40.png --out img.csv
expect_error "^graspack: error: truncated.png: a damaged or truncated PNG image" "$GP" grasp --image truncated.png --out img.csv
expect_error "^graspack: error: claims_huge.png: the PNG image is 20000 x 20000 px" "$GP" grasp --image claims_huge.png --out img.csv
expect_error "^graspack: error: notimage.png: not a PNG, JPEG, BMP or TIFF image$" "$GP" grasp --image notimage.png --out img.csv
mkdir -p masks && cp truncated.png masks/m.png
expect_error "^graspack: error: masks/m.png: a damaged or truncated PNG image" "$GP" grasp --objects masks --trials 1 --out img.csv
# The table's region of a photo (--table-roi): a polygon of pixels or a mask image of the photo's size.
"$GP" render --scene box --out photo.png > /dev/null
expect_error "^graspack: error: --table-roi goes with 'image'$" "$GP" grasp --table-roi "0,0 100,0 100,100" --trials 1 --out roi.csv
expect_error "^graspack: error: --table-roi: a region needs at least 3 vertices x,y, got 2$" "$GP" grasp --image photo.png --table-roi "0,0 100,0" --out roi.csv
expect_error "^graspack: error: --table-roi: 'a,0' is not a vertex x,y in pixels$" "$GP" grasp --image photo.png --table-roi "a,0 100,0 100,100" --out roi.csv
expect_error "^graspack: error: --table-roi: vertex 2 (700,0) lies outside the 640 x 480 image$" "$GP" grasp --image photo.png --table-roi "0,0 700,0 100,100" --out roi.csv
expect_error "^graspack: error: --table-roi: the region: edges 2 and 4 cross" "$GP" grasp --image photo.png --table-roi "0,0 200,0 0,100 100,150" --out roi.csv
expect_error "^graspack: error: --table-roi: the table region holds 9 detection cells of 8 px" "$GP" grasp --image photo.png --table-roi "0,0 24,0 24,24 0,24" --out roi.csv
expect_error "^graspack: error: nosuch_mask.png: no such mask file" "$GP" grasp --image photo.png --table-roi nosuch_mask.png --out roi.csv
expect_error "^graspack: error: --table-roi: no table region found: the largest smooth region of one colour covers 0 % of the photo" "$GP" grasp --image noise.png --table-roi auto --out roi.csv
expect_error "^graspack: error: tiny_40x32.png: the mask is 40 x 32 px, the photo 640 x 480$" "$GP" grasp --image photo.png --table-roi tiny_40x32.png --out roi.csv
expect_error "^graspack: error: truncated.png: a damaged or truncated PNG image" "$GP" grasp --image photo.png --table-roi truncated.png --out roi.csv
expect_error "^graspack: error: blank_mask.png: the table region holds 0 detection cells" "$GP" grasp --image photo.png --table-roi blank_mask.png --out roi.csv
# The povray engine: POV-Ray missing or failing, its keys without it, unknown looks.
mkdir -p pcache fakepov
printf '#!/bin/sh\necho "Parse Error: no objects in scene" > fatal.txt\nexit 1\n' > fakepov/povray && chmod +x fakepov/povray
expect_error "^graspack: error: povray: POV-Ray is not on PATH (Debian: apt-get install povray)" env PATH=/nonexistent "$GP" render --scene box --engine povray --render-cache pcache --out pov.png
expect_error "^graspack: error: pcache/[0-9a-f]*.png: POV-Ray failed (exit 1): Parse Error: no objects in scene$" env PATH="$D/fakepov:$PATH" "$GP" render --scene box --engine povray --render-cache pcache --out pov.png
expect_error "^graspack: error: s.csv: cannot create a render folder in the cache: Not a directory$" env PATH="$D/fakepov:$PATH" "$GP" render --scene box --engine povray --render-cache s.csv --out pov.png
expect_error "^graspack: error: povray: POV-Ray is not on PATH" env PATH=/nonexistent "$GP" grasp --engine povray --object box --trials 2 --render-cache pcache --out pov.csv
expect_error "^graspack: error: --material goes with engine = \"povray\"$" "$GP" grasp --material metal --trials 1 --out pov.csv
expect_error "^graspack: error: --material: unknown name 'gold' (known: matte, metal, wood, paper)$" "$GP" grasp --engine povray --material gold --trials 1 --out pov.csv
expect_error "^graspack: error: --table: unknown name 'marble'" "$GP" grasp --engine povray --table marble --trials 1 --out pov.csv
expect_error "^graspack: error: --tilt-deg values must be numbers in 0..45$" "$GP" grasp --engine povray --tilt-deg 60 --trials 1 --out pov.csv
expect_error "^graspack: error: --engine: unknown engine 'blender'" "$GP" grasp --engine blender --trials 1 --out pov.csv
expect_error "^graspack: error: --scene: scene.objects\[0\].material: expected one of matte, metal, wood, paper, chessboard$" "$GP" render --scene '{"objects": [{"shape": "box", "material": "gold"}]}' --out pov.png
expect_error "^graspack: error: --scene: scene.camera.tilt: 2 is outside -1.3..1.3$" "$GP" render --scene '{"camera": {"tilt": 2}, "objects": [{"shape": "box"}]}' --out pov.png
# graspack calibrate: too few boards, no board on the table, a bad pattern, a pose given twice.
mkdir -p twoboards && cp "$SRC/instances/photo/boards/b0.jpg" "$SRC/instances/photo/boards/b1.jpg" twoboards/
expect_error "^graspack: error: --boards: too few boards: a 9 x 6 board found in 2 of 2 photos, at least 3 needed$" "$GP" calibrate --boards twoboards --table "$SRC/instances/photo/table.png" --out cam.json
expect_error "^graspack: error: .*photo.png: no 9 x 6 board found on the table$" "$GP" calibrate --boards "$SRC/instances/photo/boards" --table "$SRC/instances/photo/photo.png" --out cam.json
expect_error "^graspack: error: --inner: '8x6': at least 3 x 3 inner corners, one count odd and one even" "$GP" calibrate --boards twoboards --table photo.png --inner 8x6 --out cam.json
expect_error "^graspack: error: --boards: 's.csv' is not a folder$" "$GP" calibrate --boards s.csv --table photo.png --out cam.json
expect_error "^graspack: error: --camera: camera: give 'yaw' or 'rotation' and 'centre_mm', not both$" "$GP" grasp --image photo.png --camera '{"yaw": 1, "rotation": [[1,0,0],[0,-1,0],[0,0,-1]], "centre_mm": [0,0,500]}' --out cam.csv
expect_error "^graspack: error: --camera: camera.rotation: not a rotation" "$GP" grasp --image photo.png --camera '{"rotation": [[1,0,0],[0,1,0],[0,0,0]], "centre_mm": [0,0,500]}' --out cam.csv
expect_error "^graspack: error: --camera: camera.centre_mm: the camera must be above the table" "$GP" grasp --image photo.png --camera '{"rotation": [[1,0,0],[0,-1,0],[0,0,-1]], "centre_mm": [0,0,-5]}' --out cam.csv
# Readers never block: a FIFO without a writer is refused after GRASPACK_INPUT_TIMEOUT seconds.
mkfifo silent
export GRASPACK_INPUT_TIMEOUT=1
t0=$(date +%s)
expect_error "^graspack: error: silent: no data for 1 s (a FIFO or pipe without a writer?)" "$GP" pack --stream silent
expect_error "^graspack: error: silent: no data for 1 s" "$GP" generate --from silent
expect_error "^graspack: error: silent: no data for 1 s" "$GP" validate --trace silent
expect_error "^graspack: error: silent: no data for 1 s" "$GP" run silent
expect_error "^graspack: error: silent: no data for 1 s" "$GP" render --scene silent --out r.png
expect_error "^graspack: error: silent: no data for 1 s" "$GP" grasp --image silent --out img.csv
expect_error "^graspack: error: silent: no data for 1 s" "$GP" compare silent --factor algorithm
expect_error "^graspack: error: silent: no data for 1 s" "$GP" pack --class BR1 --tray-state silent
[ $(( $(date +%s) - t0 )) -lt 30 ] || fail "the silent FIFO readers took more than 30 s"
GRASPACK_INPUT_TIMEOUT=0 expect_error "^graspack: error: GRASPACK_INPUT_TIMEOUT: '0' is not a number of seconds in 1..86400$" "$GP" pack --stream silent
unset GRASPACK_INPUT_TIMEOUT
# All or nothing: one output that cannot be written leaves no other behind.
if [ -w /dev/full ]; then
  expect_error "^graspack: error: /dev/full: write failed" "$GP" pack --class BR1 --problems 1 --out aon.csv --trace /dev/full
  expect_error "^graspack: error: /dev/full: write failed" "$GP" pack --class BR1 --problems 1 --out aon.csv --svg /dev/full
  expect_error "^graspack: error: /dev/full: write failed" "$GP" render --scene box --out aon.png --truth /dev/full
  # An experiment keeps its journal for --resume, and says so; nothing else is written.
  set +e; "$GP" tidy --objects 3 --scenes 1 --no-timing --out aon_t.csv --summary /dev/full > /dev/null 2> "$L/err"; rc=$?; set -e
  [ $rc -eq 2 ] && [ "$(wc -l < "$L/err")" -eq 1 ] || fail "tidy --summary /dev/full: exit $rc: $(cat "$L/err")"
  grep -q "nothing was written, the finished cells stay in aon_t.csv.journal: run again with --resume" "$L/err" || fail "tidy --summary /dev/full: $(cat "$L/err")"
  [ ! -e aon_t.csv ] && [ ! -e aon_t.meta.json ] && [ -f aon_t.csv.journal ] || fail "tidy --summary /dev/full left outputs: $(ls aon_t*)"
  "$GP" tidy --objects 3 --scenes 1 --no-timing --out aon_t.csv --resume > /dev/null 2>&1
  [ -f aon_t.csv ] && [ -f aon_t_summary.csv ] && [ ! -e aon_t.csv.journal ] || fail "tidy --resume after a failed write: $(ls aon_t*)"
  rm -f aon_t*
  for what in --help --version; do
    set +e; "$GP" $what > /dev/full 2> "$L/err"; rc=$?; set -e
    [ $rc -eq 2 ] && grep -q "standard output: write failed" "$L/err" || fail "graspack $what > /dev/full: exit $rc"
  done
  cases=$((cases + 4))
fi
# regress --update replaces an expected file only with --force (checked before any work).
echo "kind,case,variant,quantity,value" > expected.csv
expect_error "^graspack: error: expected.csv: exists; pass --force to overwrite it$" "$GP" regress --update --expected expected.csv --dir /nonexistent
# Bad values: seeds that would wrap, switches that are not 0/1, NaN, empty lists.
expect_error "^graspack: error: --stream-seed must hold non-negative integers$" "$GP" pack --class BR1 --stream-seed -1
expect_error "^graspack: error: --seed: '18446744073709551616' is not an integer$" "$GP" grasp --seed 18446744073709551616 --trials 1 --out g.csv
expect_error "^graspack: error: --shadow: '2': expected 1 (on) or 0 (off)" "$GP" grasp --shadow 2 --trials 1 --out g.csv
expect_error "^graspack: error: --regrasp: '2': expected 1 (on) or 0 (off)" "$GP" tidy --regrasp 2 --out t.csv
expect_error "^graspack: error: --policy: give at least one name$" "$GP" tidy --policy "" --out t.csv
expect_error "^graspack: error: --illumination: 'nan' is not a finite number" "$GP" model --illumination nan --out m.csv
expect_error "^graspack: error: --bound-seconds: 'nan' is not a finite number" "$GP" pack --class BR1 --knapsack-bound --bound-seconds nan --out kb.csv
expect_error "^graspack: error: --average: 'algorithm' is the factor" "$GP" compare cmp.csv --factor algorithm --average algorithm
expect_error "^graspack: error: --by: 'density' is the metric" "$GP" compare cmp.csv --factor algorithm --by density
printf 'problem,algorithm,density\n1,a,1e308\n1,b,-1e308\n' > huge_metric.csv
expect_error "^graspack: error: huge_metric.csv:2: column 'density': .*out of range" "$GP" compare huge_metric.csv --factor algorithm
mkdir -p holes && printf '0,0\n40,0\n40,40\n0,40\n\n50,10\n60,10\n60,20\n' > holes/plate.csv
expect_error "^graspack: error: holes/plate.csv: object 'plate': hole 1: does not lie inside the outline" "$GP" grasp --objects holes --trials 1 --out g.csv
mkdir -p e400 && printf '1e400,0\n40,0\n40,30\n' > e400/p.csv
expect_error "^graspack: error: e400/p.csv:1: expected x_mm,y_mm, got '1e400,0'" "$GP" grasp --objects e400 --trials 1 --out g.csv
mkdir -p vast && printf '0,0\n900,0\n900,20\n0,20\n' > vast/beam.csv
expect_error "^graspack: error: vast/beam.csv: object 'beam' does not fit the camera's view when turned" "$GP" grasp --objects vast --trials 1 --out g.csv
printf '2\n1 5\n100 100 100\n1\n1 10 1 10 1 10 1 2\n1 7\n100 100 100\n1\n1 20 1 20 1 20 1 3\n' > dup.thpack
expect_error "^graspack: error: dup.thpack:6: problem number 1 again (first on line 2)" "$GP" generate --from dup.thpack --out dup.csv
# Contradicting flags are refused, not a header-only CSV.
expect_error "^graspack: error: policy 'shared' runs in no cell" "$GP" pack --class BR1 --policy shared --split guillotine --out c.csv
expect_error "^graspack: error: jaw axis 'free' runs in no cell" "$GP" pack --class BR1 --jaw-axis free --algorithm maxrects_bssf --out c.csv
# Every refused value names its flag; a user's string never splits the line.
expect_error "^graspack: error: --jaw-mm: 'nan' is not a finite number$" "$GP" pack --class BR1 --jaw-mm nan
expect_error "^graspack: error: --clearance-mm must be a number in 0..1000$" "$GP" pack --class BR1 --clearance-mm -3
expect_error "^graspack: error: --safety-mm must be a number in 0..1000$" "$GP" pack --class BR1 --safety-mm 2000
expect_error "^graspack: error: --margins: margin setting '8/x/1'" "$GP" pack --class BR1 --margins 8/x/1
expect_error "^graspack: error: --algorithm: unknown algorithm 'nosuch'" "$GP" pack --class BR1 --algorithm nosuch
expect_error "^graspack: error: --split: unknown split rule 'diagonal'" "$GP" pack --class BR1 --split diagonal
expect_error "^graspack: error: --objects: no folder 'nosuchdir'$" "$GP" grasp --objects nosuchdir --out g.csv
expect_error "^graspack: error: --errors: unknown error level 'huge'" "$GP" tidy --errors huge --out t.csv
expect_error "^graspack: error: label 'a\\\\nb' may hold only" "$GP" generate --class BR1 --label "$(printf 'a\nb')" --out l.csv
# A damaged shard sidecar is blamed on itself.
printf 'name = "sh"\nkind = "pack"\noutput = "sh.csv"\n[instances]\nclasses = "BR1"\nproblems = "1-4"\n[pack]\nalgorithms = "bestfitDist"\n' > sh.toml
"$GP" run sh.toml --shard 1/2 > /dev/null && "$GP" run sh.toml --shard 2/2 > /dev/null
sed -i 's/"first_cell": [0-9]*/"first_cell": -5/' sh.part-2-of-2.meta.json
expect_error "^graspack: error: sh.part-2-of-2.meta.json: shard.first_cell: expected an integer in 0..4, got -5$" "$GP" merge sh.part-1-of-2.csv sh.part-2-of-2.csv --out sh.csv
# Temporary files are created exclusively: links planted at the old predictable names are never followed.
echo keep > victim.txt
pid=$(sh -c 'echo $$')
for k in $(seq $((pid + 1)) $((pid + 200))); do ln -s victim.txt "planted.csv.tmp.$k.0"; done
"$GP" pack --class BR1 --problems 1 --no-timing --out planted.csv > /dev/null
[ "$(cat victim.txt)" = keep ] || fail "a planted link's target was overwritten"
[ -f planted.csv ] && [ ! -L planted.csv ] || fail "the output is not a regular file"
rm -f planted.csv.tmp.*
(umask 077 && "$GP" pack --class BR1 --problems 1 --no-timing --out private.csv > /dev/null)
[ "$(stat -c %a private.csv)" = 600 ] || fail "an output ignores the umask: $(stat -c %a private.csv)"
[ "$(stat -c %a planted.csv)" = "$(printf '%o' $(( 0666 & ~0$(umask) )))" ] || fail "an output's mode is not 0666 less the umask"
ls -a | grep -q '\.tmp$' && fail "a temporary file was left: $(ls -a | grep '\.tmp$')"
# Every CSV has its own sidecar.
"$GP" pack --class BR1 --problems 1 --out sc.csv --trace sc_t.csv --regions sc_r.csv > /dev/null
for f in sc sc_t sc_r; do [ -f $f.meta.json ] || fail "$f.csv has no sidecar"; done
"$GP" compare cmp2.csv --factor stream_seed --out sc_c.csv > /dev/null
[ -f sc_c.meta.json ] || fail "compare --out has no sidecar"
cases=$((cases + 4))
# Plugins: what the loader refuses names the plugin; nothing is written.
expect_error "^graspack: error: nosuch.so: cannot read the plugin: No such file or directory$" "$GP" --plugin nosuch.so list algorithms
expect_error "^graspack: error: s.csv: not a shared library graspack can load (.*)$" "$GP" --plugin s.csv list algorithms
expect_error "^graspack: error: adir: a plugin must be a shared library file$" "$GP" --plugin adir list algorithms
expect_error "^graspack: error: silent: a plugin must be a shared library file$" "$GP" --plugin=silent list algorithms
if [ -n "$PL" ]; then
  expect_error "test_plugin_no_entry.so: no graspack entry point (define one with GRASPACK_PLUGIN" "$GP" --plugin "$PL/test_plugin_no_entry.so" list algorithms
  expect_error "test_plugin_other_abi.so: built against 'graspack 0.0.1 GNU 9 c++20', this is 'graspack " "$GP" --plugin "$PL/test_plugin_other_abi.so" list algorithms
  expect_error "test_plugin_taken_name.so: the plugin's registration failed: algorithm 'bestfitDist' is already registered (built in)$" "$GP" --plugin "$PL/test_plugin_taken_name.so" list algorithms
  expect_error "copy.so: the plugin's registration failed: algorithm 'left_first' is already registered (by another plugin or program)$" "$GP" --plugin "$PL/test_plugin_left_first.so" --plugin "$(cp "$PL/test_plugin_left_first.so" "$L/copy.so" && echo "$L/copy.so")" list algorithms
fi
printf 'name = "pg"\nkind = "pack"\noutput = "pg.csv"\nplugins = ["nosuch.so"]\n[instances]\nclasses = "BR1"\n[pack]\nalgorithms = "bestfitDist"\n' > pg.toml
expect_error "^graspack: error: pg.toml:4: 'plugins': nosuch.so: cannot read the plugin" "$GP" run pg.toml
sed 's|^plugins = .*|plugins = "x.so"|' pg.toml > pg2.toml
expect_error "^graspack: error: pg2.toml:4: 'plugins' must be an array of shared library paths$" "$GP" run pg2.toml
sed 's|^algorithms = .*|algorithms = "left_first"|; s|^plugins = .*||' pg.toml > pg3.toml
expect_error "^graspack: error: pg3.toml:8: .*unknown algorithm 'left_first'" "$GP" run pg3.toml
expect_error "^graspack: error: what: nope not in {algorithms,objectives,planners,kinds,keys}" "$GP" list nope
expect_error "^graspack: error: --format: xml not in {text,csv,json}" "$GP" list algorithms --format xml
echo "refused: $cases cases"

# Outputs that are not regular files are written in place, never replaced.
"$GP" pack --class BR1 --problems 1 --out /dev/null --force > /dev/null
[ -c /dev/null ] || fail "/dev/null is no longer a character device"
mkfifo fifo
cat fifo > from_fifo.csv &
"$GP" pack --class BR1 --problems 1 --no-timing --out fifo > /dev/null
wait
[ -p fifo ] || fail "the FIFO was replaced"
grep -q "^BR1,1," from_fifo.csv || fail "nothing arrived through the FIFO"
echo old > target.csv
ln -s target.csv link.csv
"$GP" pack --class BR1 --problems 1 --no-timing --out link.csv --force > /dev/null
[ -L link.csv ] || fail "the symbolic link was replaced by a file"
grep -q "^BR1,1," target.csv || fail "the link's target was not written"
ln -s nowhere.csv dangling.csv
expect_error "dangling.csv: is a symbolic link to nothing" "$GP" pack --class BR1 --problems 1 --out dangling.csv --force
# Every CSV has a sidecar with the full command line.
grep -q '"command_line"' p.meta.json || fail "pack's sidecar lacks the command line"
grep -q '"--trace"' p.meta.json || fail "pack's sidecar lacks the flags"
# paper runs no shell: a path with shell syntax stays a path; a failing plot script is a failure.
mkdir plots && printf 'import sys\nsys.exit(3)\n' > plots/plot_paper.py
set +e
"$GP" paper --experiments "$SRC/experiments/paper" --results 'r;touch PWNED;' --instances inst --plots plots --trials 1 --tables 1 --problems 1 > paper.out 2> paper.err
rc=$?
set -e
[ ! -e PWNED ] || fail "a --results path was run by a shell"
[ -f 'r;touch PWNED;/SUMMARY.md' ] || fail "paper did not write into the folder named by --results"
[ $rc -eq 1 ] || fail "a failing plot script gave exit $rc (want 1)"
grep -q "plot_paper.py failed (exit 3)" paper.err || fail "paper did not report the failing plot script: $(cat paper.err)"
cases=$((cases + 7))
# Child processes take paths, never options: a --plots folder named like python's -c stays a folder.
evil='-cimport pathlib;pathlib.Path("PWNED").touch()#'
mkdir -- "$evil" && printf 'import sys, pathlib\npathlib.Path(sys.argv[2], "ran").write_text("ok")\n' > "$evil/plot_paper.py"
if "$PY" -c "import matplotlib" 2> /dev/null; then
  "$GP" paper --experiments "$SRC/experiments/paper" --results r2 --instances inst2 "--plots=$evil" --trials 1 --tables 1 --problems 1 > /dev/null 2>&1
  [ ! -e PWNED ] || fail "a --plots folder named like an option was run as python code"
  [ -f "$evil/ran" ] || fail "the plot script in a folder named like an option did not run"
  cases=$((cases + 1))
fi
# A plugin that throws (or scores NaN) inside a cell: failed rows that say why, the others written, exit 1.
if [ -n "$PL" ]; then
  printf 'name = "pt"\nkind = "pack"\noutput = "pt.csv"\nplugins = ["%s"]\n[instances]\nclasses = "BR1"\nproblems = "1-2"\n[pack]\nalgorithms = ["bestfitDist", "throws_on_wide", "nan_score", "left_first"]\nplugins_note = 1\n' "$PL/test_plugin_throws.so" > pt.toml
  sed -i 's|^plugins = \["\(.*\)"\]|plugins = ["\1", "'"$PL"'/test_plugin_left_first.so"]|; /^plugins_note/d' pt.toml
  set +e; "$GP" run pt.toml > pt.out 2> pt.err; rc=$?; set -e
  [ $rc -eq 1 ] || fail "a run with a throwing plugin gave exit $rc (want 1): $(cat pt.err)"
  [ "$(grep -c ',bestfitDist,.*,ok,$' pt.csv)" = 2 ] || fail "the built-in's rows of a run with a throwing plugin: $(cat pt.csv)"
  [ "$(grep -c ',left_first,.*,ok,$' pt.csv)" = 2 ] || fail "the good plugin's rows: $(cat pt.csv)"
  grep -q ',throws_on_wide,.*,failed,this objective does not take boxes wider than 100 mm$' pt.csv || fail "no failed row naming the plugin's error: $(cat pt.csv)"
  grep -q ",nan_score,.*,failed,\"objective 'nan_score' gave nan for the box (" pt.csv || fail "no failed row for the NaN score: $(cat pt.csv)"
  grep -q '"origin": ".*test_plugin_left_first.so"' pt.meta.json || fail "the sidecar does not name the plugin: $(cat pt.meta.json)"
  cases=$((cases + 1))
fi
# The ground truth render writes reads back as its scene: the same image, byte for byte.
"$GP" render --scene '{"seed": 3, "objects": [{"shape": "box", "x_mm": 20, "theta": 0.4}, {"shape": "rattle", "x_mm": -80, "colour": [10, 200, 30]}]}' --out rt1.png > /dev/null
"$GP" render --scene rt1.json --out rt2.png > /dev/null
cmp -s rt1.png rt2.png || fail "a scene read back from its ground truth renders differently"
# A scene of one's own as a grasp experiment; an object set as a comma list.
printf 'name = "own"\nkind = "grasp"\noutput = "own.csv"\n[grasp]\nscene = "rt1.json"\ntrials = 2\ntiming = false\njaw_length_mm = 15\n' > own.toml
"$GP" run own.toml > /dev/null
[ "$(cut -d, -f3 own.csv | sort | uniq -c | awk '$2=="rt1"{print $1}')" = 2 ] || fail "the scene experiment did not run 2 trials of rt1: $(cat own.csv)"
"$GP" grasp --object box,rattle --trials 1 --no-timing --out set.csv > /dev/null
[ "$(tail -n +2 set.csv | cut -d, -f2 | tr '\n' ' ')" = "box rattle " ] || fail "object set: $(cat set.csv)"
(cd exp && "$GP" run p.toml > /dev/null)
[ "$(tail -n +2 exp/own_pack.csv | cut -d, -f2,3,13,14)" = "items,1,2,2" ] || fail "own stream experiment: $(cat exp/own_pack.csv)"
# The docs say how many cases run here; a new case updates them.
grep -q "tests/cli_misuse.sh\` runs $cases cases" "$SRC/docs/cli.md" || fail "docs/cli.md does not say that tests/cli_misuse.sh runs $cases cases"
echo "misuse test passed: $cases cases"
