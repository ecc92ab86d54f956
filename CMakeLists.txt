cmake_minimum_required(VERSION 3.18)
# The one place the version is defined: pyproject.toml and version.hpp read it from here.
project(omnitraj VERSION 0.1.0 LANGUAGES CXX)

option(OMNITRAJ_BUILD_SOLVER "Build the solver layer (needs Ipopt); OFF: the light layer alone, Eigen only" ON)
option(OMNITRAJ_BUILD_TESTS "Build the C++ tests" ${PROJECT_IS_TOP_LEVEL})
option(OMNITRAJ_BUILD_EXAMPLES "Build the C++ examples" ${PROJECT_IS_TOP_LEVEL})
option(OMNITRAJ_BUILD_BENCHMARKS "Build the C++ benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(OMNITRAJ_BUILD_PYTHON "Build the Python extension (set by pip install .)" OFF)
if(OMNITRAJ_BUILD_PYTHON AND NOT OMNITRAJ_BUILD_SOLVER)
  message(FATAL_ERROR "OMNITRAJ_BUILD_PYTHON needs OMNITRAJ_BUILD_SOLVER")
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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
configure_file(cmake/version_config.hpp.in ${PROJECT_BINARY_DIR}/include/omnitraj/version_config.hpp)

# The light layer (cpp/*/trajectory): polynomials, exact extrema, trajectories, certificates. Eigen only.
add_library(omnitraj_trajectory STATIC
  cpp/src/trajectory/certificate.cpp
  cpp/src/trajectory/chebyshev.cpp
  cpp/src/trajectory/constraint.cpp
  cpp/src/trajectory/cost.cpp
  cpp/src/trajectory/extrema.cpp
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
target_compile_options(omnitraj_trajectory PRIVATE ${OMNITRAJ_WARNINGS})
set_target_properties(omnitraj_trajectory PROPERTIES EXPORT_NAME trajectory POSITION_INDEPENDENT_CODE ON)
add_library(omnitraj::trajectory ALIAS omnitraj_trajectory)
set(OMNITRAJ_TARGETS omnitraj_trajectory)

# The solver layer (cpp/*/solver): the reduced NLP and Ipopt, which appears nowhere else.
if(OMNITRAJ_BUILD_SOLVER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
  find_package(Threads REQUIRED)
  find_package(LAPACK REQUIRED)
  add_library(omnitraj STATIC
    cpp/src/plan/shortest_path.cpp
    cpp/src/solver/dense_ma27.cpp
    cpp/src/solver/dense_qp.cpp
    cpp/src/solver/diagnosis.cpp
    cpp/src/solver/global_search.cpp
    cpp/src/solver/hint.cpp
    cpp/src/solver/ipopt_adapter.cpp
    cpp/src/solver/local_solve.cpp
    cpp/src/solver/minimum_time.cpp
    cpp/src/solver/planner.cpp
    cpp/src/solver/proofs.cpp
    cpp/src/solver/reduced_nlp.cpp
    cpp/src/solver/roadmap.cpp
    cpp/src/solver/solver.cpp
    cpp/src/solver/sqp.cpp
    cpp/src/solver/starting_points.cpp
    cpp/src/solver/status.cpp)
  target_include_directories(omnitraj PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
  target_link_libraries(omnitraj PUBLIC omnitraj_trajectory PRIVATE PkgConfig::IPOPT LAPACK::LAPACK Threads::Threads)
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
      PATTERN solver EXCLUDE PATTERN omnitraj.hpp EXCLUDE)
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
