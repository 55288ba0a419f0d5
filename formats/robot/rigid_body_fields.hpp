// Rigid bodies that more than one file holds: a description's `tool` and a scene's `payload`
// (a tool for one run) are read, and checked, the same way.
#pragma once

#include <Eigen/Core>

#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::robot {

// {xx, yy, zz, xy, xz, yz}, kg m^2: a symmetric inertia matrix (no check of its own).
Eigen::Matrix3d read_inertia(const formats::Field& f);

// {name?, mass, com: [x, y, z], inertia_com: {xx, ...}, source?}: a rigid body in the frame
// of the link that holds it. It must be a physically consistent body on its own
// (rigid_body_problem: m > 0, inertia about the COM positive-definite, triangle inequality);
// a problem fails at the line of its field ("scene.yaml:12: payload.mass: must be > 0, ...").
RigidBodyInertia read_rigid_body(const formats::Field& f);

}  // namespace tauguard::robot
