#include "tauguard/identification/output/table_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace tauguard::identification {

std::vector<std::string> contributing_joints(const Eigen::MatrixXd& joint_energy, double share) {
  std::vector<std::string> out;
  for (Eigen::Index c = 0; c < joint_energy.cols(); ++c) {
    const double total = joint_energy.col(c).sum();
    std::string s;
    for (Eigen::Index j = 0; j < joint_energy.rows(); ++j) {
      if (total > 0 && joint_energy(j, c) > share * total) s += (s.empty() ? "J" : ",") + std::to_string(j + 1);
    }
    out.push_back(s.empty() ? "-" : s);
  }
  return out;
}

namespace {
std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
}  // namespace

std::string table_report(const EliminationResult& result, const std::vector<std::string>& names,
                         const std::vector<std::string>& contributing, const EliminationOptions& options) {
  std::ostringstream o;
  o << "Regression analysis with relative weights (layout of Table 2.7): eliminated where |t| < "
    << options.t_threshold << " and relative weight < " << options.weight_threshold_percent
    << " % of R^2 (significance 0)\n";
  for (std::size_t k = 0; k < result.iterations.size(); ++k) {
    const auto& f = result.iterations[k];
    o << "iteration " << k + 1 << ": " << f.columns.size() << " parameters, " << f.rows << " equations, R^2 "
      << format("%.6f", f.weights.r_squared) << ", residual sigma " << format("%.4g", std::sqrt(f.residual_variance))
      << ", condition number " << format("%.3g", f.identifiability.condition_number) << "\n";
  }
  o << "parameter ";
  for (std::size_t k = 0; k < result.iterations.size(); ++k) {
    o << "| it" << k + 1 << " estimate      t-stat   weight% sig ";
  }
  o << "| contributing      | final estimate  std error\n";
  for (std::size_t c = 0; c < names.size(); ++c) {
    char name[32];
    std::snprintf(name, sizeof name, "%-9s ", names[c].c_str());
    o << name;
    for (const auto& f : result.iterations) {
      std::size_t i = 0;
      while (i < f.columns.size() && f.columns[i] != static_cast<int>(c)) ++i;
      if (i == f.columns.size()) {
        o << "|          -         -        -   - ";
        continue;
      }
      const auto e = static_cast<Eigen::Index>(i);
      const bool sig = !insignificant(f.t_statistic[e], f.weights.percent[e], options) ||
                       result.eliminated_in[c] == 0;
      o << "| " << format("%12.5g", f.estimate[e]) << " " << format("%9.4g", f.t_statistic[e]) << " "
        << format("%8.4f", f.weights.percent[e]) << "   " << (sig ? '1' : '0') << ' ';
    }
    char joints[64];
    std::snprintf(joints, sizeof joints, "| %-17s ", contributing[c].c_str());
    o << joints << "| " << format("%14.6g", result.final_estimate[static_cast<Eigen::Index>(c)]) << " "
      << format("%10.3g", result.final_standard_error[static_cast<Eigen::Index>(c)]) << "\n";
  }
  return o.str();
}

}  // namespace tauguard::identification
