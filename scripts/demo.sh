#!/usr/bin/env bash
# Set-up (packages, build), then the default impact scene into runs/default.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
build_dir=${CRATER_BUILD_DIR:-$here/build}
cd "$here"
"$build_dir/crater" run scenes/default.yaml "$@"
