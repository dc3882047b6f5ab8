# The resolved scenario (shared by the loader and the simulation).
add_library(formation_scenario scenario.cpp)
add_library(formation::scenario ALIAS formation_scenario)
target_include_directories(formation_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
# formation::mpc: the controller names (mpc/controller_kind.hpp) the scenario's `controllers` take.
target_link_libraries(formation_scenario PUBLIC formation::mpc Eigen3::Eigen
                      PRIVATE formation_warnings)
target_compile_features(formation_scenario PUBLIC cxx_std_17)

# The closed-loop simulation: leader program, sensors, controllers in the loop, metrics.
add_library(formation_sim leader_program.cpp closed_loop.cpp fault_injection.cpp convexity_check.cpp
                          metrics.cpp result_export.cpp)
add_library(formation::sim ALIAS formation_sim)
target_include_directories(formation_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(formation_sim PUBLIC formation::scenario formation::mpc formation::model
                      Eigen3::Eigen PRIVATE formation_warnings)
target_compile_features(formation_sim PUBLIC cxx_std_17)
