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
# The steps of those pieces never allocate: glibc's malloc family interposed (not in the sanitizer
# build, whose allocator owns it) and Eigen's guard armed on their own sources (as
# tests/mpc/CMakeLists.txt builds test_no_allocation).
if(NOT FORMATION_SANITIZE)
  set(src ${PROJECT_SOURCE_DIR}/src)
  formation_add_test(test_link_no_allocation
    SOURCES link_no_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp
            ${src}/model/unicycle.cpp ${src}/scenario/link_settings.cpp
            ${src}/sim/leader_estimator.cpp
            ${src}/sim/datalink.cpp ${src}/sim/linked_estimator.cpp ${src}/sim/leader_link.cpp
    LIBS Eigen3::Eigen)
  target_include_directories(test_link_no_allocation PRIVATE ${FORMATION_INCLUDE_ROOT}
                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(test_link_no_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(test_link_no_allocation PRIVATE -UNDEBUG)
  target_compile_features(test_link_no_allocation PRIVATE cxx_std_17)
endif()
