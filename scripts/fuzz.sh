#!/usr/bin/env bash
# Fuzzes the scene reader with libFuzzer for SECONDS (default 60): configures build-fuzz/
# with clang (-fsanitize=fuzzer,address,undefined; only the core and scene layers and
# tests/fuzz), builds it, and runs one fuzzing process seeded with scenes/**/*.yaml,
# tests/fuzz/seeds/ and tests/fuzz/regressions/ (every input that once crashed).
# Exits non-zero on a crash, a leak, a UB report, an exception other than InputError,
# an out-of-memory or a timeout; the input that did it is left in build-fuzz/artifacts/.
# Environment: CRATER_FUZZ_DIR (build folder, default build-fuzz), CRATER_FUZZ_RSS_MB
# (default 2048), CRATER_FUZZ_TIMEOUT_S (per input, default 10).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build_dir=${CRATER_FUZZ_DIR:-$here/build-fuzz}
rss_mb=${CRATER_FUZZ_RSS_MB:-2048}
timeout_s=${CRATER_FUZZ_TIMEOUT_S:-10}

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found; scripts/setup.sh installs it (packages clang, libclang-rt-dev)" >&2
  exit 2
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# -O1 -g with assertions on: the usual fuzzing build (fast enough, precise reports).
cmake -S "$here" -B "$build_dir" "${generator[@]}" "${launcher[@]}" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCRATER_BUILD_FUZZ=ON -DCRATER_BUILD_TESTS=OFF -DCRATER_BUILD_BENCH=OFF \
  -DCRATER_WITH_RENDER=OFF >/dev/null
cmake --build "$build_dir" --target scene_reader_fuzz -j "$(nproc)"

seeds="$build_dir/seeds"
corpus="$build_dir/corpus"  # kept between local runs, so a longer run builds on a shorter one
artifacts="$build_dir/artifacts"
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$artifacts"
find "$here/scenes" -name '*.yaml' | while read -r f; do
  cp "$f" "$seeds/scenes_$(echo "${f#"$here/scenes/"}" | tr / _)"
done
cp "$here"/tests/fuzz/seeds/* "$seeds/"
regressions=()
[ -d "$here/tests/fuzz/regressions" ] && regressions=("$here/tests/fuzz/regressions")

log="$build_dir/fuzz.log"
echo "fuzz: scene_reader_fuzz for ${seconds} s (rss limit ${rss_mb} MB, ${timeout_s} s per input)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
"$build_dir/scene_reader_fuzz" -max_total_time="$seconds" -rss_limit_mb="$rss_mb" \
  -timeout="$timeout_s" -max_len=8192 -dict="$here/tests/fuzz/scene.dict" \
  -print_final_stats=1 -artifact_prefix="$artifacts/" \
  "$corpus" "$seeds" "${regressions[@]}" >"$log" 2>&1 || status=$?

# The figures: executions, speed, coverage (edges of our code: yaml-cpp is not
# instrumented) and features, from libFuzzer's last status line and final stats.
last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
cov=$(echo "$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
ft=$(echo "$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
corp=$(echo "$last" | sed -n 's/.* corp: \([0-9]*\/[0-9a-zA-Z]*\).*/\1/p')
echo "fuzz: executions ${execs:-?}, ${rate:-?} exec/s, coverage ${cov:-?} edges, ${ft:-?} features, corpus ${corp:-?}"
if [ "$status" -ne 0 ] || grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|scene_reader_fuzz: ' "$log"; then
  echo "fuzz: FAILED (exit $status); report follows, the input is in $artifacts/" >&2
  grep -nE 'ERROR:|runtime error:|scene_reader_fuzz: |SUMMARY|Test unit written|^    #[0-9]+ ' "$log" | head -60 >&2
  [ "$status" -ne 0 ] || status=1
  exit "$status"
fi
echo "fuzz: no crash, leak, UB report or timeout (log: $log)"
