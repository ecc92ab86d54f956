# Firmware that links the light layer (omnitraj::trajectory, certify.cpp) and the planning layer
# (omnitraj::plan, plan.cpp) of an installed omnitraj, as a user's project would: cross-compiled for
# an MPS2 board that QEMU emulates, or natively, where board/host.cpp stands in for the board and
# the same programs print the same results.
#
#   cmake -S examples/firmware -B build/fw -DCMAKE_TOOLCHAIN_FILE=$PWD/cmake/toolchains/cortex-m7.cmake \
#     -DCMAKE_FIND_ROOT_PATH=<prefix of an omnitraj built with that toolchain> -DOMNITRAJ_BOARD=mps2-an500
#   qemu-system-arm -M mps2-an500 -nographic -semihosting-config enable=on,target=native \
#     -icount shift=0 -kernel build/fw/certify   (or build/fw/plan)
#
# scripts/firmware.sh (make firmware) builds and runs it on both boards and compares with the host.
cmake_minimum_required(VERSION 3.18)
project(omnitraj_firmware LANGUAGES C CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)  # as omnitraj's own build: the measures are of optimized code
endif()

find_package(omnitraj 0.1 CONFIG REQUIRED COMPONENTS trajectory plan)

# board: what a program needs of its board (board/board.h), as an object library so that the
# vector table is linked although nothing calls it.
if(CMAKE_CROSSCOMPILING)
  set(OMNITRAJ_BOARD mps2-an500 CACHE STRING "The board: mps2-an500 (Cortex-M7) or mps2-an386 (Cortex-M4)")
  set_property(CACHE OMNITRAJ_BOARD PROPERTY STRINGS mps2-an500 mps2-an386)
  set(board_dir ${CMAKE_CURRENT_SOURCE_DIR}/board)
  if(NOT EXISTS ${board_dir}/${OMNITRAJ_BOARD}.ld)
    message(FATAL_ERROR "OMNITRAJ_BOARD: no linker script board/${OMNITRAJ_BOARD}.ld")
  endif()
  add_library(board OBJECT board/mps2.c board/semihosting.c board/startup.c board/syscalls.c)
  target_link_options(board INTERFACE
    -nostartfiles "LINKER:-L,${board_dir}" "LINKER:-T,${OMNITRAJ_BOARD}.ld"
    -u _printf_float  # newlib-nano leaves printf's floating point out unless asked
    "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc"  # counted (syscalls.c)
    "LINKER:-Map=$<TARGET_PROPERTY:NAME>.map")
  set_property(TARGET board APPEND PROPERTY INTERFACE_LINK_DEPENDS
    ${board_dir}/${OMNITRAJ_BOARD}.ld ${board_dir}/sections.ld)
else()
  add_library(board OBJECT board/host.cpp)
endif()
target_include_directories(board PUBLIC board)
target_compile_options(board PRIVATE -Wall -Wextra)

# As firmware is built: without exceptions or RTTI, against the layers' firmware profile.
add_executable(certify certify.cpp)
target_link_libraries(certify PRIVATE board omnitraj::trajectory)
target_compile_options(certify PRIVATE -Wall -Wextra -fno-exceptions -fno-rtti)

add_executable(plan plan.cpp)
target_link_libraries(plan PRIVATE board omnitraj::plan)
target_compile_options(plan PRIVATE -Wall -Wextra -fno-exceptions -fno-rtti)
