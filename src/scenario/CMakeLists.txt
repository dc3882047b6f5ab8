# formation_scenario (formation::scenario): the resolved scenario (scenario.hpp), shared by the
# loader (io) and the simulation (sim), and what a run produces for the writers (run_result.hpp).
add_library(formation_scenario scenario.cpp monte_carlo_settings.cpp variation.cpp)
add_library(formation::scenario ALIAS formation_scenario)
target_include_directories(formation_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
# scenario.hpp holds the plant's and the controllers' settings and names (model/plant.hpp,
# mpc/mpc_settings.hpp, mpc/controller_kind.hpp) and Eigen vectors.
target_link_libraries(formation_scenario PUBLIC formation::mpc formation::model Eigen3::Eigen
                      PRIVATE formation_warnings)
target_compile_features(formation_scenario PUBLIC cxx_std_17)
