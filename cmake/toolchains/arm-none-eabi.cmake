# What the Cortex-M toolchain files share: Debian's gcc-arm-none-eabi with newlib-nano, bare metal.
# Included by cortex-m7.cmake and cortex-m4f.cmake after they set OMNITRAJ_ARM_CPU_FLAGS.
#
# Packages are found where cross-built ones are installed and nowhere on the host: pass their
# prefixes in CMAKE_FIND_ROOT_PATH (-DCMAKE_FIND_ROOT_PATH=/path/to/prefix). Only Eigen is taken
# from the host, because it is headers alone.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# A test program cannot link without a board's start-up code and linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# nano-libc.specs: newlib-nano's C library and headers (so it is a compile flag too) with GCC's full
# libstdc++, whose exceptions unwind; Debian's nano.specs would also link libstdc++'s nano build,
# in which every throw ends in std::terminate. Sections per function and object let the linker
# drop what the program does not reach (--gc-sections).
# -ffp-contract=off: no a * b + c fused into one rounding (the Cortex-M7's VFMA.F64), so that the
# board computes the IEEE operations the host does and its certificates equal the host's to the
# last digit; fused, 14 of the 30 result lines of examples/firmware differ in their last one or
# two digits, and it saves no instructions (0.2 % more on the Cortex-M7 at -Os).
# -Wno-psabi: GCC notes that GCC 7.1 changed how some of Eigen's arguments are passed, which
# matters only to code built by an older compiler, and there is none here.
# These flags initialize CMAKE_<LANG>_FLAGS: a -DCMAKE_CXX_FLAGS=... replaces them, so extra flags
# must repeat them (the link needs -mcpu, -mfpu and -mfloat-abi to pick newlib's library).
set(_omnitraj_arm_flags
    "-mthumb ${OMNITRAJ_ARM_CPU_FLAGS} --specs=${CMAKE_CURRENT_LIST_DIR}/nano-libc.specs -ffunction-sections -fdata-sections -ffp-contract=off -Wno-psabi")
set(CMAKE_C_FLAGS_INIT "${_omnitraj_arm_flags}")
set(CMAKE_CXX_FLAGS_INIT "${_omnitraj_arm_flags}")
set(CMAKE_ASM_FLAGS_INIT "${_omnitraj_arm_flags}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections")
unset(_omnitraj_arm_flags)

# newlib's own tree, and the prefixes given: never a host library, header or package.
list(APPEND CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Eigen (Debian's libeigen3-dev) is headers alone, right for any target: its package file is used
# where it is, named directly so that no other host package can be found on the way.
if(NOT DEFINED Eigen3_DIR AND EXISTS /usr/share/eigen3/cmake/Eigen3Config.cmake)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen's package file (headers only, from the host)")
endif()

# The firmware profile by default: the light and planning layers without exceptions or RTTI, misuse
# reported by status (omnitraj/trajectory/invalid_input.hpp). -DOMNITRAJ_EXCEPTIONS=ON restores throwing.
set(OMNITRAJ_EXCEPTIONS OFF CACHE BOOL "Misuse throws InvalidInput; OFF: the firmware profile, without exceptions or RTTI")
