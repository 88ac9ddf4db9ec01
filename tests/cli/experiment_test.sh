#!/usr/bin/env bash
# `turf experiment` end to end (issue 11): an experiment file runs on two workers and writes every
# output; Ctrl-C (SIGINT) stops it with exit 130 and the same command resumes to an episodes.csv
# equal to an uninterrupted run's; a changed experiment with the same --out and an unknown key
# are refused (exit 2), and so is an episodes.csv of an older format; 3 shards joined by
# `turf experiment merge DIR` (and the --merge alias) equal one run; Debian's
# ompl_benchmark_statistics (package ompl-demos) turns ompl_benchmark.log into a database that
# sqlite3 reads. Runs are compared on the reproducible columns of episodes.csv (all but the last
# two, replan_wall_median_ms and replan_wall_max_ms, which are wall-clock measurements).
#   tests/cli/experiment_test.sh TURF_BINARY SOURCE_DIR
set -uo pipefail
turf="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fails=0
ok() { echo "ok   $*"; }
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
# the reproducible part of an episodes.csv: every column but the two wall-clock ones at the end
repro() { cut -d, -f1-20 "$1"; }
same_repro() { cmp -s <(repro "$1") <(repro "$2"); }

cat > "$work/ab.yaml" <<YAML
name: cli_ab
scenarios: [$src/scenarios/slalom.yaml]
starts: [left, right]
seeds: "1-3"
duration_s: 4
arms:
  - {name: g, planner: go_to_goal}
  - {name: pf, planner: potential_field, planner_params: {repulsion_range_m: 0.3}}
YAML
n_eps=12

# 1. uninterrupted, two workers
"$turf" experiment "$work/ab.yaml" --jobs 2 --out "$work/full" >"$work/full.out" 2>"$work/full.err"
rc=$?
rows=$(($(wc -l < "$work/full/episodes.csv") - 1))
if [[ $rc -eq 0 && $rows -eq $n_eps ]] && grep -q McNemar "$work/full/summary.md" &&
   [[ -s "$work/full/summary.json" && -s "$work/full/boxplots.png" && -s "$work/full/paths_slalom_left.png" && -s "$work/full/paths_slalom_right.png" ]]; then
  ok "experiment file on 2 workers: $rows episodes, summary.md/json, paths PNGs"
else
  fail "experiment run: rc=$rc rows=$rows $(tail -3 "$work/full.err")"
fi

# 1b. the new columns: mean clearance, time stuck, replans, replan wall times (ms)
header="$(head -1 "$work/full/episodes.csv")"
want="arm,planner,scenario,start,seed,outcome,time_to_goal_s,path_length_m,min_clearance_m,mean_clearance_m,contacts,time_stuck_s,sim_time_s,camera_frames,barn_score,replans,behaviour,ball_to_goal_m,ball_post_contacts,layout,replan_wall_median_ms,replan_wall_max_ms"
bad_rows=$(awk -F, 'NR > 1 && !(NF == 22 && $10 ~ /^-?[0-9]+\.[0-9][0-9][0-9][0-9]$/ && $10 + 0 >= $9 + 0 &&
  $12 ~ /^[0-9]+\.[0-9][0-9][0-9]$/ && $16 > 0 && $17 == "navigate" && $18 == "" && $19 == 0 && $20 == "" &&
  $21 ~ /^[0-9]+\.[0-9][0-9][0-9][0-9]$/ && $22 + 0 >= $21 + 0)' "$work/full/episodes.csv" | wc -l)
if [[ "$header" == "$want" && $bad_rows -eq 0 ]] &&
   grep -q "median mean clearance m (95% CI)" "$work/full/summary.md" &&
   grep -q '"bootstrap95"' "$work/full/summary.json"; then
  ok "episodes.csv has mean clearance, time stuck and replan times; summary has bootstrap intervals"
else
  fail "new columns: header='$header' bad rows=$bad_rows"
fi

# 2. interrupted by SIGINT after at least 3 episodes, then resumed with one worker
"$turf" experiment "$work/ab.yaml" --jobs 2 --out "$work/part" >/dev/null 2>"$work/part.err" &
pid=$!
for _ in $(seq 1 3000); do
  [[ -f "$work/part/episodes.csv" ]] && (( $(wc -l < "$work/part/episodes.csv") >= 4 )) && break
  sleep 0.01
done
kill -s INT "$pid"
wait "$pid"; rc=$?
got=$(($(wc -l < "$work/part/episodes.csv") - 1))
if [[ $rc -eq 130 && $got -lt $n_eps && -z "$(find "$work/part" -name '*.tmp.*')" ]]; then
  ok "SIGINT stops cleanly (exit 130) with $got of $n_eps episodes kept"
else
  fail "SIGINT: rc=$rc kept=$got $(tail -2 "$work/part.err")"
fi
"$turf" experiment "$work/ab.yaml" --jobs 1 --out "$work/part" >/dev/null 2>"$work/resume.err"
rc=$?
if [[ $rc -eq 0 ]] && same_repro "$work/part/episodes.csv" "$work/full/episodes.csv"; then
  ok "resume runs only the missing episodes; episodes.csv equals the uninterrupted run's"
else
  fail "resume: rc=$rc $(tail -2 "$work/resume.err"); $(diff <(repro "$work/part/episodes.csv") <(repro "$work/full/episodes.csv") | head -5)"
fi

# 3. a changed experiment in the same directory, and an unknown key, are refused
err="$("$turf" experiment "$work/ab.yaml" --seeds 1-4 --out "$work/full" 2>&1 >/dev/null)"; rc=$?
if [[ $rc -eq 2 && "$err" == *"different experiment"* ]]; then ok "changed experiment refused: $err"; else fail "changed experiment: rc=$rc $err"; fi
sed 's/^seeds:/sedes:/' "$work/ab.yaml" > "$work/typo.yaml"
err="$("$turf" experiment "$work/typo.yaml" --out "$work/typo" 2>&1 >/dev/null)"; rc=$?
if [[ $rc -eq 2 && "$err" == *"typo.yaml:4:1"* && "$err" == *"sedes"* ]]; then ok "unknown key refused: $err"; else fail "unknown key: rc=$rc $err"; fi
# a results directory of this experiment whose episodes.csv has the older 13-column format
mkdir -p "$work/old"
cp "$work/full/experiment.fingerprint" "$work/old/"
echo "arm,planner,scenario,start,seed,outcome,time_to_goal_s,path_length_m,min_clearance_m,contacts,sim_time_s,camera_frames,barn_score" > "$work/old/episodes.csv"
err="$("$turf" experiment "$work/ab.yaml" --out "$work/old" 2>&1 >/dev/null)"; rc=$?
if [[ $rc -eq 2 && "$err" == *"not an episodes.csv of this turf version"* ]]; then ok "older episodes.csv format refused, not mixed"; else fail "old format: rc=$rc $err"; fi

# 4. sharded (a job array's tasks, run here one after the other) and joined by `experiment merge
# DIR` (the experiment is rebuilt from DIR/experiment.args): the same episodes.csv
cp "$work/ab.yaml" "$work/ab_sh.yaml"
shard_ok=1
for k in 2 0 1; do
  "$turf" experiment "$work/ab_sh.yaml" --jobs 1 --shards 3 --shard $k --out "$work/sharded" >/dev/null 2>>"$work/shard.err" || shard_ok=0
done
"$turf" experiment merge "$work/sharded" >"$work/merge.out" 2>>"$work/shard.err" || shard_ok=0
if (( shard_ok )) && same_repro "$work/sharded/episodes.csv" "$work/full/episodes.csv" &&
   [[ -s "$work/sharded/summary.md" && -s "$work/sharded/summary.json" && -s "$work/sharded/boxplots.png" &&
      -s "$work/sharded/ompl_benchmark.log" && -s "$work/sharded/paths_slalom_left.png" ]] &&
   grep -q "^| pf | potential_field |" "$work/merge.out"; then
  ok "3 shards + experiment merge DIR: episodes.csv equals the single run's, every report written"
else
  fail "shards + merge DIR: $(tail -3 "$work/shard.err")"
fi
# the --merge alias (experiment given again) gives the same result
cp "$work/sharded/episodes.csv" "$work/merged_dir.csv"
if "$turf" experiment "$work/ab_sh.yaml" --merge --out "$work/sharded" >/dev/null 2>>"$work/shard.err" &&
   cmp -s "$work/sharded/episodes.csv" "$work/merged_dir.csv"; then
  ok "--merge alias: the same episodes.csv"
else
  fail "--merge alias: $(tail -2 "$work/shard.err")"
fi
# merge refuses a directory without shards, and an experiment file changed since the shards ran
err="$("$turf" experiment merge "$work/full" 2>&1 >/dev/null)"; rc=$?
if [[ $rc -eq 2 && "$err" == *"no shard_K_of_N"* ]]; then ok "merge of a directory without shards refused: $err"; else fail "merge without shards: rc=$rc $err"; fi
sed -i 's/^seeds: "1-3"/seeds: "1-4"/' "$work/ab_sh.yaml"
err="$("$turf" experiment merge "$work/sharded" 2>&1 >/dev/null)"; rc=$?
if [[ $rc -eq 2 && "$err" == *"experiment.args"* && "$err" == *"changed since"* ]]; then ok "merge after the experiment file changed refused"; else fail "merge of a changed experiment: rc=$rc $err"; fi

# 5. OMPL's benchmark log through Debian's parser into SQLite
if ! command -v ompl_benchmark_statistics >/dev/null; then
  fail "ompl_benchmark_statistics missing (package ompl-demos; run scripts/setup.sh)"
else
  ompl_benchmark_statistics "$work/full/ompl_benchmark.log" -d "$work/bench.db" >"$work/obs.out" 2>&1; rc=$?
  runs=$(sqlite3 "$work/bench.db" 'select count(*) from runs' 2>/dev/null)
  planners=$(sqlite3 "$work/bench.db" 'select count(*) from plannerConfigs' 2>/dev/null)
  best=$(sqlite3 "$work/bench.db" 'select count(*) from bestPlannerConfigs' 2>/dev/null)
  if [[ $rc -eq 0 && "$runs" == "$n_eps" && "$planners" == 2 && "$best" == 2 ]]; then
    ok "ompl_benchmark_statistics: $runs runs, $planners planner configs, views readable"
  else
    fail "ompl_benchmark_statistics: rc=$rc runs=$runs planners=$planners best=$best $(tail -3 "$work/obs.out")"
  fi
fi

if (( fails )); then echo "$fails case(s) failed"; exit 1; fi
echo "all experiment cases passed"
