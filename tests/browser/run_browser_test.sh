#!/usr/bin/env bash
# ctest's browser.viewer: installs what the test needs (scripts/setup-browser.sh), makes a
# small run (tests/browser/tiny.yaml: 300 grains, 41 stored states) and runs viewer_test.mjs
# against `crater view` in Debian's chromium. Usage: run_browser_test.sh CRATER WORK_DIR
# Exit codes: 0 passed, 1 failed, 77 skipped (the browser could not be installed).
set -euo pipefail
crater=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mkdir -p "$work"
# Without chromium and Playwright (no network, no root for apt-get) the test cannot run:
# exit 77, which ctest reports as skipped (SKIP_RETURN_CODE), saying why. Under CI=true the
# set-up must work, so there it fails.
if ! "$root/scripts/setup-browser.sh" "$work/node"; then
  if [ "${CI:-}" = true ]; then
    echo "FAIL: scripts/setup-browser.sh could not install chromium and Playwright (CI=true: the browser test must run)"
    exit 1
  fi
  echo "SKIPPED: scripts/setup-browser.sh could not install chromium and Playwright (see above)"
  exit 77
fi
cp "$here/viewer_test.mjs" "$work/node/"
rm -rf "$work/run" "$work/live"
"$crater" run "$here/tiny.yaml" --out "$work/run" --quiet
cd "$work/node"
# The live run goes on until the test pauses or stops it.
node viewer_test.mjs "$crater" "$work/run" "$here/tiny.yaml" "$work" \
  --set time.end=0.5 --set projectile.end_at_stop=false
