#!/usr/bin/env bash
# ctest's python.sweep_stats: runs pytest on tests/python with the Python that `crater
# sweep` uses for its plots ($CRATER_PYTHON, else /usr/bin/python3, else python3).
# Without pytest (Debian: python3-pytest) it exits 77, which ctest reports as skipped;
# under CI=true a missing pytest is a failure instead.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
python=${CRATER_PYTHON:-/usr/bin/python3}
[ -x "$python" ] || python=python3
if ! "$python" -c "import pytest" 2>/dev/null; then
  echo "python.sweep_stats: $python has no pytest (Debian: python3-pytest; scripts/setup.sh installs it)"
  if [ "${CI:-}" = "true" ]; then exit 1; fi
  exit 77
fi
exec "$python" -m pytest -q -p no:cacheprovider "$here"
