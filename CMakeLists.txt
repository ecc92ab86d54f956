cmake_minimum_required(VERSION 3.18)
# The one place the version is defined: pyproject.toml and version.hpp read it from here.
project(omnitraj VERSION 0.1.0 LANGUAGES CXX)

option(OMNITRAJ_BUILD_SOLVER "Build the Ipopt layer (needs Ipopt); OFF: the light and planning layers alone, Eigen only" ON)
# The firmware profile (the Cortex-M toolchain files' default): the light and planning layers built
# with -fno-exceptions -fno-rtti, misuse reported by status (invalid_input.hpp) instead of thrown.
option(OMNITRAJ_EXCEPTIONS "Misuse throws InvalidInput; OFF: the firmware profile, without exceptions or RTTI" ON)
# Cross-compiled (cmake/toolchains), a program needs a board's start-up code to link and an
# emulator to run: the tests, examples and benchmarks are host programs, examples/firmware the target's.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_CROSSCOMPILING)
  set(OMNITRAJ_HOST_PROGRAMS ON)
else()
  set(OMNITRAJ_HOST_PROGRAMS OFF)
endif()
option(OMNITRAJ_BUILD_TESTS "Build the C++ tests" ${OMNITRAJ_HOST_PROGRAMS})
option(OMNITRAJ_BUILD_EXAMPLES "Build the C++ examples" ${OMNITRAJ_HOST_PROGRAMS})
option(OMNITRAJ_BUILD_BENCHMARKS "Build the C++ benchmark programs" ${OMNITRAJ_HOST_PROGRAMS})
option(OMNITRAJ_BUILD_PYTHON "Build the Python extension (set by pip install .)" OFF)
if(OMNITRAJ_BUILD_PYTHON AND NOT OMNITRAJ_BUILD_SOLVER)
  message(FATAL_ERROR "OMNITRAJ_BUILD_PYTHON needs OMNITRAJ_BUILD_SOLVER")
endif()
if(OMNITRAJ_BUILD_SOLVER AND NOT OMNITRAJ_EXCEPTIONS)
  message(FATAL_ERROR "OMNITRAJ_EXCEPTIONS=OFF is the firmware profile of the light and planning layers: "
                      "it needs OMNITRAJ_BUILD_SOLVER=OFF (Ipopt and Python report through exceptions)")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
if(MSVC)
  set(OMNITRAJ_WARNINGS /W4)
else()
  set(OMNITRAJ_WARNINGS -Wall -Wextra -Wpedantic)
endif()
# The layers' own flags: their warnings, and the firmware profile's.
set(OMNITRAJ_LAYER_FLAGS ${OMNITRAJ_WARNINGS})
if(NOT OMNITRAJ_EXCEPTIONS)
  list(APPEND OMNITRAJ_LAYER_FLAGS -fno-exceptions -fno-rtti)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
configure_file(cmake/version_config.hpp.in ${PROJECT_BINARY_DIR}/include/omnitraj/version_config.hpp)

# The light layer (cpp/*/trajectory): polynomials, exact extrema, trajectories, certificates. Eigen only.
add_library(omnitraj_trajectory STATIC
  cpp/src/trajectory/certificate.cpp
  cpp/src/trajectory/certifier.cpp
  cpp/src/trajectory/chebyshev.cpp
  cpp/src/trajectory/constraint.cpp
  cpp/src/trajectory/cost.cpp
  cpp/src/trajectory/extrema.cpp
  cpp/src/trajectory/hessenberg.cpp
  cpp/src/trajectory/invalid_input.cpp
  cpp/src/trajectory/paper.cpp
  cpp/src/trajectory/polynomial.cpp
  cpp/src/trajectory/problem.cpp
  cpp/src/trajectory/trajectory.cpp)
target_include_directories(omnitraj_trajectory PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(omnitraj_trajectory PUBLIC Eigen3::Eigen)
target_compile_features(omnitraj_trajectory PUBLIC cxx_std_17)
target_compile_options(omnitraj_trajectory PRIVATE ${OMNITRAJ_LAYER_FLAGS})
set_target_properties(omnitraj_trajectory PROPERTIES EXPORT_NAME trajectory)
# Position independent for the Python extension; bare-metal firmware links at fixed addresses.
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set_target_properties(omnitraj_trajectory PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
add_library(omnitraj::trajectory ALIAS omnitraj_trajectory)
set(OMNITRAJ_TARGETS omnitraj_trajectory)

# The planning layer (cpp/*/plan): the reduced NLP, the own SQP engine, starting points, proofs,
# the global search, solve() and Planner. Eigen only, so that firmware can plan on board.
# Bare metal (CMAKE_SYSTEM_NAME Generic) has no threads: parallel.hpp then runs the global search's
# and solve_many's work on the calling thread, and nothing links a thread library (CMake's check
# there only compiles, so it would claim one).
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  find_package(Threads)
endif()
if(Threads_FOUND)
  set(OMNITRAJ_PLAN_THREADS ON)
else()
  set(OMNITRAJ_PLAN_THREADS OFF)
endif()
add_library(omnitraj_plan STATIC
  cpp/src/plan/dense_qp.cpp
  cpp/src/plan/diagnosis.cpp
  cpp/src/plan/distance_bound.cpp
  cpp/src/plan/global_search.cpp
  cpp/src/plan/grid.cpp
  cpp/src/plan/heading_plan.cpp
  cpp/src/plan/hint.cpp
  cpp/src/plan/local_engine.cpp
  cpp/src/plan/local_solve.cpp
  cpp/src/plan/minimum_time.cpp
  cpp/src/plan/planner.cpp
  cpp/src/plan/portfolio.cpp
  cpp/src/plan/proofs.cpp
  cpp/src/plan/reduced_nlp.cpp
  cpp/src/plan/roadmap.cpp
  cpp/src/plan/route.cpp
  cpp/src/plan/rung.cpp
  cpp/src/plan/shortest_path.cpp
  cpp/src/plan/solve.cpp
  cpp/src/plan/space_time.cpp
  cpp/src/plan/sqp.cpp
  cpp/src/plan/start.cpp
  cpp/src/plan/starting_points.cpp
  cpp/src/plan/status.cpp)
target_include_directories(omnitraj_plan PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
target_link_libraries(omnitraj_plan PUBLIC omnitraj_trajectory)
if(OMNITRAJ_PLAN_THREADS)
  target_link_libraries(omnitraj_plan PRIVATE Threads::Threads)
endif()
target_compile_options(omnitraj_plan PRIVATE ${OMNITRAJ_LAYER_FLAGS})
set_target_properties(omnitraj_plan PROPERTIES EXPORT_NAME plan)
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set_target_properties(omnitraj_plan PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
add_library(omnitraj::plan ALIAS omnitraj_plan)
list(APPEND OMNITRAJ_TARGETS omnitraj_plan)

# The Ipopt layer (cpp/src/ipopt): the Ipopt engine, which appears nowhere else.
if(OMNITRAJ_BUILD_SOLVER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
  find_package(LAPACK REQUIRED)
  add_library(omnitraj STATIC
    cpp/src/ipopt/dense_ma27.cpp
    cpp/src/ipopt/ipopt_adapter.cpp
    cpp/src/ipopt/ipopt_engine.cpp)
  target_include_directories(omnitraj PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
  target_link_libraries(omnitraj PUBLIC omnitraj_plan PRIVATE PkgConfig::IPOPT LAPACK::LAPACK)
  target_compile_options(omnitraj PRIVATE ${OMNITRAJ_WARNINGS})
  set_target_properties(omnitraj PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_library(omnitraj::omnitraj ALIAS omnitraj)
  list(APPEND OMNITRAJ_TARGETS omnitraj)
endif()

if(OMNITRAJ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
if(OMNITRAJ_BUILD_EXAMPLES)
  enable_testing()
  add_subdirectory(examples)
endif()
if(OMNITRAJ_BUILD_BENCHMARKS AND OMNITRAJ_BUILD_SOLVER)
  add_subdirectory(tests/benchmarks)
endif()

if(OMNITRAJ_BUILD_PYTHON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(nanobind CONFIG REQUIRED)
  nanobind_add_module(_core NB_STATIC python/bindings/core.cpp python/bindings/functions.cpp
    python/bindings/options.cpp python/bindings/planner.cpp python/bindings/problem.cpp python/bindings/results.cpp)
  target_link_libraries(_core PRIVATE omnitraj)
  install(TARGETS _core LIBRARY DESTINATION omnitraj)
  # Type stubs for the wheel, generated from the module just built, imported as the top-level
  # module `_core` from its build directory: imported as `omnitraj._core`, Python would find an
  # installed omnitraj package first and describe that, not this build.
  nanobind_add_stub(omnitraj_stub
    MODULE _core
    OUTPUT _core.pyi
    PYTHON_PATH $<TARGET_FILE_DIR:_core>
    PATTERN_FILE ${PROJECT_SOURCE_DIR}/cmake/stub_patterns.txt
    DEPENDS _core
    MARKER_FILE py.typed)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi ${CMAKE_CURRENT_BINARY_DIR}/py.typed DESTINATION omnitraj)
else()
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS ${OMNITRAJ_TARGETS} EXPORT omnitrajTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(OMNITRAJ_BUILD_SOLVER)
    install(DIRECTORY cpp/include/omnitraj DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  else()
    install(DIRECTORY cpp/include/omnitraj DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
      PATTERN ipopt.hpp EXCLUDE PATTERN omnitraj.hpp EXCLUDE)
  endif()
  install(FILES ${PROJECT_BINARY_DIR}/include/omnitraj/version_config.hpp
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/omnitraj)
  install(EXPORT omnitrajTargets NAMESPACE omnitraj:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnitraj)
  configure_package_config_file(cmake/omnitrajConfig.cmake.in ${PROJECT_BINARY_DIR}/omnitrajConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnitraj)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/omnitrajConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/omnitrajConfig.cmake ${PROJECT_BINARY_DIR}/omnitrajConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnitraj)
endif()
