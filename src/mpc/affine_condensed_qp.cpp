#include "formation/mpc/affine_condensed_qp.hpp"

#include <stdexcept>
#include <string>

#include "formation/mpc/condensed_qp.hpp"  // fill_input_terms: the bounds, rows and input penalties
#include "formation/mpc/tracking_cost.hpp"

namespace formation {

namespace {

// Model of transition m: one per transition, or the single one for all.
const LinearModel& model_of(const AffinePrediction& p, int m) {
  return p.models.size() == 1 ? p.models.front() : p.models[static_cast<std::size_t>(m)];
}

[[noreturn]] void size_error(const char* what, Eigen::Index expected, Eigen::Index found) {
  throw std::invalid_argument(std::string("AffineCondensedQp::build: ") + what + ": expected " +
                              std::to_string(expected) + ", got " + std::to_string(found));
}

}  // namespace

void AffinePrediction::resize(int horizon, int num_models) {
  reference_m.setZero(2, horizon);
  models.assign(static_cast<std::size_t>(num_models), LinearModel::Zero());
}

void AffineCondensedQp::setup(int horizon) {
  if (horizon < 1) {
    throw std::invalid_argument("AffineCondensedQp::setup: horizon = " + std::to_string(horizon) +
                                ", expected >= 1");
  }
  horizon_ = horizon;
  gamma_.setZero(2 * horizon, 2 * horizon);
  sensitivity_.setZero(3, 2 * horizon);
  free_outputs_.setZero(2 * horizon);
  free_.setZero(2 * horizon);
}

void AffineCondensedQp::build(const AffinePrediction& p, const MpcSettings& mpc,
                              const LimitsSettings& limits, qp::QpProblem& qp) {
  const int n = horizon_;
  const auto num_models = static_cast<Eigen::Index>(p.models.size());
  if (num_models != 1 && num_models != n) size_error("number of models (N or 1)", n, num_models);
  if (p.reference_m.cols() != n) size_error("reference columns (N)", n, p.reference_m.cols());
  if (qp.num_variables() != 2 * n) size_error("QP variables (2N)", 2 * n, qp.num_variables());
  if (qp.num_rows() != n - 1) size_error("QP rows (N - 1)", n - 1, qp.num_rows());

  // Forward pass over the transitions. After transition i (producing s_{i+1}):
  //   free state  s_{i+1} = A_i s_i + c_i from s_0 (u = 0),
  //   sensitivity S_{i+1} = A_i S_i, with columns 2i, 2i+1 (u_i) set to B_i,
  // and output block i of Gamma is S_{i+1}'s first two rows (columns of u_m, m <= i; the rest 0).
  Eigen::Vector3d s = p.initial_state;
  for (int i = 0; i < n; ++i) {
    const LinearModel& model = model_of(p, i);
    for (int col = 0; col < 2 * i; ++col) {
      const Eigen::Vector3d propagated = model.A * sensitivity_.col(col);
      sensitivity_.col(col) = propagated;
    }
    sensitivity_.col(2 * i) = model.B.col(0);
    sensitivity_.col(2 * i + 1) = model.B.col(1);
    const Eigen::Vector3d next = model.A * s + model.c;
    s = next;

    const int rx = 2 * i, ry = rx + 1;
    gamma_.block(rx, 0, 2, 2 * (i + 1)) = sensitivity_.block(0, 0, 2, 2 * (i + 1));
    gamma_.block(rx, 2 * (i + 1), 2, 2 * (n - i - 1)).setZero();
    free_outputs_(rx) = s(0) + p.correction_m.x();  // (38)
    free_outputs_(ry) = s(1) + p.correction_m.y();
    free_(rx) = free_outputs_(rx) - p.reference_m(0, i);
    free_(ry) = free_outputs_(ry) - p.reference_m(1, i);
  }

  // H = 2 Gamma'Gamma and g = 2 Gamma'f by column dot products over the rows where both columns
  // can be nonzero: the columns of u_m are zero above output block m, so for the pair (u_m, u_l)
  // the rows from block max(m, l) on. Symmetric by construction; allocation-free for every N (a
  // dense GEMM may take heap workspace at large N) and independent of the machine's blocking.
  const int nv = 2 * n;
  for (int b = 0; b < nv; ++b) {
    const int first_row = 2 * (b / 2);  // block of column b's transition, and below
    const int length = nv - first_row;
    for (int a = 0; a <= b; ++a) {  // transition of a <= transition of b: start at b's block
      const double h = 2.0 * gamma_.col(a).tail(length).dot(gamma_.col(b).tail(length));
      qp.H(a, b) = h;
      qp.H(b, a) = h;
    }
    qp.g(b) = 2.0 * gamma_.col(b).tail(length).dot(free_.tail(length));
  }
  const double input_constant = fill_input_terms(n, p.previous_speed_mps, mpc, limits, qp);
  constant_ = free_.squaredNorm() + input_constant;
}

void AffineCondensedQp::predict_outputs(const Eigen::VectorXd& u, Eigen::Matrix2Xd& outputs) const {
  outputs.resize(2, horizon_);  // no-op when already 2 x N
  for (int i = 0; i < horizon_; ++i) {
    const int used = 2 * (i + 1);  // inputs u_0 .. u_i reach output block i
    outputs(0, i) = free_outputs_(2 * i) + gamma_.row(2 * i).head(used).dot(u.head(used));
    outputs(1, i) = free_outputs_(2 * i + 1) + gamma_.row(2 * i + 1).head(used).dot(u.head(used));
  }
}

double evaluate_cost_by_simulation(const AffinePrediction& p, const MpcSettings& mpc,
                                   const Eigen::VectorXd& u) {
  return simulated_cost(p.initial_state, p.correction_m, p.reference_m, p.previous_speed_mps, mpc,
                        u, [&p](int m) -> const LinearModel& { return model_of(p, m); });
}

}  // namespace formation
