# formation_scenario (formation::scenario): the resolved scenario (scenario.hpp), shared by the
# loader (io) and the simulation (sim), and what a run produces for the writers (run_result.hpp).
# scenario.hpp holds the plant's and the controllers' settings and names (model/plant.hpp,
# mpc/mpc_settings.hpp, mpc/controller_kind.hpp) and Eigen vectors.
formation_add_library(scenario
  SOURCES scenario.cpp monte_carlo_settings.cpp variation.cpp feasibility_warnings.cpp
          formation_totals.cpp
  PUBLIC formation::mpc formation::model Eigen3::Eigen)
# The estimator's and the datalink's settings (docs/model.md), held by the scenario.
target_sources(formation_scenario PRIVATE link_settings.cpp)
