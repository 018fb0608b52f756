#!/usr/bin/env bash
# ctest's stand-in for a test family that this build left out (tests/CMakeLists.txt): it
# prints why and exits 77, which the test's SKIP_RETURN_CODE makes ctest report as skipped,
# so a family never drops out of the suite without a word. Where the family was left out
# for want of a package that scripts/setup.sh installs (MODE required), a machine with
# CI=true must have it: there the stand-in fails instead. MODE optional: the family was
# switched off on purpose (e.g. CRATER_WITH_RENDER=OFF in scripts/sanitize.sh).
# Usage: family_not_built.sh FAMILY required|optional REASON
set -euo pipefail
family=$1
mode=$2
reason=$3
if [ "$mode" = required ] && [ "${CI:-}" = true ]; then
  echo "FAIL: the $family tests were not built: $reason."
  echo "CI=true: scripts/setup.sh installs what they need, so they must run here."
  exit 1
fi
echo "SKIPPED: the $family tests were not built: $reason."
exit 77
