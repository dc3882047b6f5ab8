# src/mpc: the condensings (SMPC/MMPC and AMPC), NMPC, and the allocation-free control step.
formation_add_test(test_mpc
  SOURCES condensed_qp_test.cpp affine_condensed_qp_test.cpp nmpc_test.cpp nmpc_sqp_test.cpp
          structured_qp_test.cpp
  LIBS formation::mpc formation::model)
# It interposes glibc's malloc family to count allocations, which AddressSanitizer's own
# allocator owns: not built in the sanitizer build (FORMATION_SANITIZE, docs/testing.md).
# It also compiles the controllers' sources itself with EIGEN_RUNTIME_NO_MALLOC and assertions on
# (-UNDEBUG: Eigen's guard is an eigen_assert), so every Eigen function in the binary carries the
# guard (no ODR mix with the library build).
if(NOT FORMATION_SANITIZE)
  set(src ${PROJECT_SOURCE_DIR}/src)  # sources; headers through ${FORMATION_INCLUDE_ROOT}
  formation_add_test(test_no_allocation
    SOURCES no_allocation_test.cpp
            ${src}/model/relative.cpp ${src}/model/unicycle.cpp ${src}/model/relative_step.cpp
            ${src}/model/linear_model.cpp
            ${src}/reference/reference.cpp ${src}/reference/model_set.cpp
            ${src}/qp/qp_problem.cpp ${src}/qp/active_set_solver.cpp
            ${src}/qp/active_set_warm_start.cpp ${src}/qp/nlopt_solver.cpp
            ${src}/qp/nlopt_glue.cpp
            ${src}/mpc/controller_kind.cpp ${src}/mpc/controller_base.cpp
            ${src}/mpc/controller_factory.cpp
            ${src}/mpc/step_memory.cpp ${src}/mpc/input_constraints.cpp
            ${src}/mpc/tracking_cost.cpp ${src}/mpc/condensed_qp.cpp
            ${src}/mpc/affine_condensed_qp.cpp ${src}/mpc/qp_step.cpp
            ${src}/mpc/structured_qp.cpp ${src}/mpc/structured_step.cpp
            ${src}/mpc/model_set_controller.cpp ${src}/mpc/ampc_controller.cpp
            ${src}/mpc/nmpc_cost.cpp ${src}/mpc/nmpc_sqp.cpp ${src}/mpc/nmpc_controller.cpp
    LIBS Eigen3::Eigen NLopt::nlopt)
  target_include_directories(test_no_allocation PRIVATE ${FORMATION_INCLUDE_ROOT})
  target_compile_definitions(test_no_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(test_no_allocation PRIVATE -UNDEBUG)
  target_compile_features(test_no_allocation PRIVATE cxx_std_17)
endif()
