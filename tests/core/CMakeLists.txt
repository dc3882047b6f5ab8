formation_add_test(test_core
  SOURCES model_test.cpp model_set_test.cpp condensed_qp_test.cpp leader_program_test.cpp
          metrics_test.cpp
  LIBS formation::sim)
formation_add_test(test_closed_loop SOURCES closed_loop_test.cpp
  LIBS formation::sim formation::scenario_io)
# It interposes glibc's malloc family to count allocations, which AddressSanitizer's own
# allocator owns: not built in the sanitizer build (FORMATION_SANITIZE, issue 5).
if(NOT FORMATION_SANITIZE)
  formation_add_test(test_no_allocation SOURCES no_allocation_test.cpp LIBS formation::mpc)
endif()
