add_executable(bench_solve bench_solve.cpp)
target_link_libraries(bench_solve PRIVATE omnitraj::omnitraj)
