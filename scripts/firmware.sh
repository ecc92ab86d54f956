#!/usr/bin/env bash
# make firmware: the light layer on two emulated Cortex-M boards, compared with the host.
#
#   bash scripts/firmware.sh [work-dir [build-type]]   (default: build/firmware MinSizeRel)
#
# 1. Installs what is missing: gcc-arm-none-eabi, newlib, its libstdc++ and qemu-system-arm.
# 2. Builds the light layer (OMNITRAJ_BUILD_SOLVER=OFF) for the host and, with the toolchain files
#    of cmake/toolchains, for a Cortex-M7 and a Cortex-M4F, and installs each into a prefix.
# 3. Builds examples/firmware against each installed package, as a user's project would
#    (find_package(omnitraj CONFIG REQUIRED COMPONENTS trajectory)).
# 4. Runs the host's program, and each image on QEMU's board (mps2-an500: Cortex-M7, mps2-an386:
#    Cortex-M4) with -icount shift=0, so that the board counts instructions; each run has a timeout.
# 5. Compares the boards' result lines with the host's: equal to the last digit, or it fails.
#
# The host's reference is built with Eigen's SIMD off (EIGEN_DONT_VECTORIZE), which sums matrix
# products in another order (the degree-8 cost differs in its 17th digit with it on); the boards
# have none, and their toolchain files keep a * b + c unfused (cmake/toolchains/arm-none-eabi.cmake).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=${1:-build/firmware}
build_type=${2:-MinSizeRel}
cd "$root"
mkdir -p "$work"
work=$(cd "$work" && pwd)
timeout_seconds=120

step() { printf '\n== %s\n' "$*"; }
fail() { printf 'firmware: FAILED: %s\n' "$*" >&2; exit 1; }

step "packages"
packages=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)
missing=()
for package in "${packages[@]}"; do
  dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "installed: ${packages[*]}"

# build NAME [cmake arguments...]: the light layer into $work/NAME/prefix, then examples/firmware
# against it in $work/NAME/certify.
build() {
  local name=$1
  shift
  local dir=$work/$name
  step "$name: the light layer, installed into $dir/prefix"
  cmake -S . -B "$dir/omnitraj" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" -DOMNITRAJ_BUILD_SOLVER=OFF \
    -DOMNITRAJ_BUILD_TESTS=OFF -DOMNITRAJ_BUILD_EXAMPLES=OFF -DOMNITRAJ_BUILD_BENCHMARKS=OFF "$@" >"$dir.configure.log" ||
    { cat "$dir.configure.log"; fail "$name: configuring the light layer"; }
  cmake --build "$dir/omnitraj" -j 2
  rm -rf "$dir/prefix"  # nothing left from an earlier install may stand in for a missing file
  cmake --install "$dir/omnitraj" --prefix "$dir/prefix" >/dev/null
  step "$name: examples/firmware against the installed package"
  local find=(-DCMAKE_PREFIX_PATH="$dir/prefix")
  [ "$name" = host ] || find=(-DCMAKE_FIND_ROOT_PATH="$dir/prefix")
  cmake -S examples/firmware -B "$dir/certify" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "${find[@]}" "$@" \
    >>"$dir.configure.log" || { cat "$dir.configure.log"; fail "$name: configuring examples/firmware"; }
  cmake --build "$dir/certify" -j 2
}

# run NAME BOARD: the image on QEMU's BOARD, its output into $work/NAME/certify.txt.
run() {
  local name=$1 board=$2 status=0
  step "$name: certify on $board"
  timeout "$timeout_seconds" qemu-system-arm -M "$board" -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -icount shift=0 -kernel "$work/$name/certify/certify" \
    >"$work/$name/certify.txt" || status=$?
  cat "$work/$name/certify.txt"
  [ "$status" -ne 124 ] || fail "$name: no exit within $timeout_seconds s"
  [ "$status" -eq 0 ] || fail "$name: the image exited with status $status"
}

build host -DCMAKE_CXX_FLAGS=-DEIGEN_DONT_VECTORIZE
step "host: certify"
"$work/host/certify/certify" >"$work/host/certify.txt" || fail "host: certify exited with status $?"
cat "$work/host/certify.txt"
grep -q '^result' "$work/host/certify.txt" || fail "host: no result lines"

boards=("cortex-m7 mps2-an500" "cortex-m4f mps2-an386")
for entry in "${boards[@]}"; do
  read -r toolchain board <<<"$entry"
  build "$toolchain" -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/$toolchain.cmake" -DOMNITRAJ_BOARD="$board"
  run "$toolchain" "$board"
done

step "the boards' results against the host's"
expected=$(grep -c '^result' "$work/host/certify.txt")
for entry in "${boards[@]}"; do
  read -r toolchain board <<<"$entry"
  if ! diff <(grep '^result' "$work/host/certify.txt") <(grep '^result' "$work/$toolchain/certify.txt") \
    >"$work/$toolchain/diff.txt"; then
    cat "$work/$toolchain/diff.txt"
    fail "$board ($toolchain): its results differ from the host's (< host, > board)"
  fi
  echo "$board ($toolchain): all $expected result lines equal the host's to the last digit"
done
step "firmware: OK"
