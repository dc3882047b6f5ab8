#pragma once
// A dense, strictly convex quadratic program and the outcome of solving it.
//
//   minimize    0.5 x' H x + g' x
//   subject to  lb <= x <= ub          (bounds; +-infinity where absent)
//               cl <= C x <= cu        (general two-sided rows; +-infinity where absent)
//
// Multiplier convention (as OSQP's): one multiplier per bound and per row, positive when the
// upper side is active, negative when the lower side is, zero when inactive, so that at the
// optimum  H x + g + y_bounds + C' y_rows = 0.

#include <Eigen/Core>

namespace formation::qp {

/// Outcome of a solve: a value, never an exception. 0 is optimal. The names are the result
/// file's solver/status_names (docs/result-format.md).
enum class QpStatus : int {
  kOptimal = 0,
  kInfeasible = 1,        // the constraints admit no point (or lb > ub somewhere)
  kIterationLimit = 2,    // stopped at max_iterations
  kNumericalError = 3,    // a factorization broke down, the Hessian is not positive definite, NaN
  kRoundoffLimited = 4,   // NLopt's NLOPT_ROUNDOFF_LIMITED
  kSolverFailure = 5,     // any other failure reported by a backend
  kTimeLimit = 6,         // stopped at a wall-clock cap (NMPC's mpc.nmpc_max_time_s)
};

inline constexpr int kNumQpStatuses = 7;

/// Short lowercase name ("optimal", "infeasible", ...), stable: stored in result files.
const char* to_string(QpStatus status);

/// Whether the returned x is an optimal point that may be applied.
inline bool is_optimal(QpStatus status) { return status == QpStatus::kOptimal; }

struct QpProblem {
  Eigen::MatrixXd H;   // n x n, symmetric positive definite
  Eigen::VectorXd g;   // n
  Eigen::VectorXd lb;  // n
  Eigen::VectorXd ub;  // n
  Eigen::MatrixXd C;   // m x n (m may be 0)
  Eigen::VectorXd cl;  // m
  Eigen::VectorXd cu;  // m

  int num_variables() const { return static_cast<int>(g.size()); }
  int num_rows() const { return static_cast<int>(C.rows()); }
  /// Every member sized for num_variables() and num_rows() (C may be 0 x anything when m = 0).
  bool shapes_consistent() const;
  /// Allocates every member for n variables and m rows, bounds open, C zero.
  void resize(int n, int m);
};

struct QpSolution {
  Eigen::VectorXd x;          // n
  Eigen::VectorXd y_bounds;   // n
  Eigen::VectorXd y_rows;     // m
  double objective = 0.0;     // 0.5 x'Hx + g'x at x
  int iterations = 0;
  QpStatus status = QpStatus::kSolverFailure;

  void resize(int n, int m);
};

/// Which side of each bound and row is active: -1 the lower side, +1 the upper side, 0 neither
/// (an equality, lo == up, is reported as -1). A warm start's guess and a solve's outcome.
struct QpActiveSet {
  Eigen::VectorXi bounds;  // n
  Eigen::VectorXi rows;    // m

  void resize(int n, int m) {
    bounds.setZero(n);
    rows.setZero(m);
  }
  void clear() {
    bounds.setZero();
    rows.setZero();
  }
};

struct QpSettings {
  int max_iterations = 1000;  // an iteration cap, not a time cap: output must not depend on the machine
};

/// Interface shared by the backends. setup() may allocate; solve() on a problem of the sizes
/// given to setup() must not allocate (the control loop calls it every step).
class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual void setup(int num_variables, int num_rows) = 0;
  virtual QpStatus solve(const QpProblem& problem, QpSolution& solution) = 0;
  virtual const char* name() const = 0;

  /// Warm start: a guess of the next solve's optimal active set (sizes as in setup()). A backend
  /// may use it to go faster; its result must not depend on it beyond round-off. Default: ignored.
  virtual void set_warm_start(const QpActiveSet& guess) { (void)guess; }
  /// Forget the guess: the next solve starts cold.
  virtual void clear_warm_start() {}
  /// The active set at the optimum of the last successful solve, into `out` (already sized);
  /// false when the backend does not know it (out untouched).
  virtual bool active_set(QpActiveSet& out) const {
    (void)out;
    return false;
  }
};

}  // namespace formation::qp
