#!/usr/bin/env bash
# Installs what omnitraj needs to build and test, skipping what is already there.
set -euo pipefail

packages=(g++ pkg-config coinor-libipopt-dev libeigen3-dev liblapack-dev libblas-dev)
missing=()
for package in "${packages[@]}"; do
  dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

python=${PYTHON:-python3}
# pyproject.toml's build requirements and its test extra, for pip install --no-build-isolation.
requirements=(numpy pytest hypothesis "mpmath>=1.4" matplotlib "dask[distributed]" "scikit-build-core>=1.0" "nanobind>=2.0")
command -v cmake >/dev/null 2>&1 || requirements+=(cmake)
command -v ninja >/dev/null 2>&1 || requirements+=(ninja)
"$python" -m pip install -q --disable-pip-version-check "${requirements[@]}"
