# formation_mpc (formation::mpc): the controllers of docs/model.md, one per file, and the pieces
# they share (step memory, feedback correction, cost, constraints, the QP step, the factory).
formation_add_library(mpc
  SOURCES controller_kind.cpp controller_base.cpp controller_factory.cpp step_memory.cpp
          input_constraints.cpp tracking_cost.cpp condensed_qp.cpp affine_condensed_qp.cpp
          qp_step.cpp structured_qp.cpp structured_step.cpp model_set_controller.cpp
          ampc_controller.cpp nmpc_cost.cpp nmpc_sqp.cpp nmpc_controller.cpp
  PUBLIC formation::reference formation::qp formation::model Eigen3::Eigen
  PRIVATE NLopt::nlopt)
