#!/usr/bin/env bash
# What the browser test (tests/browser/) needs, installed only where missing: Debian's
# chromium, Node.js with npm, and Playwright's driver (playwright-core, no browser download)
# from tests/browser/package-lock.json into DIR/node_modules (default tests/browser).
# Usage: scripts/setup-browser.sh [DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
target=${1:-$here/tests/browser}
packages=(chromium)
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-browser: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
mkdir -p "$target"
if [ "$target" != "$here/tests/browser" ]; then
  cp "$here/tests/browser/package.json" "$here/tests/browser/package-lock.json" "$target/"
fi
wanted=$(node -e "console.log(require('$here/tests/browser/package-lock.json').packages['node_modules/playwright-core'].version)")
have=$(node -e "try{console.log(require('$target/node_modules/playwright-core/package.json').version)}catch(e){console.log('none')}")
if [ "$wanted" != "$have" ]; then
  echo "setup-browser: npm ci (playwright-core $wanted) in $target"
  # PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: the test uses /usr/bin/chromium, never a downloaded one.
  (cd "$target" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
fi
