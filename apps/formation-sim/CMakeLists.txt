add_executable(formation-sim main.cpp run_command.cpp summary_table.cpp version.cpp)
target_include_directories(formation-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_C_INCLUDE_DIRS}
                           ${HDF5_INCLUDE_DIRS})
target_compile_definitions(formation-sim PRIVATE
    FORMATION_VERSION="${PROJECT_VERSION}"
    FORMATION_GIT_COMMIT="${FORMATION_GIT_COMMIT}"
    FORMATION_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
target_link_libraries(formation-sim PRIVATE formation::sim formation::scenario_io
                      formation::results_io NLopt::nlopt ${HDF5_C_LIBRARIES} CLI11::CLI11
                      formation_warnings)
