#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer: configures build-asan/ with gcc
# (-fsanitize=address,undefined, -O1 -g, assertions on; no renderer, no Python module (an
# ASan-built extension does not load into an uninstrumented python3), no benchmarks), builds
# crater and the test programs and runs them through ctest. Fails on a failing test and on
# any sanitizer report: one in ctest's log (also from a test that passed), or one logged
# to build-asan/sanitizer-logs/ (ASAN_OPTIONS log_path: also from a crater process a test
# started and whose output it does not print).
# Usage: scripts/sanitize.sh [CTEST_ARGS...]   default: the unit, validation and regression
# families. Environment: CRATER_ASAN_DIR (build folder, default build-asan).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${CRATER_ASAN_DIR:-$here/build-asan}

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$here" -B "$build_dir" "${generator[@]}" "${launcher[@]}" \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCRATER_WITH_RENDER=OFF -DCRATER_WITH_PYTHON=OFF -DCRATER_BUILD_BENCH=OFF -DCRATER_BUILD_TESTS=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON >/dev/null
# Without MPI: OpenMPI's own start-up allocations are reported as leaks by LeakSanitizer,
# and the MPI sweep runs the same sweep code the thread tests cover (its test then skips).
cmake --build "$build_dir" -j "$(nproc)"

logs="$build_dir/sanitizer-logs"
rm -rf "$logs"
mkdir -p "$logs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:log_path=$logs/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$logs/ubsan"
cd "$build_dir"
status=0
ctest --output-on-failure -j "$(nproc)" "$@" || status=$?
# A report on a test program's own stderr is in ctest's log even when its test passed.
if grep -qE 'runtime error:|ERROR: (AddressSanitizer|LeakSanitizer)' Testing/Temporary/LastTest.log; then
  echo "sanitize: sanitizer reports in the test output:" >&2
  grep -nE 'runtime error:|ERROR: (AddressSanitizer|LeakSanitizer)|SUMMARY: ' \
    Testing/Temporary/LastTest.log | head -40 >&2
  status=1
fi
reports=$(find "$logs" -type f | sort)
if [ -n "$reports" ]; then
  echo "sanitize: sanitizer reports:" >&2
  for f in $reports; do
    echo "== $f" >&2
    head -40 "$f" >&2
  done
  status=1
fi
if [ "$status" -ne 0 ]; then
  echo "sanitize: FAILED" >&2
  exit "$status"
fi
echo "sanitize: all tests passed under ASan + UBSan, no sanitizer report"
