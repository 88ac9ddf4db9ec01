#!/usr/bin/env bash
# Bad input at the command line (issue 7 item 4): every case exits 2 within a second, before any
# simulation, with a message naming the file:line and key or the flag. And a run stopped by a
# signal (item 5) exits 130 / 143 leaving complete files only.
#   tests/cli/bad_input_test.sh TURF_BINARY
set -uo pipefail
turf="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fails=0

# Process start-up (loading ~250 shared libraries: OpenCV, Mesa, Bullet) is not the refusal's
# cost: measure it once (best of 3 runs of --help) and hold each refusal to 1 s beyond it.
startup_ms=100000
for _ in 1 2 3; do
  s0=$(date +%s%N); "$turf" --help >/dev/null 2>&1; s1=$(date +%s%N)
  t=$(( (s1 - s0) / 1000000 )); (( t < startup_ms )) && startup_ms=$t
done
echo "process start-up (turf --help, best of 3): ${startup_ms} ms"

# expect_refusal NAME NEEDLE... -- ARGS...: exit 2, under 1 s, stderr holds every NEEDLE
expect_refusal() {
  local name="$1"; shift
  local needles=()
  while [[ "$1" != "--" ]]; do needles+=("$1"); shift; done
  shift
  local start end rc err
  start=$(date +%s%N)
  err="$("$turf" "$@" 2>&1 >/dev/null)"; rc=$?
  end=$(date +%s%N)
  local ms=$(( (end - start) / 1000000 ))
  local ok=1
  [[ $rc -eq 2 ]] || ok=0
  (( ms - startup_ms < 1000 )) || ok=0
  for n in "${needles[@]}"; do [[ "$err" == *"$n"* ]] || ok=0; done
  if (( ok )); then
    printf 'ok   %-34s %4d ms  %s\n' "$name" "$ms" "$err"
  else
    printf 'FAIL %-34s rc=%d %d ms: %s\n' "$name" "$rc" "$ms" "$err"
    fails=$((fails + 1))
  fi
}

minimal='name: t
goal: [3, 0]
starts:
  a: {at: [0, 0]}
'
printf '%s' "$minimal" > "$work/ok.yaml"
printf '%sagent:\n  planner: potential_field\n  planner: go_to_goal\n' "$minimal" > "$work/dup_key.yaml"
printf 'name: t\ngoal: [3, 0]\nstarts:\n  a: {at: [0, 0]}\n  a: {at: [1, 0]}\n' > "$work/dup_start.yaml"
printf 'name: t\ngoal: [10000, 0]\nstarts:\n  a: {at: [0, 0]}\n' > "$work/far_goal.yaml"
printf '%sposts:\n  - {at: [0, -40]}\n' "$minimal" > "$work/far_post.yaml"
{ printf '%sposts:\n' "$minimal"; for i in $(seq 1 30000); do printf '  - {at: [1, 0]}\n'; done; } > "$work/many_posts.yaml"
{ printf '%sposts:\n' "$minimal"; for i in $(seq 1 600); do printf '  - {at: [1, 0]}\n'; done; } > "$work/posts_600.yaml"
{ printf '%sdescription: "' "$minimal"; head -c 2000000 /dev/zero | tr '\0' x; printf '"\n'; } > "$work/huge.yaml"
printf '%sagent:\n  planner: potential_field\n  planner_params: {repulsion_range_m: -1}\n' "$minimal" > "$work/neg_range.yaml"
head -c 1000 /dev/zero > "$work/short.lut"
printf '%sagent:\n  vision: {lut: short.lut}\n' "$minimal" > "$work/bad_lut.yaml"
printf '%sepisode:\n  duration_s: 1e9\n' "$minimal" > "$work/long.yaml"
printf '%sfidelity: dynamic\ndynamics: {mass_scale: -2}\n' "$minimal" > "$work/neg_mass.yaml"
printf '%scamera: fisheye\n' "$minimal" > "$work/cam_preset.yaml"
printf '%scamera:\n  preset: realistic\n  noise_std: 50\n' "$minimal" > "$work/cam_noise.yaml"
printf '%scamera:\n  exposure_std: -0.1\n' "$minimal" > "$work/cam_exposure.yaml"
printf '%scamera:\n  flare: 0.2\n' "$minimal" > "$work/cam_key.yaml"
printf '%scamera:\n  distortion_k1: -0.9\n' "$minimal" > "$work/cam_k1.yaml"
printf '%sbehaviour: dribble\n' "$minimal" > "$work/dribble_no_ball.yaml"
printf 'name: t\ngoal: [3, 0]\nstarts:\n  a: {at: [0, 0], ball: [0.3, 0, 1]}\nball: {at: [0.3, 0]}\n' > "$work/start_ball.yaml"
printf '%swalk_realism: {foot_length_std_m: 0.5}\n' "$minimal" > "$work/foot_std.yaml"
printf '%swalk_realism: {foot_lenght_std_m: 0.01}\n' "$minimal" > "$work/foot_typo.yaml"
printf '%swalk_realism: sloppy\n' "$minimal" > "$work/realism_name.yaml"
printf '%swalk_realism: {turn_slip: 1.5}\n' "$minimal" > "$work/slip.yaml"
printf '%slatency: {camera_ticks: -1}\n' "$minimal" > "$work/neg_ticks.yaml"
printf '%slatency: {servo_delay_s: -0.01}\n' "$minimal" > "$work/neg_delay.yaml"
printf '%slatency: {camera_tick: 2}\n' "$minimal" > "$work/latency_typo.yaml"
hdr='t_s,x_m,y_m,heading_rad,odom_x_m,odom_y_m,odom_heading_rad'
printf '%s\n0,0,0,0,0,0,0\n1,1,0,0,1,0,0\n' "$hdr" > "$work/log_a.csv"
printf '%s\n5,0,0,0,0,0,0\n6,1,0,0,1,0,0\n' "$hdr" > "$work/log_late.csv"
printf '%s\n1,0,0,0,0,0,0\n0.5,1,0,0,1,0,0\n2,1,0,0,1,0,0\n' "$hdr" > "$work/log_unsorted.csv"
printf 't_s,x_m,y_m,heading_rad\n0,0,0,0\n1,1,0,0\n' > "$work/log_no_odom.csv"
touch "$work/a_file"

expect_refusal "duplicate key"            "dup_key.yaml:7:" "duplicate key 'agent.planner'" -- run "$work/dup_key.yaml"
expect_refusal "duplicate start name"     "dup_start.yaml:5:" "duplicate key 'starts.a'" -- run "$work/dup_start.yaml"
expect_refusal "goal 10 km away"          "far_goal.yaml:2:" "key 'goal'" "off the field" -- run "$work/far_goal.yaml"
expect_refusal "post off the field"       "far_post.yaml:6:" "posts[0].at" -- run "$work/far_post.yaml"
expect_refusal "30000 posts (480 kB)"     "many_posts.yaml" "-byte limit" -- run "$work/many_posts.yaml"
expect_refusal "600 posts"                "posts_600.yaml:6:" "too many posts" -- run "$work/posts_600.yaml"
expect_refusal "2 MB scenario"            "huge.yaml" "larger than the 262144-byte limit" -- run "$work/huge.yaml"
expect_refusal "scenario is a directory"  "$work" "is a directory" -- run "$work"
expect_refusal "missing scenario"         "$work/none.yaml" "cannot open" -- run "$work/none.yaml"
expect_refusal "planner param -1 (flag)"  "--planner-param" "repulsion_range_m" "out of range" -- run --planner potential_field --planner-param repulsion_range_m=-1
expect_refusal "planner param nan (flag)" "--planner-param" "repulsion_range_m" "finite number" -- run --planner potential_field --planner-param repulsion_range_m=nan
expect_refusal "planner param 1e300"      "--planner-param" "out of range" -- run --planner potential_field --planner-param repulsion_range_m=1e300
expect_refusal "planner param in YAML"    "neg_range.yaml:7:" "agent.planner_params.repulsion_range_m" -- run "$work/neg_range.yaml"
expect_refusal "unknown planner param"    "--planner-param" "repulsion_rnage_m" "repulsion_range_m" -- run --planner potential_field --planner-param repulsion_rnage_m=0.3
expect_refusal "unknown planner"          "unknown planner 'teleport'" "go_to_goal" -- run --planner teleport
expect_refusal "seed -1"                  "--seed" "'-1'" -- run --seed -1
expect_refusal "seed 2^66"                "--seed" "99999999999999999999" -- run --seed 99999999999999999999
expect_refusal "seed list"                "--seeds" -- experiment --seeds 1-x
expect_refusal "--out is a file"          "--out" "not a directory" -- run --out "$work/a_file"
expect_refusal "--out under /proc"        "--out" "/proc/turf-out" -- run --out /proc/turf-out
expect_refusal "--out of an experiment"   "--out" -- experiment --seeds 1-3 --out "$work/a_file"
expect_refusal "colour table wrong size"  "bad_lut.yaml:6:" "agent.vision.lut" "262144" -- run "$work/bad_lut.yaml"
expect_refusal "--lut wrong size"         "short.lut" "262144" -- run --lut "$work/short.lut"
expect_refusal "lut info wrong size"      "short.lut" -- lut info "$work/short.lut"
expect_refusal "--duration nan"           "--duration" "finite" -- run --duration nan
expect_refusal "--duration 1e9"           "--duration" "[0.1, 3600] s" -- run --duration 1e9
expect_refusal "duration 1e9 in YAML"     "long.yaml:6:" "episode.duration_s" "[0.1, 3600] s" -- run "$work/long.yaml"
expect_refusal "--fidelity unknown"       "--fidelity" "unknown tier 'wobbly'" -- run --fidelity wobbly
expect_refusal "--behaviour unknown"      "--behaviour" "unknown behaviour 'juggle'" -- run --behaviour juggle
expect_refusal "--behaviour without ball" "needs a ball" -- run --behaviour dribble
expect_refusal "dribble without a ball"   "dribble_no_ball.yaml:5:" "dribbling needs a ball" -- run "$work/dribble_no_ball.yaml"
expect_refusal "start ball of 3 numbers"  "start_ball.yaml:4:" "starts.a.ball" -- run "$work/start_ball.yaml"
expect_refusal "negative mass (dynamic)"  "neg_mass.yaml:6:" "dynamics.mass_scale" -- run "$work/neg_mass.yaml"
expect_refusal "unknown camera preset"    "cam_preset.yaml:5:" "fisheye" "ideal, realistic" -- run "$work/cam_preset.yaml"
expect_refusal "camera noise too large"   "cam_noise.yaml:7:" "camera.noise_std" -- run "$work/cam_noise.yaml"
expect_refusal "negative camera exposure" "cam_exposure.yaml:6:" "camera.exposure_std" -- run "$work/cam_exposure.yaml"
expect_refusal "unknown camera key"       "cam_key.yaml:6:" "camera.flare" -- run "$work/cam_key.yaml"
expect_refusal "lens distortion too large" "cam_k1.yaml:6:" "camera.distortion_k1" -- run "$work/cam_k1.yaml"
expect_refusal "unknown --camera"         "--camera" "fisheye" -- run --camera fisheye
expect_refusal "foot error 0.5 m"         "foot_std.yaml:5:" "walk_realism.foot_length_std_m" "out of range" -- run "$work/foot_std.yaml"
expect_refusal "walk realism typo"        "foot_typo.yaml:5:" "walk_realism.foot_lenght_std_m" "foot_length_std_m" -- run "$work/foot_typo.yaml"
expect_refusal "walk realism unknown"     "realism_name.yaml:5:" "unknown walk realism 'sloppy'" -- run "$work/realism_name.yaml"
expect_refusal "turn slip 1.5"            "slip.yaml:5:" "walk_realism.turn_slip" -- run "$work/slip.yaml"
expect_refusal "negative camera latency"  "neg_ticks.yaml:5:" "latency.camera_ticks" -- run "$work/neg_ticks.yaml"
expect_refusal "negative servo delay"     "neg_delay.yaml:5:" "latency.servo_delay_s" -- run "$work/neg_delay.yaml"
expect_refusal "latency typo"             "latency_typo.yaml:5:" "latency.camera_tick" "camera_ticks" -- run "$work/latency_typo.yaml"
expect_refusal "compare: no common span"  "no common time span" "log_late.csv" -- compare "$work/log_a.csv" "$work/log_late.csv"
expect_refusal "compare: unsorted times"  "log_unsorted.csv:3:" "strictly increase" -- compare "$work/log_a.csv" "$work/log_unsorted.csv"
expect_refusal "compare: missing columns" "log_no_odom.csv:1:" "missing column(s) 'odom_x_m'" -- compare "$work/log_a.csv" "$work/log_no_odom.csv" --b-trajectory odometry
expect_refusal "--frames-every alone"     "--frames-every" "--frames" -- run --frames-every 2
expect_refusal "unknown start"            "no start named 'nowhere'" "center" -- run --start nowhere
expect_refusal "bad flag"                 "--bogus" -- run --bogus
expect_refusal "perception-eval override" "--planner-param" "repulsion_range_m" -- perception-eval --planner-param repulsion_range_m=-1
expect_refusal "hw run override"          "--planner-param" "repulsion_range_m" -- hw run --port /dev/null --planner potential_field --planner-param repulsion_range_m=-1

# interrupted runs: exit 128 + signal, outputs complete, no temporary files left
check_signal() {
  local sig="$1" want="$2" out="$work/sig_$1"
  "$turf" run --duration 60 --planner potential_field --out "$out" >/dev/null 2>"$work/sig_$1.err" &
  local pid=$!
  # the output directory is created (checked for writability) before the episode starts
  # (the signal handlers are installed before it is made; poll for it, at most 10 s)
  for _ in $(seq 1 1000); do [[ -d "$out" ]] && break; sleep 0.01; done
  kill -s "$sig" "$pid"
  wait "$pid"; local rc=$?
  local ok=1
  [[ $rc -eq $want ]] || ok=0
  grep -q '"interrupted": true' "$out/result.json" || ok=0
  grep -q '"outcome": "interrupted"' "$out/result.json" || ok=0
  [[ -z "$(find "$out" -name '*.tmp.*')" ]] || ok=0
  [[ "$(tail -c1 "$out/pose_log.csv" | od -An -tx1 | tr -d ' ')" == "0a" ]] || ok=0
  if (( ok )); then echo "ok   SIG$sig stops cleanly (exit $rc), complete outputs"; else
    echo "FAIL SIG$sig: rc=$rc $(cat "$work/sig_$1.err")"; fails=$((fails + 1)); fi
}
check_signal INT 130
check_signal TERM 143

if (( fails )); then echo "$fails case(s) failed"; exit 1; fi
echo "all bad-input cases refused as specified"
