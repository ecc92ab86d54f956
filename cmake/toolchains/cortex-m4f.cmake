# Cross-compiles for a Cortex-M4F (FPv4-SP-D16, hard-float ABI). Its FPU is single precision:
# omnitraj's doubles are computed in software (libgcc's __aeabi_d* routines), at many times the
# instructions of a Cortex-M7 (the footprint table measures how many).
#   cmake -S . -B build/m4f -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m4f.cmake -DOMNITRAJ_BUILD_SOLVER=OFF
# Emulated by qemu-system-arm -M mps2-an386 (examples/firmware).
set(OMNITRAJ_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
