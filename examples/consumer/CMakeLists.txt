# A project that uses an *installed* omnitraj, as a downstream user would:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<omnitraj's install prefix>
# scripts/check_consumer.sh installs omnitraj into a temporary prefix and builds this against it.
cmake_minimum_required(VERSION 3.18)
project(omnitraj_consumer LANGUAGES CXX)

# ON: ask only for the light layer, which must configure and link where Ipopt is not found.
option(CONSUMER_TRAJECTORY_ONLY "Find and use only omnitraj::trajectory" OFF)

if(CONSUMER_TRAJECTORY_ONLY)
  find_package(omnitraj 0.1 CONFIG REQUIRED COMPONENTS trajectory)
else()
  find_package(omnitraj 0.1 CONFIG REQUIRED)
  # The solver layer, through the umbrella header <omnitraj/omnitraj.hpp>.
  add_executable(consumer_solve main.cpp)
  target_link_libraries(consumer_solve PRIVATE omnitraj::omnitraj)
endif()

# The light layer alone: Eigen, no Ipopt, LAPACK or Threads on its link line.
add_executable(consumer_trajectory trajectory.cpp)
target_link_libraries(consumer_trajectory PRIVATE omnitraj::trajectory)
