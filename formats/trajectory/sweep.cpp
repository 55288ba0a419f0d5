#include "tauguard/formats/trajectory/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tauguard/formats/trajectory/quintic.hpp"
#include "tauguard/formats/common/text.hpp"

namespace tauguard::sim {

namespace {
const std::string kWho = "SweepTrajectory: ";
}

SweepTrajectory::SweepTrajectory(const SweepOptions& o) : joint_(o.joint), hold_(o.hold) {
  const auto n = o.hold.size();
  if (n < 1 || n > kMaxDof)
    throw std::invalid_argument(kWho + "hold has " + std::to_string(n) + " joints (1.." + std::to_string(kMaxDof) +
                                " allowed)");
  if (o.joint < 0 || o.joint >= n)
    throw std::invalid_argument(kWho + "joint = " + std::to_string(o.joint) + " is not a joint index (0.." +
                                std::to_string(n - 1) + ")");
  if (!std::isfinite(o.from) || !std::isfinite(o.to) || o.from == o.to)
    throw std::invalid_argument(kWho + "from = " + format_number(o.from) + " and to = " + format_number(o.to) +
                                " rad must be finite and different");
  if (!(o.acceleration > 0) || !std::isfinite(o.acceleration))
    throw std::invalid_argument(kWho + "acceleration = " + format_number(o.acceleration) +
                                " rad/s^2 must be positive");
  if (!(o.dwell >= 0) || !std::isfinite(o.dwell))
    throw std::invalid_argument(kWho + "dwell = " + format_number(o.dwell) + " s must be >= 0");
  if (o.speeds.empty()) throw std::invalid_argument(kWho + "speeds is empty");

  const double length = std::abs(o.to - o.from);
  const double dir = o.to > o.from ? 1.0 : -1.0;
  hold_[joint_] = o.from;
  double t = o.dwell;
  for (std::size_t k = 0; k < o.speeds.size(); ++k) {
    const double v = o.speeds[k];
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(kWho + "speeds[" + std::to_string(k) + "] = " + format_number(v) +
                                  " rad/s must be positive");
    // The blend's peak acceleration is v * max(s') / t_blend = v * 15/8 / t_blend.
    const double t_blend = 15.0 * v / (8.0 * o.acceleration);
    // Each blend covers v * t_blend / 2 (the blend integral is 1/2).
    const double cruise = length - v * t_blend;
    if (!(cruise > 0))
      throw std::invalid_argument(kWho + "speeds[" + std::to_string(k) + "] = " + format_number(v) +
                                  " rad/s needs " + format_number(v * t_blend) +
                                  " rad to reach and leave at acceleration " + format_number(o.acceleration) +
                                  " rad/s^2, more than |to - from| = " + format_number(length) + " rad");
    for (double sign : {dir, -dir}) {
      const Pass p{t, sign == dir ? o.from : o.to, sign * v, t_blend, cruise / v};
      passes_.push_back(p);
      plateaus_.push_back({t + t_blend, t + t_blend + p.t_cruise, p.v});
      t += 2 * t_blend + p.t_cruise + o.dwell;
    }
  }
  duration_ = t;
}

Reference SweepTrajectory::at(double t) const {
  const auto n = hold_.size();
  Reference r{hold_, Vec::Zero(n), Vec::Zero(n)};
  // The last pass that has started; before the first, the joint rests at `from`.
  const auto it = std::upper_bound(passes_.begin(), passes_.end(), t,
                                   [](double x, const Pass& p) { return x < p.t0; });
  if (it == passes_.begin()) return r;
  const Pass& p = *std::prev(it);
  const double tau = t - p.t0, tb = p.t_blend, tc = p.t_cruise;
  double q, qd, qdd;
  if (tau < tb) {  // blend 0 -> v
    const double u = tau / tb;
    q = p.q0 + p.v * tb * quintic_blend_integral(u);
    qd = p.v * quintic_blend(u).s;
    qdd = p.v * quintic_blend(u).ds / tb;
  } else if (tau < tb + tc) {  // cruise
    q = p.q0 + p.v * (0.5 * tb + (tau - tb));
    qd = p.v;
    qdd = 0;
  } else if (tau < 2 * tb + tc) {  // blend v -> 0: velocity v (1 - s(u))
    const double u = (tau - tb - tc) / tb;
    q = p.q0 + p.v * (0.5 * tb + tc + tb * (u - quintic_blend_integral(u)));
    qd = p.v * (1.0 - quintic_blend(u).s);
    qdd = -p.v * quintic_blend(u).ds / tb;
  } else {  // resting at the end of the pass
    q = p.q0 + p.v * (tb + tc);
    qd = 0;
    qdd = 0;
  }
  r.q[joint_] = q;
  r.qd[joint_] = qd;
  r.qdd[joint_] = qdd;
  return r;
}

std::vector<double> sweep_speeds(double first, double step, double last) {
  if (!(first > 0) || !(step > 0) || !(last >= first) || !std::isfinite(last))
    throw std::invalid_argument("sweep_speeds: first = " + format_number(first) + ", step = " +
                                format_number(step) + ", last = " + format_number(last) +
                                " (need 0 < first <= last and step > 0)");
  if ((last - first) / step > 10000)
    throw std::invalid_argument("sweep_speeds: more than 10000 speeds from first = " + format_number(first) +
                                " to last = " + format_number(last) + " in steps of " + format_number(step));
  std::vector<double> out;
  // Count by index, not by repeated addition, so 0.08 + 12 * 0.16 lands on 2.0 without drift.
  for (int k = 0;; ++k) {
    const double v = first + k * step;
    if (v > last + step * 1e-3) break;
    out.push_back(v);
  }
  return out;
}

}  // namespace tauguard::sim
