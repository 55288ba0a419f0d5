#include "tauguard/codegen/emit/summary.hpp"

#include <cmath>
#include <iomanip>

#include "tauguard/codegen/dynamics/closed_form.hpp"
#include "tauguard/codegen/emit/cpp_function.hpp"

namespace tauguard::emit {

void print_summary(std::ostream& os, const dynamics::DerivedModel& m) {
  const auto& r = m.robot;
  const auto& b = m.base;
  os << "robot " << r.name << " (" << r.file << "): " << r.dof() << " revolute joints, " << r.convention
     << " kinematics\n";
  os << "classical parameters: " << 11 * r.dof() << " (" << b.known_zero.size() << " known zero by the description, "
     << b.unidentifiable.size() << " without effect on the torques, " << b.dropped.size()
     << " regrouped into others)\n";
  os << "base parameters: " << b.independent.size() << " (SVD rank of the stacked regressor: " << b.numeric_rank
     << ", over " << b.samples << " random states; relative residual of the weakest kept column "
     << std::setprecision(3) << b.smallest_kept_residual << ", of the strongest dropped one "
     << b.largest_dropped_residual << ")\n";
  if (!r.known_zero.empty()) {
    // What the zero pattern threw away, so that a user sees its cost.
    const Eigen::VectorXd all = [&] {
      robot::RobotDescription copy = r;
      copy.known_zero.clear();
      return copy.classical_parameters();
    }();
    double worst = 0;
    int worst_index = -1;
    for (int c : b.known_zero_effective) {
      if (std::abs(all(c)) > worst) {
        worst = std::abs(all(c));
        worst_index = c;
      }
    }
    os << "known zeros: " << b.known_zero_effective.size() << " of the " << b.known_zero.size()
       << " would affect the torques";
    if (worst_index >= 0) {
      os << "; the largest value they remove from the description is " << r.parameter_label(worst_index) << " = "
         << std::setprecision(3) << all(worst_index);
    }
    os << "\n";
  }
  os << "\n  #  name      value            closed form"
     << (b.closed_form_exact ? " (coefficients in the lengths:" : " (numeric coefficients:");
  for (const auto& l : r.lengths) os << " " << l.name << " = " << r.length(l);
  os << ")\n";
  const dynamics::ClosedForm cf(b, r);
  for (std::size_t k = 0; k < b.independent.size(); ++k) {
    os << "  " << std::setw(2) << k + 1 << " " << std::left << std::setw(9) << b.names[k] << " " << std::setw(16)
       << std::setprecision(9) << b.values(static_cast<Eigen::Index>(k)) << std::right << " " << cf.text(k) << "\n";
  }
  os << "\ngenerated functions (operation counts):\n";
  for (const auto& f : m.functions) {
    const OpCount c = count_ops(*m.graph, f.outputs);
    os << "  " << std::left << std::setw(29) << f.name << std::right << std::setw(7) << c.total() << " ops  ("
       << c.text() << "), " << f.outputs.size() << " outputs\n";
  }
  os << "derivation: " << std::setprecision(3) << m.derivation_seconds << " s\n";
}

void print_fixed_summary(std::ostream& os, const FixedModelFiles& files) {
  os << "\nfixed-point functions (int32 values, int64 products; proven bound on |error| of every output):\n";
  for (const auto& r : files.reports) {
    os << "  " << std::left << std::setw(32) << r.name << std::right << std::setw(7) << r.total_ops << " ops  ("
       << r.ops << "), bound " << std::setprecision(3) << r.worst_bound << "\n";
  }
  double yb = 0, yc = 0;
  for (double v : files.regressor_product_bound) yb = std::max(yb, v);
  for (double v : files.coriolis_regressor_product_bound) yc = std::max(yc, v);
  os << "  base_regressor_fx * theta_b: bound " << yb << " N m; coriolis_transpose_regressor_fx * theta_b: bound " << yc
     << " N m\n";
}

}  // namespace tauguard::emit
