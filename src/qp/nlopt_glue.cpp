#include "formation/qp/nlopt_glue.hpp"

#include <nlopt.h>

namespace formation::qp {

QpStatus status_from_nlopt(int nlopt_result) {
  switch (static_cast<::nlopt_result>(nlopt_result)) {
    case NLOPT_SUCCESS:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
    case NLOPT_STOPVAL_REACHED:
      return QpStatus::kOptimal;
    case NLOPT_ROUNDOFF_LIMITED: return QpStatus::kRoundoffLimited;
    case NLOPT_MAXEVAL_REACHED: return QpStatus::kIterationLimit;
    case NLOPT_MAXTIME_REACHED: return QpStatus::kTimeLimit;
    default:  // FAILURE, INVALID_ARGS, OUT_OF_MEMORY, FORCED_STOP
      return QpStatus::kSolverFailure;
  }
}

}  // namespace formation::qp
