#!/usr/bin/env bash
# `turf consistency` end to end (issue 12 item 5), small: one start, two seeds, 4 s. The report is
# written with one row per condition (ideal, each realism switch, all_on, via_bus), a verdict
# sentence, the JSON and the overlay figure; a second run into another directory writes the same
# consistency.md byte for byte; an unknown planner and a bad seed list are refused with exit 2.
#   tests/cli/consistency_test.sh TURF_BINARY SOURCE_DIR
set -uo pipefail
turf="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fails=0
ok() { echo "ok   $*"; }
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
conditions=(ideal foot_error turn_slip camera_latency servo_delay shading camera_noise exposure lens
  motion_blur all_on via_bus)
args=("$src/scenarios/slalom.yaml" --planner potential_field --seeds 1-2 --start left --duration 4 --jobs 2)

"$turf" consistency "${args[@]}" --out "$work/a" >"$work/a.out" 2>"$work/a.err"
rc=$?
md="$work/a/consistency.md"
if [[ $rc -eq 0 && -s "$md" && -s "$work/a/consistency.json" && -s "$work/a/paths_slalom_left.png" ]]; then
  ok "report, JSON and figure written"
else
  fail "rc=$rc: $(tail -3 "$work/a.err")"
fi
rows=$(($(wc -l < "$work/a/episodes.csv") - 1))
[[ $rows -eq $((2 * ${#conditions[@]})) ]] && ok "$rows episodes (${#conditions[@]} conditions x 2 seeds)" ||
  fail "episodes.csv has $rows rows"
for c in "${conditions[@]}"; do
  if grep -q "^| $c | 2 | " "$md"; then ok "row for $c"; else fail "no row for $c in consistency.md"; fi
done
grep -q '^## Start `left`' "$md" && ok "section for start left" || fail "no start section"
grep -Eq '^(Holds|Does not hold): ' "$md" && ok "verdict sentence" || fail "no verdict sentence"
n_json=$(grep -c '"condition":' "$work/a/consistency.json")
[[ $n_json -eq ${#conditions[@]} ]] && ok "$n_json JSON rows" || fail "consistency.json has $n_json rows"

"$turf" consistency "${args[@]}" --out "$work/b" >/dev/null 2>&1
cmp -s "$md" "$work/b/consistency.md" && ok "same report on a second run" ||
  fail "consistency.md differs between two runs: $(diff "$md" "$work/b/consistency.md" | head -5)"

"$turf" consistency --planner teleport --seeds 1-2 --out "$work/c" >/dev/null 2>"$work/c.err"
[[ $? -eq 2 ]] && grep -q "teleport" "$work/c.err" && ok "unknown planner refused (exit 2)" ||
  fail "unknown planner: $(cat "$work/c.err")"
"$turf" consistency --seeds 1-x --out "$work/d" >/dev/null 2>"$work/d.err"
[[ $? -eq 2 ]] && grep -q -- "--seeds" "$work/d.err" && ok "bad --seeds refused (exit 2)" ||
  fail "bad seeds: $(cat "$work/d.err")"

if (( fails )); then echo "$fails check(s) failed"; exit 1; fi
echo "turf consistency: all checks passed"
