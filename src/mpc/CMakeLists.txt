# formation_mpc (formation::mpc): the controllers of docs/model.md, one per file, and the pieces
# they share (step memory, feedback correction, cost, constraints, the QP step, the factory).
add_library(formation_mpc
  controller_kind.cpp controller_base.cpp controller_factory.cpp step_memory.cpp
  input_constraints.cpp tracking_cost.cpp
  condensed_qp.cpp affine_condensed_qp.cpp qp_step.cpp structured_qp.cpp structured_step.cpp
  model_set_controller.cpp ampc_controller.cpp
  nmpc_cost.cpp nmpc_controller.cpp)
add_library(formation::mpc ALIAS formation_mpc)
target_include_directories(formation_mpc PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(formation_mpc PUBLIC formation::reference formation::qp formation::model
                      Eigen3::Eigen PRIVATE NLopt::nlopt formation_warnings)
target_compile_features(formation_mpc PUBLIC cxx_std_17)
