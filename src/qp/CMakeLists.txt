# formation_qp (formation::qp): the dense QP (docs/model.md) and its two backends,
#   ActiveSetSolver   our Goldfarb-Idnani dual active-set method (default, allocation-free solve)
#   NloptSlsqpSolver  the same QP through NLopt's SLSQP (slow reference backend)
# plus KKT residuals for tests and debug checks.
# Eigen appears in the public headers; NLopt only in nlopt_solver.cpp and nlopt_glue.cpp (the
# headers hold an opaque pointer or an int), so it stays private.
formation_add_library(qp
  SOURCES qp_problem.cpp active_set_solver.cpp active_set_warm_start.cpp nlopt_solver.cpp
          nlopt_glue.cpp kkt.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE NLopt::nlopt)
