# src/sim: the leader program, metrics, the closed loop and formations.
formation_add_test(test_sim
  SOURCES leader_program_test.cpp metrics_test.cpp closed_loop_test.cpp formation_test.cpp
          record_reuse_test.cpp rank_select_test.cpp result_datasets_test.cpp run_budget_test.cpp
          metric_table_test.cpp closed_loop_link_test.cpp
  LIBS formation::sim formation::scenario_io)
# The leader-state estimator and the datalink (library pieces; fixtures by make_kalman_fixtures.py).
formation_add_test(test_leader_link
  SOURCES leader_estimator_test.cpp datalink_test.cpp leader_link_test.cpp
  LIBS formation::sim)
# The steps of those pieces never allocate (formation_add_no_allocation_test, tests/CMakeLists.txt).
set(src ${PROJECT_SOURCE_DIR}/src)
formation_add_no_allocation_test(test_link_no_allocation
  SOURCES link_no_allocation_test.cpp ${src}/model/unicycle.cpp ${src}/scenario/link_settings.cpp
          ${src}/sim/leader_estimator.cpp ${src}/sim/datalink.cpp ${src}/sim/linked_estimator.cpp
          ${src}/sim/leader_link.cpp
  LIBS Eigen3::Eigen)
