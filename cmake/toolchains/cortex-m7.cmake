# Cross-compiles for a Cortex-M7 with its double-precision FPU (FPv5-D16, hard-float ABI), which
# computes omnitraj's doubles in hardware:
#   cmake -S . -B build/m7 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake -DOMNITRAJ_BUILD_SOLVER=OFF
# Emulated by qemu-system-arm -M mps2-an500 (examples/firmware).
set(OMNITRAJ_ARM_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
