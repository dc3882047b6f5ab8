# Two programs built against an installed formation-sim (docs/library.md, examples/README.md):
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-examples
cmake_minimum_required(VERSION 3.18)
project(formation_examples LANGUAGES C CXX)  # C: for FindHDF5, see docs/library.md

find_package(formation 0.1 CONFIG REQUIRED)

# A scenario file flown through the library; without arguments the installed paper scenario.
add_executable(fly_scenario fly_scenario.cpp)
target_link_libraries(fly_scenario PRIVATE formation::formation)
target_compile_definitions(fly_scenario PRIVATE
    FORMATION_DEFAULT_SCENARIO="${formation_SCENARIO_DIR}/paper_turn.yaml")

# The MMPC controller in a loop of our own with a plant of our own: formation::mpc alone.
add_executable(mmpc_own_loop mmpc_own_loop.cpp)
target_link_libraries(mmpc_own_loop PRIVATE formation::mpc)

foreach(example fly_scenario mmpc_own_loop)
  target_compile_features(${example} PRIVATE cxx_std_17)
  target_compile_options(${example} PRIVATE -Wall -Wextra -Wpedantic)
endforeach()
