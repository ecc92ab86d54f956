# Every example solves a problem, so all of them need the solver layer.
if(NOT OMNITRAJ_BUILD_SOLVER)
  return()
endif()
foreach(name 01_paper_scenario 02_firmware_loop 03_global_search 05_moving_obstacles 06_room_with_walls 07_two_robots
             08_replanning_loop 10_long_route 11_heading)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE omnitraj::omnitraj)
  add_test(NAME example.${name} COMMAND example_${name})
endforeach()
