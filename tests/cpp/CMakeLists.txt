foreach(name polynomial extrema reduced_nlp solver)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE omnitraj)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
  add_test(NAME cpp.${name} COMMAND test_${name})
endforeach()
# The reduced NLP's internals are tested directly; they live in the solver library.
