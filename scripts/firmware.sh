#!/usr/bin/env bash
# make firmware: the light and planning layers on two emulated Cortex-M boards, compared with the host.
#
#   bash scripts/firmware.sh [work-dir [build-type]]   (default: build/firmware MinSizeRel)
#   bash scripts/firmware.sh --packages                 (step 1 alone)
#
# 1. Installs what is missing: gcc-arm-none-eabi, newlib, its libstdc++ and qemu-system-arm.
# 2. Builds the light and planning layers (OMNITRAJ_BUILD_SOLVER=OFF) for the host and, with the
#    toolchain files of cmake/toolchains, for a Cortex-M7 and a Cortex-M4F, and installs each into a
#    prefix.
# 3. Builds examples/firmware (certify: the light layer; plan: the planning layer) against each
#    installed package, as a user's project would (find_package(omnitraj CONFIG REQUIRED
#    COMPONENTS trajectory plan)).
# 4. Runs the host's program, and each image on QEMU's board (mps2-an500: Cortex-M7, mps2-an386:
#    Cortex-M4) with -icount shift=0, so that the board counts instructions; each run has a timeout.
# 5. Compares the boards' result lines with the host's: equal to the last digit, or it fails.
#
# The host's reference is built with Eigen's SIMD off (EIGEN_DONT_VECTORIZE), which sums matrix
# products in another order (the degree-8 cost differs in its 17th digit with it on); the boards
# have none, and their toolchain files keep a * b + c unfused (cmake/toolchains/arm-none-eabi.cmake).
# A plan also takes atan2, acos, cos, sin and hypot of its own (cpp/src/plan/portable_math.hpp):
# glibc's and newlib's differ in the last bit, and J's last digits with them.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
step() { printf '\n== %s\n' "$*"; }
fail() { printf 'firmware: FAILED: %s\n' "$*" >&2; exit 1; }

step "packages"
packages=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)
bash "$root/scripts/debian.sh" "${packages[@]}"
echo "installed: ${packages[*]}"
[ "${1:-}" != --packages ] || exit 0  # the packages only

work=${1:-build/firmware}
build_type=${2:-MinSizeRel}
cd "$root"
mkdir -p "$work"
work=$(cd "$work" && pwd)
timeout_seconds=120

# The programs of examples/firmware that are run and compared.
programs=(certify plan)

# build NAME [cmake arguments...]: the light and planning layers into $work/NAME/prefix, then
# examples/firmware against it in $work/NAME/examples. The arguments go to both (the examples'
# board as -DOMNITRAJ_BOARD=... goes to them alone).
build() {
  local name=$1
  shift
  local dir=$work/$name common=() board=()
  for argument in "$@"; do
    case "$argument" in
      -DOMNITRAJ_BOARD=*) board+=("$argument") ;;
      *) common+=("$argument") ;;
    esac
  done
  step "$name: the light and planning layers, installed into $dir/prefix"
  cmake -S . -B "$dir/omnitraj" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" -DOMNITRAJ_BUILD_SOLVER=OFF \
    -DOMNITRAJ_BUILD_TESTS=OFF -DOMNITRAJ_BUILD_EXAMPLES=OFF -DOMNITRAJ_BUILD_BENCHMARKS=OFF "${common[@]}" \
    >"$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; fail "$name: configuring omnitraj"; }
  cmake --build "$dir/omnitraj" -j 2
  rm -rf "$dir/prefix"  # nothing left from an earlier install may stand in for a missing file
  cmake --install "$dir/omnitraj" --prefix "$dir/prefix" >/dev/null
  step "$name: examples/firmware against the installed package"
  local find=(-DCMAKE_PREFIX_PATH="$dir/prefix")
  [ "$name" = host ] || find=(-DCMAKE_FIND_ROOT_PATH="$dir/prefix")
  cmake -S examples/firmware -B "$dir/examples" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "${find[@]}" \
    "${common[@]}" "${board[@]}" >>"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; fail "$name: configuring examples/firmware"; }
  cmake --build "$dir/examples" -j 2
}

# run NAME [BOARD]: each program on QEMU's BOARD (or the host without one), its output into
# $work/NAME/PROGRAM.txt.
run() {
  local name=$1 board=${2:-} program status
  for program in "${programs[@]}"; do
    step "$name: $program${board:+ on $board}"
    local command=("$work/$name/examples/$program")
    if [ -n "$board" ]; then
      command=(timeout "$timeout_seconds" qemu-system-arm -M "$board" -nographic -monitor none -serial none
        -semihosting-config enable=on,target=native -icount shift=0 -kernel "$work/$name/examples/$program")
    fi
    status=0
    "${command[@]}" >"$work/$name/$program.txt" || status=$?
    cat "$work/$name/$program.txt"
    [ "$status" -ne 124 ] || fail "$name: $program did not exit within $timeout_seconds s"
    [ "$status" -eq 0 ] || fail "$name: $program exited with status $status"
    grep -q '^result' "$work/$name/$program.txt" || fail "$name: $program printed no result lines"
  done
}

# The host's reference compiles the layers a few files to a unit (CMake's unity build: Eigen's
# templates instantiated once per unit, a third less compilation); no result depends on it, as
# nothing is fused. The boards compile file by file, as a user's firmware build does: that each
# file compiles alone with the toolchain and newlib shows, and the images measured are a user's.
build host -DCMAKE_CXX_FLAGS=-DEIGEN_DONT_VECTORIZE -DOMNITRAJ_EXCEPTIONS=OFF -DCMAKE_UNITY_BUILD=ON
run host

boards=("cortex-m7 mps2-an500" "cortex-m4f mps2-an386")
for entry in "${boards[@]}"; do
  read -r toolchain board <<<"$entry"
  build "$toolchain" -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/$toolchain.cmake" -DOMNITRAJ_BOARD="$board"
  run "$toolchain" "$board"
done

step "the boards' results against the host's"
for entry in "${boards[@]}"; do
  read -r toolchain board <<<"$entry"
  for program in "${programs[@]}"; do
    if ! diff <(grep '^result' "$work/host/$program.txt") <(grep '^result' "$work/$toolchain/$program.txt") \
      >"$work/$toolchain/$program.diff"; then
      cat "$work/$toolchain/$program.diff"
      fail "$board ($toolchain): the results of $program differ from the host's (< host, > board)"
    fi
    echo "$board ($toolchain), $program: all $(grep -c '^result' "$work/host/$program.txt") result lines equal the host's to the last digit"
  done
done
echo "firmware: $((${#boards[@]} * ${#programs[@]})) passed, 0 failed"
