// Random serial revolute arms for property tests: random DH tables (modified or
// standard, with some exact right-angle twists and zero lengths, as real arms have) and
// random physically consistent inertia (positive mass, principal moments that satisfy the
// triangle inequality, a random principal-axis rotation).
#pragma once

#include <random>

#include "tauguard/formats/robot/description.hpp"

namespace tauguard::test {

robot::RobotDescription random_arm(int dof, std::mt19937_64& rng);
// Random classical link data only (for the regrouping test): same kinematics, new inertia.
void randomize_inertia(robot::RobotDescription& robot, std::mt19937_64& rng);

}  // namespace tauguard::test
