#!/usr/bin/env bash
# Runs the Python package's pytest suite with Debian's python3 against the
# package that the CMake build BUILD (default: build) made in BUILD/python.
# A run that collects no test fails (pytest's exit 5).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
[ -f "$build/python/stplan/__init__.py" ] || { echo "run_tests.sh: no package in $build/python (STPLAN_PYTHON=OFF?)" >&2; exit 1; }
export PYTHONPATH="$build/python${PYTHONPATH:+:$PYTHONPATH}" MPLBACKEND=Agg
rc=0
/usr/bin/python3 -m pytest -p no:cacheprovider -q -ra "$root/python/tests" || rc=$?
if [ "$rc" -eq 5 ]; then
  echo "run_tests.sh: pytest collected no test" >&2
  exit 1
fi
exit "$rc"
