# The light layer's tests: Eigen only, so they build and run with OMNITRAJ_BUILD_SOLVER=OFF.
foreach(name polynomial extrema pieces)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE omnitraj::trajectory)
  add_test(NAME cpp.${name} COMMAND test_${name})
endforeach()

# Counts heap allocations where the headers promise none; replaces malloc and operator new, so each
# gets an executable of its own. Exit code 77: skipped (a sanitizer build owns malloc).
add_executable(test_allocations test_allocations.cpp)
target_link_libraries(test_allocations PRIVATE omnitraj::trajectory)
add_test(NAME cpp.allocations COMMAND test_allocations)
set_tests_properties(cpp.allocations PROPERTIES SKIP_RETURN_CODE 77)

# The planning layer's own math functions (cpp/src/plan/portable_math.hpp): a header, Eigen-free.
add_executable(test_portable_math test_portable_math.cpp)
target_include_directories(test_portable_math PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
add_test(NAME cpp.portable_math COMMAND test_portable_math)

# The installed package: install this build tree into a prefix inside it, build examples/consumer
# against that prefix.
if(OMNITRAJ_BUILD_SOLVER)
  set(layers both)
else()
  set(layers light)
endif()
add_test(NAME package.consumer
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_consumer.sh ${PROJECT_BINARY_DIR}/install-check ${layers}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 900)

if(NOT OMNITRAJ_BUILD_SOLVER)
  return()
endif()

# The solver layer's tests also reach its internals (cpp/src) and Ipopt's headers directly.
foreach(name reduced_nlp solver planner threads dense_ma27 ipopt_ma27 solver_allocations shortest_path routes space_time)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE omnitraj::omnitraj PkgConfig::IPOPT Threads::Threads)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
  add_test(NAME cpp.${name} COMMAND test_${name})
endforeach()
set_tests_properties(cpp.solver_allocations PROPERTIES SKIP_RETURN_CODE 77)
