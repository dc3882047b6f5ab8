#pragma once
// A QP backend that wraps another and forwards everything to it: the base for decorators that
// watch or alter solves (recording instances for benchmarks, injecting faults in tests) while the
// wrapped backend, warm start included, behaves exactly as it would unwrapped.

#include <memory>
#include <utility>

#include "formation/qp/qp_problem.hpp"

namespace formation::qp {

class ForwardingSolver : public QpSolver {
 public:
  explicit ForwardingSolver(std::unique_ptr<QpSolver> inner) : inner_(std::move(inner)) {}

  void setup(int num_variables, int num_rows) override { inner_->setup(num_variables, num_rows); }
  QpStatus solve(const QpProblem& problem, QpSolution& solution) override {
    return inner_->solve(problem, solution);
  }
  const char* name() const override { return inner_->name(); }
  void set_warm_start(const QpActiveSet& guess) override { inner_->set_warm_start(guess); }
  void clear_warm_start() override { inner_->clear_warm_start(); }
  bool active_set(QpActiveSet& out) const override { return inner_->active_set(out); }

 protected:
  QpSolver& inner() { return *inner_; }

 private:
  std::unique_ptr<QpSolver> inner_;
};

}  // namespace formation::qp
