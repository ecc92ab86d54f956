# The tests also reach the solver layer's internals (cpp/src) and Ipopt's headers directly.
foreach(name polynomial extrema reduced_nlp solver dense_ma27 ipopt_ma27)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE omnitraj PkgConfig::IPOPT Threads::Threads)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
  add_test(NAME cpp.${name} COMMAND test_${name})
endforeach()
