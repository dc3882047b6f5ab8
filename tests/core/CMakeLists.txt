formation_add_test(test_core
  SOURCES model_test.cpp model_set_test.cpp condensed_qp_test.cpp leader_program_test.cpp
          metrics_test.cpp
  LIBS formation::sim)
formation_add_test(test_closed_loop SOURCES closed_loop_test.cpp
  LIBS formation::sim formation::scenario_io)
# It interposes glibc's malloc family to count allocations, which AddressSanitizer's own
# allocator owns: not built in the sanitizer build (FORMATION_SANITIZE).
# It also compiles the controller's sources itself with EIGEN_RUNTIME_NO_MALLOC and assertions on
# (-UNDEBUG: Eigen's guard is an eigen_assert), so every Eigen function in the binary carries the
# guard (no ODR mix with the library build).
if(NOT FORMATION_SANITIZE)
  set(src ${PROJECT_SOURCE_DIR}/src)
  formation_add_test(test_no_allocation
    SOURCES no_allocation_test.cpp
            ${src}/model/relative.cpp ${src}/model/unicycle.cpp
            ${src}/reference/reference.cpp ${src}/reference/model_set.cpp
            ${src}/qp/qp_problem.cpp ${src}/qp/active_set_solver.cpp
            ${src}/qp/active_set_warm_start.cpp ${src}/qp/nlopt_solver.cpp
            ${src}/mpc/condensed_qp.cpp ${src}/mpc/affine_condensed_qp.cpp ${src}/mpc/controller.cpp
            ${src}/mpc/applied_command.cpp
            ${src}/model/linearization.cpp ${src}/model/relative_step.cpp
    LIBS Eigen3::Eigen NLopt::nlopt)
  target_include_directories(test_no_allocation PRIVATE ${src})
  target_compile_definitions(test_no_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(test_no_allocation PRIVATE -UNDEBUG)
  target_compile_features(test_no_allocation PRIVATE cxx_std_17)
endif()

formation_add_test(test_plant SOURCES plant_test.cpp LIBS formation::model)
# AMPC building blocks: successive linearization and the affine condensing.
formation_add_test(test_ampc SOURCES linearization_test.cpp affine_condensed_qp_test.cpp
  LIBS formation::mpc formation::model)
# NMPC: the exact relative one-sample map and the NLopt-based controller.
formation_add_test(test_nmpc SOURCES nmpc_test.cpp relative_step_test.cpp
  LIBS formation::mpc formation::model)
formation_add_test(test_formation SOURCES formation_test.cpp
  LIBS formation::sim formation::scenario_io)
