// The seeded model error between the detector's model and the true plant. The detector's
// model is compiled in (generated from the robot description), so host_sim perturbs the
// description to make the plant: for every link independent factors (1 + u), u uniform in
// [-inertial, inertial], scale its mass, its centre-of-mass vector, its inertia about the
// centre of mass and its rotor inertia (each positive, so the link stays physically
// consistent); factors (1 + v), v in [-friction, friction], scale every friction level (and
// a sigmoid's phi1, phi2, phi3, drawn only where a joint has one).
// After Chapter 5 of the thesis (up to 15 % on inertial and LuGre parameters) and Chapter 3
// (2 %).
#pragma once

#include <cstdint>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::sim {

robot::RobotDescription with_model_error(const robot::RobotDescription& nominal, double inertial, double friction,
                                         std::uint64_t seed);

}  // namespace tauguard::sim
