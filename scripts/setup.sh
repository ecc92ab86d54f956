#!/usr/bin/env bash
# Installs what omnitraj needs to build and test, skipping what is already there: Debian's packages
# (alone with --packages), and the Python packages into the project's virtual environment.
set -euo pipefail

bash "$(dirname "$0")/debian.sh" g++ pkg-config coinor-libipopt-dev libeigen3-dev liblapack-dev libblas-dev
[ "${1:-}" != --packages ] || exit 0  # Debian's packages only

# The project's virtual environment (VENV, default .venv), made from python3 where missing: what
# the build and the tests need goes there, so no package of the system's Python is changed.
venv=${VENV:-.venv}
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
python=$venv/bin/python
# pyproject.toml's build requirements and its test extra, for pip install --no-build-isolation.
requirements=(numpy pytest pytest-xdist hypothesis "mpmath>=1.4" matplotlib "dask[distributed]" "scikit-build-core>=1.0"
  "nanobind>=2.0")
command -v cmake >/dev/null 2>&1 || requirements+=(cmake)
command -v ninja >/dev/null 2>&1 || requirements+=(ninja)
"$python" -m pip install -qq --disable-pip-version-check "${requirements[@]}"
