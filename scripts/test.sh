#!/usr/bin/env bash
# Set-up (packages, build) and the whole test suite through ctest.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
build_dir=${CRATER_BUILD_DIR:-$here/build}
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)" "$@"
