#!/usr/bin/env bash
# ctest's python.sweep_stats and python.module: runs pytest on the given files of
# tests/python (all of them without arguments) with the Python that `crater sweep` uses for
# its plots and the crater module is built for ($CRATER_PYTHON, else /usr/bin/python3, else
# python3).
# Without pytest (Debian: python3-pytest) it exits 77, which ctest reports as skipped;
# under CI=true a missing pytest is a failure instead.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
python=${CRATER_PYTHON:-/usr/bin/python3}
[ -x "$python" ] || python=python3
if ! "$python" -c "import pytest" 2>/dev/null; then
  echo "tests/python: $python has no pytest (Debian: python3-pytest; scripts/setup.sh installs it)"
  if [ "${CI:-}" = "true" ]; then exit 1; fi
  exit 77
fi
files=()
for name in "$@"; do files+=("$here/$name"); done
[ ${#files[@]} -gt 0 ] || files=("$here")
exec "$python" -m pytest -q -p no:cacheprovider "${files[@]}"
