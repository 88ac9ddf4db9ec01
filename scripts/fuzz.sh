#!/usr/bin/env bash
# Builds and runs the Dynamixel decoder fuzz target (fuzz/dynamixel_decode_fuzz.cpp) for a
# bounded time. Uses clang's libFuzzer + ASan/UBSan when available, otherwise a deterministic
# random-input driver built with g++ + ASan/UBSan. Exit status is non-zero on any crash.
#   scripts/fuzz.sh [SECONDS=60] [BUILD_DIR=build-fuzz]     (TURF_FUZZ_FALLBACK=1 forces the g++ driver)
set -euo pipefail
SECONDS_MAX="${1:-60}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
OUT="${2:-$ROOT/build-fuzz}"
mkdir -p "$OUT/corpus"
SRCS=("$ROOT"/hal/dynamixel/src/{clock,loopback,protocol,decoder,bus,servo_model,emulator,emulator_io}.cpp)
INC=(-I"$ROOT/hal/include" -I"$ROOT/hal/dynamixel/include" -I/usr/include/eigen3)
SAN=(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# Seed corpus: golden packets of the reference page (ROBOTIS e-Manual examples).
printf '\x00\xff\xff\x01\x02\x00\xfc\xff\xff\x01\x03\x00\x20\xdb' > "$OUT/corpus/p1_status"
printf '\x00\xff\xff\xfd\x00\x01\x07\x00\x55\x00\x06\x04\x26\x65\x5d' > "$OUT/corpus/p2_ping_status"
printf '\x00\xff\xff\xfe\x0e\x83\x1e\x04\x00\x10\x00\x50\x01\x01\x20\x02\x60\x03\x67' > "$OUT/corpus/p1_sync_write"
printf '\x07\xff\xff\xfd\x00\xfe\x11\x00\x83\x74\x00\x04\x00\x01\x96\x00\x00\x00\x02\xaa\x00\x00\x00\x82\x87' > "$OUT/corpus/p2_sync_write"

have_libfuzzer() {
  command -v clang++ >/dev/null 2>&1 || return 1
  echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long){return 0;}' \
    > "$OUT/probe.cpp"
  clang++ -fsanitize=fuzzer "$OUT/probe.cpp" -o "$OUT/probe" >/dev/null 2>&1
}

if [[ "${TURF_FUZZ_FALLBACK:-0}" != 1 ]] && have_libfuzzer; then
  echo "fuzz.sh: building with clang++ -fsanitize=fuzzer,address,undefined"
  clang++ -std=c++20 -O1 -g "${SAN[@]}" -fsanitize=fuzzer "${INC[@]}" \
    "$ROOT/fuzz/dynamixel_decode_fuzz.cpp" "${SRCS[@]}" -o "$OUT/dynamixel_decode_fuzz"
  "$OUT/dynamixel_decode_fuzz" -max_total_time="$SECONDS_MAX" -max_len=1024 -seed=1 \
    -print_final_stats=1 "$OUT/corpus"
else
  echo "fuzz.sh: libFuzzer not available; g++ + ASan deterministic driver"
  g++ -std=c++20 -O1 -g "${SAN[@]}" "${INC[@]}" "$ROOT/fuzz/dynamixel_decode_fuzz.cpp" \
    "$ROOT/fuzz/standalone_driver.cpp" "${SRCS[@]}" -o "$OUT/dynamixel_decode_fuzz_standalone"
  "$OUT/dynamixel_decode_fuzz_standalone" "$SECONDS_MAX" 1
fi
