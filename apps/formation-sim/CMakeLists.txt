# The formation-sim command line. Sources by concern, each list in its own fragment:
#   run.cmake       run and check (main.cpp, run_command, summary table, version)
#   analysis.cmake  compare and diff
add_executable(formation-sim)
include(${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/analysis.cmake)
target_include_directories(formation-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_C_INCLUDE_DIRS}
                           ${HDF5_INCLUDE_DIRS})
target_compile_definitions(formation-sim PRIVATE
    FORMATION_VERSION="${PROJECT_VERSION}"
    FORMATION_GIT_COMMIT="${FORMATION_GIT_COMMIT}"
    FORMATION_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
target_link_libraries(formation-sim PRIVATE formation::sim formation::scenario_io
                      formation::results_io NLopt::nlopt ${HDF5_C_LIBRARIES} CLI11::CLI11
                      formation_warnings)
