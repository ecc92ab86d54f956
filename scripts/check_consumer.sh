#!/usr/bin/env bash
# Checks the installed C++ package: builds and installs omnitraj into a temporary prefix, builds
# examples/consumer against that prefix alone, and runs its programs. Exits nonzero on any failure.
#
#   bash scripts/check_consumer.sh [work-dir [layers [build-dir]]]   (default: build/install-check both)
#
# layers: both (the default build) or light (built with OMNITRAJ_BUILD_SOLVER=OFF: only the light
# layer is installed, and asking for the solver must fail naming that option). build-dir: a build
# tree of those layers, already built, to install from (ctest's own) instead of building anew.
#
# Also checks that the light layer needs no Ipopt: omnitraj::trajectory's program links neither
# Ipopt nor LAPACK nor Threads, and `find_package(omnitraj COMPONENTS trajectory)` configures where
# pkg-config finds no Ipopt (while the full package, as a control, must then fail to configure).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=${1:-build/install-check}
layers=${2:-both}
built=${3:-}
case "$layers" in
  both) solver=ON ;;
  light) solver=OFF ;;
  *) echo "check_consumer: layers must be both or light, not $layers" >&2; exit 2 ;;
esac
cd "$root"
mkdir -p "$work"
work=$(cd "$work" && pwd)
prefix=$work/prefix

step() { printf '\n== %s\n' "$*"; }
fail() { printf 'check_consumer: FAILED: %s\n' "$*" >&2; exit 1; }

if [ -z "$built" ]; then
  step "build omnitraj in $work"
  cmake -S . -B "$work" -G Ninja -DOMNITRAJ_BUILD_TESTS=OFF -DOMNITRAJ_BUILD_EXAMPLES=OFF \
    -DOMNITRAJ_BUILD_BENCHMARKS=OFF -DOMNITRAJ_BUILD_SOLVER=$solver
  cmake --build "$work"
  built=$work
fi
step "install omnitraj from $built into $prefix"
rm -rf "$prefix"  # nothing left from an earlier install may stand in for a missing file
cmake --install "$built" --prefix "$prefix"
for file in include/omnitraj/trajectory.hpp include/omnitraj/version_config.hpp; do
  [ -f "$prefix/$file" ] || fail "not installed: $file"
done
config=$(find "$prefix" -name omnitrajConfig.cmake -print -quit)
[ -n "$config" ] || fail "not installed: omnitrajConfig.cmake"
libdir=$(dirname "$(dirname "$(dirname "$config")")")
for file in libomnitraj_trajectory.a cmake/omnitraj/omnitrajConfigVersion.cmake; do
  [ -f "$libdir/$file" ] || fail "not installed: $libdir/$file"
done
if [ "$layers" = light ]; then
  [ ! -e "$prefix/include/omnitraj/ipopt.hpp" ] && [ ! -e "$libdir/libomnitraj.a" ] ||
    fail "a light-layer install holds the solver layer"
  step "the light layer alone: COMPONENTS trajectory builds, the solver is refused by name"
  rm -rf "$work/consumer-light" "$work/consumer-full"
  if cmake -S examples/consumer -B "$work/consumer-full" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
    >"$work/consumer-full.log" 2>&1; then
    fail "the solver layer was found in a light-layer install"
  fi
  grep -q 'OMNITRAJ_BUILD_SOLVER=OFF' "$work/consumer-full.log" || fail "the refusal does not name OMNITRAJ_BUILD_SOLVER"
  cmake -S examples/consumer -B "$work/consumer-light" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
    -DCONSUMER_TRAJECTORY_ONLY=ON
  cmake --build "$work/consumer-light"
  "$work/consumer-light/consumer_trajectory"
  step "check_consumer (light): OK"
  exit 0
fi
for file in include/omnitraj/omnitraj.hpp; do
  [ -f "$prefix/$file" ] || fail "not installed: $file"
done
[ -f "$libdir/libomnitraj.a" ] || fail "not installed: $libdir/libomnitraj.a"

step "build examples/consumer against the installed package"
consumer=$work/consumer
rm -rf "$consumer"
cmake -S examples/consumer -B "$consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix"
cmake --build "$consumer"

step "the light layer's link line has no Ipopt, LAPACK or Threads"
link=$(ninja -C "$consumer" -t commands consumer_trajectory | tail -n 1)
printf '%s\n' "$link"
light_lib=no
for item in $link; do
  case "${item##*/}" in
    -lipopt* | -llapack* | -lblas* | -lpthread | -pthread | \
      libipopt.* | liblapack.* | libblas.* | libpthread.* | libomnitraj.a)
      fail "consumer_trajectory links more than omnitraj::trajectory: $item" ;;
    libomnitraj_trajectory.a) light_lib=yes ;;
  esac
done
[ "$light_lib" = yes ] || fail "consumer_trajectory does not link libomnitraj_trajectory.a"

step "run the consumer programs"
"$consumer/consumer_solve"
"$consumer/consumer_trajectory"

step "COMPONENTS trajectory configures without Ipopt (pkg-config made blind to it)"
no_pc=$work/no-pkgconfig
mkdir -p "$no_pc"
blind=(env PKG_CONFIG_LIBDIR="$no_pc" PKG_CONFIG_PATH="$no_pc")
rm -rf "$work/consumer-full-blind"
if "${blind[@]}" cmake -S examples/consumer -B "$work/consumer-full-blind" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work/consumer-full-blind.log" 2>&1; then
  fail "control: the full package configured although pkg-config cannot see Ipopt"
fi
grep -q 'needs Ipopt' "$work/consumer-full-blind.log" || fail "control: the full package failed without naming Ipopt"
echo "control: without Ipopt the full package is not found, as it should be"
light=$work/consumer-light
rm -rf "$light"
"${blind[@]}" cmake -S examples/consumer -B "$light" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCONSUMER_TRAJECTORY_ONLY=ON
cmake --build "$light"
"$light/consumer_trajectory"

step "check_consumer: OK"
