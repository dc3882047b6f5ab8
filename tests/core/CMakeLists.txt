formation_add_test(test_core
  SOURCES model_test.cpp model_set_test.cpp condensed_qp_test.cpp leader_program_test.cpp
          metrics_test.cpp
  LIBS formation::sim)
formation_add_test(test_closed_loop SOURCES closed_loop_test.cpp
  LIBS formation::sim formation::scenario_io)
formation_add_test(test_no_allocation SOURCES no_allocation_test.cpp LIBS formation::mpc)
