#!/usr/bin/env bash
# Set-up (packages, build) and the whole test suite through ctest; then the unit,
# validation and regression tests again under ASan + UBSan (scripts/sanitize.sh) and a
# 60 s fuzzing run of the scene reader (scripts/fuzz.sh). CRATER_QUICK=1 skips those two.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
build_dir=${CRATER_BUILD_DIR:-$here/build}
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)" "$@"
if [ "${CRATER_QUICK:-0}" = 1 ]; then
  echo "test: CRATER_QUICK=1, sanitizer build and fuzzing skipped"
  exit 0
fi
SECONDS=0
"$here/scripts/sanitize.sh"
echo "test: sanitizers took ${SECONDS} s"
SECONDS=0
"$here/scripts/fuzz.sh" 60
echo "test: fuzzing took ${SECONDS} s"
