#!/usr/bin/env bash
# The way Python users install: the sdist, a wheel built from it (both with build isolation, as pip
# and build do by default), and that wheel with its test extra in a new virtual environment
# without system site packages; from the unpacked sdist, its version, the paper example, the
# console script and every Python test, which must end without nanobind's leak report.
# Usage: check_sdist.sh [DIR] (default build/sdist-check); PYTHON picks the interpreter.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$root/build/sdist-check}
python=${PYTHON:-python3}

rm -rf "$work"
mkdir -p "$work"
"$python" -m venv "$work/tools"
"$work/tools/bin/pip" install -qq --disable-pip-version-check build
# With no --sdist or --wheel, build makes the sdist and then the wheel from that sdist.
"$work/tools/bin/python" -m build --outdir "$work/dist" "$root"

"$python" -m venv "$work/venv"
wheel=$(echo "$work"/dist/omnitraj-*.whl)
"$work/venv/bin/pip" install -qq --disable-pip-version-check "$wheel[test]"

tar -xzf "$work"/dist/omnitraj-*.tar.gz -C "$work"
cd "$work"/omnitraj-*/
version=$(sed -n 's/^Version: //p' PKG-INFO)
"$work/venv/bin/python" -c '
import sys, omnitraj
if omnitraj.__version__ != sys.argv[1]:
    sys.exit(f"omnitraj.__version__ is {omnitraj.__version__}, the sdist {sys.argv[1]}")' "$version"
"$work/venv/bin/python" examples/01_paper_scenario.py
"$work/venv/bin/omnitraj" solve examples/paper_scenario_2.json
"$work/venv/bin/python" -m pytest -p no:cacheprovider -n auto 2>&1 | tee "$work/pytest.log"
if grep "nanobind: leaked" "$work/pytest.log"; then
  echo "check_sdist.sh: nanobind reported objects alive at exit (see $work/pytest.log)" >&2
  exit 1
fi
echo "check_sdist.sh: omnitraj $version from its sdist and wheel: example, console script and tests passed"
