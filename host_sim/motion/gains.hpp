// Per-joint PID gains and the thesis's gain tables as named presets. Units: kp in N m/rad,
// ki in N m/(rad s), kd in N m s/rad. A PD controller is a PID with ki = 0.
#pragma once

#include "tauguard/formats/common/vectors.hpp"

namespace tauguard::sim {

struct PidGains {
  Vec kp, ki, kd;
  int dof() const { return static_cast<int>(kp.size()); }
};

// Thesis Table 5.2: the simulated PUMA 560's PID, joints 1-3 (P [4500, 12000, 2500],
// I [0.7, 0.5, 0.1], D [80, 80, 30]). Joints 4-6 are NOT in the thesis; see gains.cpp for the
// values chosen here and why.
PidGains puma560_table5_2();

// Thesis Table 5.6: the LWR's PD of Chapter 5, joints 1-3 (P [132, 1120, 124],
// D [13.2, 112, 12.4]). Joints 4-7 ("held at zero" in the thesis, gains not given) are
// chosen here; see gains.cpp.
PidGains lwr4_table5_6();

// Thesis Table 2.1 (= Table 4.1): the PID through KUKA's FRI in impedance mode with zero
// stiffness, all seven joints as published.
PidGains lwr4_table2_1_fri();

}  // namespace tauguard::sim
