# formation_qp (formation::qp): the dense QP (docs/model.md) and its two backends,
#   ActiveSetSolver   our Goldfarb-Idnani dual active-set method (default, allocation-free solve)
#   NloptSlsqpSolver  the same QP through NLopt's SLSQP (slow reference backend)
# plus KKT residuals for tests and debug checks.
add_library(formation_qp
  qp_problem.cpp
  active_set_solver.cpp
  active_set_warm_start.cpp
  nlopt_solver.cpp
  nlopt_glue.cpp
  kkt.cpp)
add_library(formation::qp ALIAS formation_qp)
target_include_directories(formation_qp PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Eigen appears in the public headers; NLopt only in nlopt_solver.cpp and nlopt_glue.cpp (the
# headers hold an opaque pointer or an int), so it stays private.
target_link_libraries(formation_qp PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt formation_warnings)
target_compile_features(formation_qp PUBLIC cxx_std_17)
