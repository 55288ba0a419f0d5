#include "tauguard/calibration/metric/metric_integrand.hpp"

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace tauguard::calibration {
namespace {

void check_bounds(const std::vector<double>& v, std::size_t size, const char* what) {
  if (v.size() != size) {
    throw std::invalid_argument(std::string("estimation metric: ") + what + " has " + std::to_string(v.size()) +
                                " entries, the model needs " + std::to_string(size));
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0) {
      throw std::invalid_argument(std::string("estimation metric: ") + what + "[" + std::to_string(i) +
                                  "] must be finite and >= 0, got " + std::to_string(v[i]));
    }
  }
}

}  // namespace

MetricBounds bounds_from_band(const robot::ModelBand& band, const dynamics::DerivedModel& model) {
  return {band.b_q(), band.b_theta(model.base.values)};
}

void zero_rate_bounds(MetricBounds& bounds, const std::vector<dynamics::PieceFactor>& factors,
                      const std::vector<int>& joints) {
  if (bounds.b_q.size() != factors.size()) throw std::invalid_argument("zero_rate_bounds: B_Q does not match Q");
  auto held = [&joints](int i) {
    for (int j : joints) {
      if (j == i) return true;
    }
    return false;
  };
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const auto& f = factors[k];
    // The constant 1 (kind 3) has i = j = -1 and is exact anyway.
    if (held(f.i) || held(f.j)) bounds.b_q[k] = 0.0;
  }
}

MetricIntegrand::MetricIntegrand(const dynamics::DerivedModel& model, MetricBounds bounds)
    : model_(model),
      bounds_(std::move(bounds)),
      n_(model.robot.dof()),
      nb_(static_cast<int>(model.base.independent.size())),
      l_(static_cast<int>(model.piece_factors.size())),
      pieces_(*model.graph, model.function("regressor_pieces").outputs) {
  check_bounds(bounds_.b_q, static_cast<std::size_t>(l_), "B_Q");
  check_bounds(bounds_.b_theta, static_cast<std::size_t>(nb_), "B_Theta");
  if (model.base.values.size() != nb_) throw std::invalid_argument("estimation metric: model without base values");
  // The pieces read q only, but the graph numbers qd and qdd as inputs n..3n-1.
  inputs_.assign(static_cast<std::size_t>(3 * n_), 0.0);
  entries_.assign(pieces_.output_count(), 0.0);
  piece_rows_.resize(l_, n_);
  regressor_.resize(n_, nb_);
  rates_.resize(l_);
}

JointTerms MetricIntegrand::operator()(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& qdd) {
  if (q.size() != n_ || qd.size() != n_ || qdd.size() != n_) {
    throw std::invalid_argument("estimation metric: a state of " + std::to_string(q.size()) + " joints for a robot of " +
                                std::to_string(n_));
  }
  for (int i = 0; i < n_; ++i) inputs_[static_cast<std::size_t>(i)] = q(i);
  pieces_.run(inputs_, entries_);

  // Q of eq. 3.11 at the reference state, in the pieces' order.
  for (int k = 0; k < l_; ++k) {
    const auto& f = model_.piece_factors[static_cast<std::size_t>(k)];
    switch (f.kind) {
      case 0: rates_(k) = qdd(f.i); break;
      case 1: rates_(k) = qd(f.i) * qd(f.j); break;
      case 2: rates_(k) = qd(f.i) * qd(f.i); break;
      default: rates_(k) = 1.0; break;
    }
  }

  // One pass over the nonzero entries gives both sums' inner parts: Y_k(q) theta_hat per
  // piece and row, and the base regressor Y = sum_k Y_k(q) Q_k (eq. 3.12), so the graph is
  // evaluated once per state.
  piece_rows_.setZero();
  regressor_.setZero();
  const Eigen::VectorXd& theta = model_.base.values;
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    const auto& pe = model_.piece_entries[e];
    piece_rows_(pe.piece, pe.row) += entries_[e] * theta(pe.col);
    regressor_(pe.row, pe.col) += entries_[e] * rates_(pe.piece);
  }

  JointTerms t{Eigen::VectorXd::Zero(n_), Eigen::VectorXd::Zero(n_)};
  for (int j = 0; j < n_; ++j) {
    for (int k = 0; k < l_; ++k) t.q_term(j) += std::abs(piece_rows_(k, j)) * bounds_.b_q[static_cast<std::size_t>(k)];
    for (int p = 0; p < nb_; ++p) t.theta_term(j) += std::abs(regressor_(j, p)) * bounds_.b_theta[static_cast<std::size_t>(p)];
  }
  return t;
}

}  // namespace tauguard::calibration
