#include "tauguard/codegen/dynamics/base_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tauguard/codegen/dynamics/sampling.hpp"
#include "tauguard/codegen/dynamics/symbolic_model.hpp"
#include "tauguard/codegen/expr/evaluate.hpp"

namespace tauguard::dynamics {
namespace {

using robot::kParamsPerLink;

std::vector<int> preference_order(int n) {
  std::vector<int> order;
  for (int i = 0; i < n; ++i) {
    for (int p : {robot::XX, robot::XY, robot::XZ, robot::YZ, robot::ZZ, robot::MX, robot::MY, robot::IA}) {
      order.push_back(i * kParamsPerLink + p);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int p : {robot::MZ, robot::M, robot::YY}) order.push_back(i * kParamsPerLink + p);
  }
  return order;
}

Eigen::MatrixXd select_columns(const Eigen::MatrixXd& Y, const std::vector<int>& cols) {
  Eigen::MatrixXd out(Y.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t c = 0; c < cols.size(); ++c) out.col(static_cast<Eigen::Index>(c)) = Y.col(cols[c]);
  return out;
}

// beta with Y1 beta = Y2 (least squares); throws when a dropped column is farther from the
// span than the tolerance it was dropped with (relative to its norm), or than rounding.
Eigen::MatrixXd regrouping(const Eigen::MatrixXd& Y, const std::vector<int>& kept, const std::vector<int>& dropped,
                           double tolerance) {
  const Eigen::MatrixXd Y1 = select_columns(Y, kept);
  const Eigen::MatrixXd Y2 = select_columns(Y, dropped);
  Eigen::MatrixXd beta = Y1.colPivHouseholderQr().solve(Y2);
  for (Eigen::Index c = 0; c < Y2.cols(); ++c) {
    const double res = (Y1 * beta.col(c) - Y2.col(c)).norm();
    const double norm = Y2.col(c).norm();
    if (res > tolerance * norm + 1e-8 * std::max(1.0, norm)) {
      throw std::runtime_error("base parameters: a dropped column is not a combination of the kept ones");
    }
  }
  beta = beta.unaryExpr([](double v) { return std::abs(v) < 1e-10 ? 0.0 : v; });
  return beta;
}

std::vector<std::vector<int>> monomials_up_to_2(int n_lengths) {
  std::vector<std::vector<int>> out;
  out.emplace_back(static_cast<std::size_t>(n_lengths), 0);
  for (int a = 0; a < n_lengths; ++a) {
    std::vector<int> e(static_cast<std::size_t>(n_lengths), 0);
    e[static_cast<std::size_t>(a)] = 1;
    out.push_back(e);
  }
  for (int a = 0; a < n_lengths; ++a) {
    for (int b = a; b < n_lengths; ++b) {
      std::vector<int> e(static_cast<std::size_t>(n_lengths), 0);
      e[static_cast<std::size_t>(a)] += 1;
      e[static_cast<std::size_t>(b)] += 1;
      out.push_back(e);
    }
  }
  return out;
}

double monomial_value(const std::vector<int>& e, const std::vector<double>& L) {
  double v = 1;
  for (std::size_t k = 0; k < e.size(); ++k) v *= std::pow(L[k], e[k]);
  return v;
}

}  // namespace

Eigen::MatrixXd stacked_regressor(const robot::RobotDescription& robot, int samples, unsigned long long seed) {
  const int n = robot.dof();
  const int P = kParamsPerLink * n;
  Graph g;
  SymbolicModel model(g, robot);
  std::vector<int> all(static_cast<std::size_t>(P));
  for (int c = 0; c < P; ++c) all[static_cast<std::size_t>(c)] = c;
  const auto cols = model.regressor(model.inputs(), all);
  std::vector<Ex> outputs;
  for (const auto& col : cols) outputs.insert(outputs.end(), col.begin(), col.end());
  expr::Evaluator eval(g, outputs);
  StateSampler sampler(seed);
  Eigen::MatrixXd Y(samples * n, P);
  std::vector<double> out(outputs.size());
  for (int s = 0; s < samples; ++s) {
    const auto x = sampler.state(robot);
    eval.run(x, out);
    for (int c = 0; c < P; ++c) {
      for (int i = 0; i < n; ++i) Y(s * n + i, c) = out[static_cast<std::size_t>(c * n + i)];
    }
  }
  return Y;
}

Eigen::VectorXd BaseParameterSet::regroup(const Eigen::VectorXd& theta) const {
  Eigen::VectorXd b(static_cast<Eigen::Index>(independent.size()));
  for (std::size_t k = 0; k < independent.size(); ++k) {
    double v = theta(independent[k]);
    for (std::size_t j = 0; j < dropped.size(); ++j) {
      v += beta(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) * theta(dropped[j]);
    }
    b(static_cast<Eigen::Index>(k)) = v;
  }
  return b;
}

BaseParameterSet find_base_parameters(const robot::RobotDescription& robot, const BaseParameterOptions& opt) {
  const int n = robot.dof();
  const Eigen::MatrixXd Y = stacked_regressor(robot, opt.samples, opt.seed);
  BaseParameterSet set;
  set.dof = n;
  set.samples = opt.samples;

  const double max_norm = Y.colwise().norm().maxCoeff();
  auto is_known_zero = [&robot](int c) {
    return !robot.known_zero.empty() &&
           robot.known_zero[static_cast<std::size_t>(c / kParamsPerLink)][static_cast<std::size_t>(c % kParamsPerLink)];
  };
  // The strongest column of each link and kind, not declared zero, against which a column is
  // too weak to matter (BaseParameterOptions::tolerance). Kinds: the inertia entries XX..ZZ
  // (slot XX), the first moments MX..MZ (slot MX); M and Ia are kinds of their own.
  auto kind_slot = [](int c) {
    const int p = c % kParamsPerLink;
    return c - p + (p <= robot::ZZ ? robot::XX : p <= robot::MZ ? robot::MX : p);
  };
  std::vector<double> kind_max(static_cast<std::size_t>(kParamsPerLink * n), 0.0);
  for (int c = 0; c < kParamsPerLink * n; ++c) {
    if (is_known_zero(c)) continue;
    double& m = kind_max[static_cast<std::size_t>(kind_slot(c))];
    m = std::max(m, Y.col(c).norm());
  }
  std::vector<Eigen::VectorXd> basis;
  set.smallest_kept_residual = 1.0;
  for (int c : preference_order(n)) {
    if (is_known_zero(c)) {
      set.known_zero.push_back(c);
      if (Y.col(c).norm() > 1e-12 * max_norm) set.known_zero_effective.push_back(c);
      continue;
    }
    const double norm = Y.col(c).norm();
    if (norm <= 1e-12 * max_norm) {
      set.unidentifiable.push_back(c);
      continue;
    }
    const double strongest = kind_max[static_cast<std::size_t>(kind_slot(c))];
    if (norm <= opt.tolerance * strongest) {
      set.unidentifiable.push_back(c);
      set.largest_weak_ratio = std::max(set.largest_weak_ratio, norm / strongest);
      continue;
    }
    Eigen::VectorXd v = Y.col(c) / norm;
    for (int pass = 0; pass < 2; ++pass) {
      for (const auto& q : basis) v -= q.dot(v) * q;
    }
    const double rel = v.norm();
    if (rel > opt.tolerance) {
      basis.push_back(v / rel);
      set.independent.push_back(c);
      set.smallest_kept_residual = std::min(set.smallest_kept_residual, rel);
    } else {
      set.dropped.push_back(c);
      set.largest_dropped_residual = std::max(set.largest_dropped_residual, rel);
    }
  }
  std::sort(set.independent.begin(), set.independent.end());
  std::sort(set.dropped.begin(), set.dropped.end());
  std::sort(set.unidentifiable.begin(), set.unidentifiable.end());
  std::sort(set.known_zero.begin(), set.known_zero.end());
  set.beta = regrouping(Y, set.independent, set.dropped, opt.tolerance);
  set.values = set.regroup(robot.classical_parameters());

  // Cross-check: the SVD rank of the identifiable columns, each scaled to unit norm.
  std::vector<int> live = set.independent;
  live.insert(live.end(), set.dropped.begin(), set.dropped.end());
  Eigen::MatrixXd Yl = select_columns(Y, live);
  for (Eigen::Index c = 0; c < Yl.cols(); ++c) Yl.col(c).normalize();
  // JacobiSVD (after Eigen's column-pivoting QR of the tall matrix): as accurate as BDCSVD
  // for these few dozen columns, and its template costs a third of BDCSVD's compile time.
  const Eigen::VectorXd sv = Yl.jacobiSvd().singularValues();
  set.numeric_rank = static_cast<int>((sv.array() > opt.tolerance * sv(0)).count());

  for (std::size_t k = 0; k < set.independent.size(); ++k) {
    const bool regrouped = (set.beta.row(static_cast<Eigen::Index>(k)).array() != 0.0).any();
    set.names.push_back(robot.parameter_label(set.independent[k]) + (regrouped ? "R" : ""));
  }

  // Closed form in the lengths: beta is a polynomial of degree <= 2 in the DH lengths
  // (Khalil-Dombre regrouping). Fit it from re-derivations with perturbed lengths and
  // accept it only when it reproduces beta at lengths it was not fitted on.
  const int nL = static_cast<int>(robot.lengths.size());
  for (const auto& l : robot.lengths) set.length_names.push_back(l.name);
  std::vector<double> L0;
  for (const auto& l : robot.lengths) L0.push_back(robot.length(l));
  const auto monos = monomials_up_to_2(nL);
  const int nM = static_cast<int>(monos.size());
  Eigen::MatrixXd coeff = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(set.independent.size() * set.dropped.size()), nM);
  bool exact = opt.closed_form && nL <= 6 && !set.dropped.empty();
  if (exact) {
    StateSampler perturb(opt.seed ^ 0x9e3779b97f4a7c15ull);
    const int S = 2 * nM + 4;
    Eigen::MatrixXd A(S + 1, nM);
    Eigen::MatrixXd B(S + 1, coeff.rows());
    for (int s = 0; s <= S && exact; ++s) {
      robot::RobotDescription r = robot;
      std::vector<double> L(L0.size());
      for (int k = 0; k < nL; ++k) {
        L[static_cast<std::size_t>(k)] = L0[static_cast<std::size_t>(k)] * perturb.uniform(0.5, 1.5);
        r.set_length(robot.lengths[static_cast<std::size_t>(k)], L[static_cast<std::size_t>(k)]);
      }
      Eigen::MatrixXd beta_s;
      try {
        beta_s = regrouping(stacked_regressor(r, opt.samples, opt.seed), set.independent, set.dropped, opt.tolerance);
      } catch (const std::runtime_error&) {
        exact = false;
        break;
      }
      for (int m = 0; m < nM; ++m) A(s, m) = monomial_value(monos[static_cast<std::size_t>(m)], L);
      for (Eigen::Index e = 0; e < coeff.rows(); ++e) {
        B(s, e) = beta_s(e / static_cast<Eigen::Index>(set.dropped.size()), e % static_cast<Eigen::Index>(set.dropped.size()));
      }
    }
    if (exact) {
      // Fit on the first S samples; the last one checks the fit.
      const Eigen::MatrixXd C = A.topRows(S).colPivHouseholderQr().solve(B.topRows(S));
      coeff = C.transpose().unaryExpr([](double v) {
        const double r = std::round(v);
        if (std::abs(v - r) < 1e-6) return r;
        return std::abs(v) < 1e-9 ? 0.0 : v;
      });
      const Eigen::VectorXd predicted = coeff * A.row(S).transpose();
      const double err = (predicted - B.row(S).transpose()).cwiseAbs().maxCoeff();
      exact = err < 1e-7 * std::max(1.0, B.row(S).cwiseAbs().maxCoeff());
    }
  }
  set.closed_form_exact = exact;
  if (exact) {
    // The verified closed form is the better beta: its coefficients are exact integers
    // times the lengths, where least squares leaves -0.9999999999999998.
    for (Eigen::Index e = 0; e < coeff.rows(); ++e) {
      double b = 0;
      for (int m = 0; m < nM; ++m) b += coeff(e, m) * monomial_value(monos[static_cast<std::size_t>(m)], L0);
      set.beta(e / static_cast<Eigen::Index>(set.dropped.size()), e % static_cast<Eigen::Index>(set.dropped.size())) = b;
    }
    set.values = set.regroup(robot.classical_parameters());
  }

  for (std::size_t k = 0; k < set.independent.size(); ++k) {
    std::vector<ClosedFormTerm> terms;
    ClosedFormTerm self;
    self.classical = set.independent[k];
    self.coefficient = 1.0;
    self.monomials.push_back({1.0, std::vector<int>(static_cast<std::size_t>(nL), 0)});
    terms.push_back(self);
    for (std::size_t j = 0; j < set.dropped.size(); ++j) {
      const double b = set.beta(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j));
      if (b == 0.0) continue;
      ClosedFormTerm t;
      t.classical = set.dropped[j];
      t.coefficient = b;
      if (exact) {
        const Eigen::Index e = static_cast<Eigen::Index>(k * set.dropped.size() + j);
        for (int m = 0; m < nM; ++m) {
          if (coeff(e, m) != 0.0) t.monomials.push_back({coeff(e, m), monos[static_cast<std::size_t>(m)]});
        }
      }
      terms.push_back(t);
    }
    set.terms.push_back(terms);
  }
  return set;
}

}  // namespace tauguard::dynamics
