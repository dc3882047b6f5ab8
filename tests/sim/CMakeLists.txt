# src/sim: the leader program, metrics, the closed loop and formations.
formation_add_test(test_sim
  SOURCES leader_program_test.cpp metrics_test.cpp closed_loop_test.cpp formation_test.cpp
          record_reuse_test.cpp rank_select_test.cpp result_datasets_test.cpp run_budget_test.cpp
          metric_table_test.cpp
  LIBS formation::sim formation::scenario_io)
