#include "tauguard/host_sim/motion/gains.hpp"

namespace tauguard::sim {

namespace {
Vec v(std::initializer_list<double> values) {
  Vec out(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) out[i++] = x;
  return out;
}
}  // namespace

PidGains puma560_table5_2() {
  // Joints 1-3: Table 5.2. Joints 4-6 (the wrist; the thesis leaves it out of its analysis and
  // gives no gains) are CHOSEN HERE: joint 3's gains scaled by the ratio of the link-side
  // rotor inertias Ia (robots/puma560.yaml: Ia3 = 0.5769, Ia4 = 0.1908, Ia5 = 0.1707,
  // Ia6 = 0.1941 kg m^2), the dominant part of the wrist's inertia. Scaling all three gains
  // by the inertia keeps joint 3's closed-loop natural frequency sqrt(kp/J) and damping
  // ratio kd/(2 sqrt(kp J)). Ratios 0.331, 0.296, 0.336.
  return {v({4500, 12000, 2500, 827, 740, 841}),  //
          v({0.7, 0.5, 0.1, 0.033, 0.030, 0.034}),  //
          v({80, 80, 30, 9.9, 8.9, 10.1})};
}

PidGains lwr4_table5_6() {
  // Joints 1-3: Table 5.6. Table 5.6's P is exactly 16 times Table 2.1's FRI P for joints
  // 1-3 (8.25, 70, 7.75 -> 132, 1120, 124) and its D is 0.1 P. Joints 4-7 (not given in the
  // thesis: "held at zero") are CHOSEN HERE by the same rule: P = 16 x Table 2.1's P
  // (25, 2.5, 1.61, 1.57 -> 400, 40, 25.76, 25.12) and D = 0.1 P. Table 5.6 has no I term.
  return {v({132, 1120, 124, 400, 40, 25.76, 25.12}),  //
          v({0, 0, 0, 0, 0, 0, 0}),                   //
          v({13.2, 112, 12.4, 40, 4, 2.576, 2.512})};
}

PidGains lwr4_table2_1_fri() {
  return {v({8.25, 70, 7.75, 25, 2.5, 1.61, 1.57}),  //
          v({0.52, 4.37, 4.84, 1.56, 1.56, 2.0, 2.0}),  //
          v({4.12, 35, 3.1, 12.5, 1.0, 0.8, 0.79})};
}

}  // namespace tauguard::sim
