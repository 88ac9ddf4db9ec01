#!/usr/bin/env bash
# ctest entry of the browser and recording tests (tests/browser/): needs the npm packages of
# package-lock.json (scripts/setup.sh test runs `npm ci` here) and Debian's chromium.
#   run.sh monitor TURF_BINARY OUT_DIR   the live monitor in headless chromium (monitor_test.mjs)
#   run.sh mcap TURF_BINARY OUT_DIR      a recording read back with @mcap/core (mcap_test.mjs),
#                                        then turf replay of it: contours equal the live run's
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mode="$1" turf="$2" out="$3"
if [ ! -d "$here/node_modules/playwright-core" ] || [ ! -d "$here/node_modules/@mcap/core" ]; then
  echo "browser tests: no node_modules in $here (run: bash scripts/setup.sh test, or npm ci there)" >&2
  exit 77
fi
mkdir -p "$out"
case "$mode" in
  monitor)
    [ -x /usr/bin/chromium ] || { echo "browser tests: /usr/bin/chromium missing (setup.sh test)" >&2; exit 77; }
    node "$here/monitor_test.mjs" "$turf" "$out/monitor.png"
    ;;
  mcap)
    "$turf" run --start center --seed 1 --planner potential_field_navfn --duration 3 \
      --record "$out/run.mcap" > "$out/run.txt" 2> "$out/run.err"
    node "$here/mcap_test.mjs" "$out/run.mcap" "$(grep -o '[0-9]* frames' "$out/run.err" | grep -o '[0-9]*')"
    # turf replay: the recorded camera + joints through perception give the live contours
    "$turf" replay "$out/run.mcap" | tee "$out/replay.txt"
    grep -q "differ: 0$" "$out/replay.txt"
    ;;
  *) echo "run.sh: unknown mode $mode" >&2; exit 2 ;;
esac
