#!/usr/bin/env bash
# A run killed with SIGKILL midway leaves no output file, only its journal;
# --resume finishes it without redoing journalled cells, and the CSV equals an
# uninterrupted run's byte for byte. Existing outputs need --force.
set -euo pipefail
GP=$1
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT
cat > "$D/e.toml" <<'TOML'
name = "resume_test"
kind = "pack"
output = "never_used.csv"
[instances]
classes = "BR1-BR7"
problems = "1-100"
[pack]
algorithms = "paper"
margins = ["none", "gripper", "8/2/1", "1/1/1"]
validate = true
TOML
fail() { echo "FAIL: $*" >&2; exit 1; }

"$GP" run "$D/e.toml" --out "$D/full.csv" --jobs 2 > /dev/null

"$GP" run "$D/e.toml" --out "$D/r.csv" --jobs 2 > /dev/null 2>&1 &
pid=$!
# 8,400 cells: killed after 300 of them, the run is frozen (SIGSTOP) the
# moment the journal shows them, so even a fast machine cannot finish first.
for _ in $(seq 1 3000); do  # up to a minute (sanitizer builds are slow)
  n=$(grep -c '^E ' "$D/r.csv.journal" 2>/dev/null || true)
  if [ "${n:-0}" -ge 300 ]; then
    kill -STOP "$pid" 2>/dev/null || true
    break
  fi
  sleep 0.01
done
kill -9 "$pid" 2>/dev/null || fail "the run ended before it could be killed; make the experiment bigger"
wait "$pid" 2>/dev/null || true
[ -e "$D/r.csv" ] && fail "a killed run left an output file"
[ -e "$D/r.csv.journal" ] || fail "no journal after the kill"
# A record torn by the kill (simulated: a kill can also land between records).
printf 'R 4100 2\n0 resume_test,BR1,torn' >> "$D/r.csv.journal"

# Without --resume or --force the journal is not thrown away.
if "$GP" run "$D/e.toml" --out "$D/r.csv" > "$D/err.txt" 2>&1; then fail "ran over a journal without --resume"; fi
grep -q "pass --resume to continue it or --force" "$D/err.txt" || fail "unclear error: $(cat "$D/err.txt")"

"$GP" run "$D/e.toml" --out "$D/r.csv" --resume --jobs 1 > "$D/log.txt" 2>&1 || fail "resume failed: $(cat "$D/log.txt")"
line=$(grep "resuming from" "$D/log.txt") || fail "no resume line: $(cat "$D/log.txt")"
done_cells=$(sed -E 's/.*: ([0-9]+) of ([0-9]+) cells already done.*/\1/' <<< "$line")
total=$(sed -E 's/.*: ([0-9]+) of ([0-9]+) cells already done.*/\2/' <<< "$line")
[ "$done_cells" -ge 1 ] && [ "$done_cells" -lt "$total" ] || fail "resumed $done_cells of $total cells"
grep -q "dropped a torn record" <<< "$line" || fail "torn record not reported: $line"
grep -q "($done_cells resumed)" "$D/log.txt" || fail "summary does not count resumed cells"
cmp "$D/full.csv" "$D/r.csv" || fail "resumed CSV differs from the uninterrupted run"
[ -e "$D/r.csv.journal" ] && fail "journal left behind after success"

# A finished result is not replaced without --force, and stays intact.
before=$(md5sum < "$D/r.csv")
if "$GP" run "$D/e.toml" --out "$D/r.csv" > "$D/err.txt" 2>&1; then fail "overwrote without --force"; fi
grep -q "r.csv: exists; pass --force to overwrite it" "$D/err.txt" || fail "unclear error: $(cat "$D/err.txt")"
[ "$(md5sum < "$D/r.csv")" = "$before" ] || fail "refused run changed the output"
"$GP" run "$D/e.toml" --out "$D/r.csv" --force --jobs 1 > /dev/null || fail "--force did not overwrite"
cmp "$D/full.csv" "$D/r.csv" || fail "forced rerun differs"
echo "resume test passed: killed after $done_cells of $total cells"
