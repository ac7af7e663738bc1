#!/usr/bin/env bash
# --shard K/N + graspack merge give exactly the CSV of an unsharded run, for
# every experiment kind, whatever the thread count; bad shard sets are refused.
set -euo pipefail
GP=$1
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cat > "$D/pack.toml" <<'TOML'
name = "shard_pack"
kind = "pack"
output = "pack.csv"
[instances]
classes = "BR1,BR7"
problems = "1-7"
[pack]
algorithms = "all"
margins = ["none", "gripper"]
reference = true
validate = true
TOML
cat > "$D/grasp.toml" <<'TOML'
name = "shard_grasp"
kind = "grasp"
output = "grasp.csv"
[grasp]
objects = "paper"
trials = 2
timing = false
TOML
cat > "$D/tidy.toml" <<'TOML'
name = "shard_tidy"
kind = "tidy"
output = "tidy.csv"
[tidy]
objects = "3-6"
scenes = 2
errors = ["none", "low"]
timing = false
TOML
cd "$D"
for kind in pack grasp tidy; do
  "$GP" run $kind.toml --jobs 1 > /dev/null
  for k in 3 1 2; do "$GP" run $kind.toml --shard $k/3 --jobs 2 > /dev/null; done
  "$GP" merge $kind.part-*-of-3.csv --out merged_$kind.csv > /dev/null
  cmp $kind.csv merged_$kind.csv || fail "$kind: merged shards differ from the unsharded run"
done
cmp tidy_summary.csv merged_tidy_summary.csv || fail "tidy: merged summaries differ"

expect_error() {  # expect_error PATTERN CMD...: exit 2 and one line naming the problem
  local pat=$1; shift
  set +e; "$@" > out.txt 2> err.txt; local rc=$?; set -e
  [ $rc -eq 2 ] || fail "exit $rc (want 2) from: $*"
  [ "$(wc -l < err.txt)" -eq 1 ] || fail "want one error line from: $*: $(cat err.txt)"
  grep -q -- "$pat" err.txt || fail "error of '$*' lacks '$pat': $(cat err.txt)"
}
expect_error "shards 2 of 3 are missing" "$GP" merge pack.part-1-of-3.csv pack.part-3-of-3.csv --out x.csv
expect_error "given twice" "$GP" merge pack.part-1-of-3.csv pack.part-1-of-3.csv pack.part-2-of-3.csv --out x.csv
expect_error "shard of another run" "$GP" merge pack.part-1-of-3.csv grasp.part-2-of-3.csv grasp.part-3-of-3.csv --out x.csv
expect_error "exists; pass --force" "$GP" merge pack.part-*-of-3.csv --out merged_pack.csv
expect_error "K counts from 1" "$GP" run pack.toml --shard 0/3
expect_error "K counts from 1" "$GP" run pack.toml --shard 4/3
expect_error "expected K/N" "$GP" run pack.toml --shard 2of3
# Limits: no definition may ask for unbounded work or memory.
seeds=$(seq -s, 0 100)
sed "s/^problems = \"1-7\"/problems = \"1-7\"\nstream_seeds = [$seeds]/" pack.toml > seeds.toml
expect_error "seeds.toml:.*at most 100" "$GP" run seeds.toml
sed 's/trials = 2/trials = 1000000/' grasp.toml > huge.toml
expect_error "huge.toml:4: experiment shard_grasp has 6000000 cells" "$GP" run huge.toml
expect_error "trials" "$GP" grasp --trials 2000000
# A shard with a row deleted is refused: its sidecar records how many rows it wrote.
cp pack.part-2-of-3.csv keep.csv
sed -i '3d' pack.part-2-of-3.csv
expect_error "pack.part-2-of-3.csv: has .* rows but its sidecar pack.part-2-of-3.meta.json records" "$GP" merge pack.part-*-of-3.csv --out z.csv
mv keep.csv pack.part-2-of-3.csv
expect_error "--out is the shard 1/3 being merged" "$GP" merge pack.part-*-of-3.csv --out pack.part-1-of-3.csv --force
rm pack.part-2-of-3.meta.json
expect_error "pack.part-2-of-3.meta.json" "$GP" merge pack.part-*-of-3.csv --out y.csv
[ -e x.csv ] || [ -e y.csv ] || [ -e z.csv ] && fail "a refused merge wrote output"
echo "shard test passed"
