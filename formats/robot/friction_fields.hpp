// Friction blocks that more than one robot reader accepts: the YAML description's
// `friction.sigmoid` and the URDF overrides' `sigmoid` are read, and checked, the same way.
#pragma once

#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::robot {

// {phi1, phi2, phi3[, source]}: Gaz et al.'s sigmoid (description.hpp). A value that is no
// friction law (sigmoid_problem) fails at its own line, under the field's path, which names
// the joint ("robots/panda.yaml:40: joints[1] 'joint2'.friction.sigmoid.phi2: must be ...").
Sigmoid read_sigmoid(const formats::Field& f);

}  // namespace tauguard::robot
