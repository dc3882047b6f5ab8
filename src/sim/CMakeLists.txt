# formation_sim (formation::sim): the closed-loop simulation: leader program, sensors, controllers
# in the loop, metrics, the export of a run to the writers' form (result_export), and the size
# limits checked before a run (run_budget).
# The headers include scenario/, mpc/, reference/ and model/ headers and Eigen; qp/ headers only
# closed_loop.cpp and result_export.cpp.
formation_add_library(sim
  SOURCES leader_program.cpp closed_loop.cpp fault_injection.cpp convexity_check.cpp metrics.cpp
          metric_table.cpp formation_separation.cpp
          result_export.cpp result_datasets.cpp run_budget.cpp
          monte_carlo.cpp rank_select.cpp
  PUBLIC formation::scenario formation::mpc formation::reference formation::model Eigen3::Eigen
  PRIVATE formation::qp Threads::Threads)  # Monte Carlo's worker threads
# The follower's view of the leader (docs/model.md): the leader estimator, the datalink.
target_sources(formation_sim PRIVATE leader_estimator.cpp datalink.cpp linked_estimator.cpp
                                     leader_link.cpp)
