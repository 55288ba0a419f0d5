#include "tauguard/formats/log/log_format.hpp"

namespace tauguard::calibration {

std::vector<std::string> log_columns(int dof, bool has_tau_s) {
  std::vector<std::string> c{"t"};
  for (const char* prefix : {"q", "tau_m", "tau_s"}) {
    if (std::string(prefix) == "tau_s" && !has_tau_s) break;
    for (int j = 1; j <= dof; ++j) c.push_back(prefix + std::to_string(j));
  }
  return c;
}

}  // namespace tauguard::calibration
