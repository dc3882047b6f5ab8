#include "formation/sim/fault_injection.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "formation/mpc/controller_factory.hpp"
#include "formation/qp/forwarding_solver.hpp"

namespace formation {
namespace {

/// The steps of "[name:]k1,k2" when it applies to `kind` (empty otherwise or when malformed).
std::vector<int> fault_steps(const char* env_name, ControllerKind kind) {
  const char* raw = std::getenv(env_name);
  if (raw == nullptr) return {};
  std::string text(raw);
  const auto colon = text.find(':');
  if (colon != std::string::npos) {
    if (text.substr(0, colon) != to_string(kind)) return {};
    text = text.substr(colon + 1);
  }
  std::vector<int> steps;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const long k = std::strtol(item.c_str(), &end, 10);
    if (end != item.c_str() && *end == '\0' && k >= 0 && k <= std::numeric_limits<int>::max()) {
      steps.push_back(static_cast<int>(k));
    }
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

/// Wraps the configured backend; its solve number k (= control step k, one solve per step)
/// reports kInfeasible when k is listed. Allocation-free in solve().
class InfeasibleOnStepsSolver final : public qp::ForwardingSolver {
 public:
  InfeasibleOnStepsSolver(std::unique_ptr<qp::QpSolver> inner, std::vector<int> steps)
      : ForwardingSolver(std::move(inner)), steps_(std::move(steps)) {}
  qp::QpStatus solve(const qp::QpProblem& problem, qp::QpSolution& solution) override {
    const qp::QpStatus status = inner().solve(problem, solution);
    const int k = calls_++;
    if (std::binary_search(steps_.begin(), steps_.end(), k)) return qp::QpStatus::kInfeasible;
    return status;
  }

 private:
  std::vector<int> steps_;
  int calls_ = 0;
};

}  // namespace

FaultPlan fault_plan(ControllerKind kind) {
  FaultPlan plan;
  plan.infeasible_steps = fault_steps("FORMATION_FAULT_QP_INFEASIBLE_STEPS", kind);
  const std::vector<int> nonfinite = fault_steps("FORMATION_FAULT_NONFINITE_STEP", kind);
  if (!nonfinite.empty()) plan.nonfinite_step = nonfinite.front();
  return plan;
}

std::unique_ptr<FormationController> make_controller_with_faults(
    const ControllerConfig& config, const FaultPlan& faults,
    const std::function<std::unique_ptr<qp::QpSolver>(std::unique_ptr<qp::QpSolver>)>& wrap) {
  // A controller that builds its own QP backend (NMPC's SQP, several QPs a step): neither the QP
  // fault nor `wrap` reaches it.
  if (!capabilities(config.kind).uses_qp_backend) return make_controller(config);
  if (faults.infeasible_steps.empty() && !wrap) return make_controller(config);
  std::unique_ptr<qp::QpSolver> backend = make_qp_solver(config.mpc);
  if (!faults.infeasible_steps.empty()) {
    backend = std::make_unique<InfeasibleOnStepsSolver>(std::move(backend), faults.infeasible_steps);
  }
  if (wrap) backend = wrap(std::move(backend));
  return make_controller(config, std::move(backend));
}

}  // namespace formation
