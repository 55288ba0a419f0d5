#include "tauguard/formats/trajectory/fourier.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tauguard::sim {

void impose_rest_at_start(std::vector<std::vector<double>>& a, std::vector<std::vector<double>>& b) {
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j].size() < 2 || b[j].size() != a[j].size()) {
      throw std::invalid_argument("joint " + std::to_string(j + 1) + ": the rest conditions need at least 2 harmonics");
    }
    double sa = 0, sb = 0;
    for (std::size_t l = 1; l < a[j].size(); ++l) {
      sa += a[j][l];
      sb += static_cast<double>(l + 1) * b[j][l];
    }
    a[j][0] = -sa;
    b[j][0] = -sb;
  }
}

FourierTrajectory::FourierTrajectory(FourierOptions o) : o_(std::move(o)) {
  if (!(o_.base_frequency_hz > 0) || !std::isfinite(o_.base_frequency_hz)) {
    throw std::invalid_argument("base frequency " + std::to_string(o_.base_frequency_hz) + " Hz must be positive");
  }
  if (o_.periods < 1) throw std::invalid_argument("periods " + std::to_string(o_.periods) + " must be at least 1");
  const std::size_t n = static_cast<std::size_t>(o_.q0.size());
  if (n == 0 || o_.a.size() != n || o_.b.size() != n) {
    throw std::invalid_argument("the coefficients a and b need one row per joint (" + std::to_string(n) + ")");
  }
  const std::size_t harmonics = o_.a[0].size();
  if (harmonics == 0) throw std::invalid_argument("no harmonics");
  for (std::size_t j = 0; j < n; ++j) {
    if (o_.a[j].size() != harmonics || o_.b[j].size() != harmonics) {
      throw std::invalid_argument("joint " + std::to_string(j + 1) + ": a and b need " + std::to_string(harmonics) +
                                  " harmonics each, like joint 1");
    }
    double sa = 0, sb = 0, scale = 0;
    for (std::size_t l = 0; l < harmonics; ++l) {
      if (!std::isfinite(o_.a[j][l]) || !std::isfinite(o_.b[j][l])) {
        throw std::invalid_argument("joint " + std::to_string(j + 1) + ": a coefficient is not finite");
      }
      sa += o_.a[j][l];
      sb += static_cast<double>(l + 1) * o_.b[j][l];
      scale += std::fabs(o_.a[j][l]) + static_cast<double>(l + 1) * std::fabs(o_.b[j][l]);
    }
    if (std::fabs(sa) > 1e-9 * (1 + scale)) {
      throw std::invalid_argument("joint " + std::to_string(j + 1) + ": the velocity at t = 0 is " + std::to_string(sa) +
                                  " rad/s (sum of a must be 0: the motion starts at rest)");
    }
    if (std::fabs(sb) > 1e-9 * (1 + scale)) {
      throw std::invalid_argument("joint " + std::to_string(j + 1) +
                                  ": the acceleration at t = 0 is not 0 (sum of l b_l must be 0)");
    }
  }
  w_ = 2 * std::numbers::pi * o_.base_frequency_hz;
  duration_ = o_.periods / o_.base_frequency_hz;
}

Reference FourierTrajectory::at(double t) const {
  const int n = dof();
  Reference r{o_.q0, Vec::Zero(n), Vec::Zero(n)};
  if (t <= 0 || t >= duration_) return r;  // at rest at q0 before and after (whole periods)
  const int harmonics = this->harmonics();
  for (int l = 1; l <= harmonics; ++l) {
    const double lw = l * w_, s = std::sin(lw * t), c = std::cos(lw * t);
    for (int j = 0; j < n; ++j) {
      const double a = o_.a[static_cast<std::size_t>(j)][static_cast<std::size_t>(l - 1)];
      const double b = o_.b[static_cast<std::size_t>(j)][static_cast<std::size_t>(l - 1)];
      r.q[j] += a / lw * s - b / lw * (c - 1.0);
      r.qd[j] += a * c + b * s;
      r.qdd[j] += -a * lw * s + b * lw * c;
    }
  }
  return r;
}

}  // namespace tauguard::sim
