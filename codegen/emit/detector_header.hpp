// The C++ a robot's detector-parameters file becomes (tauguard-gen --detector): the
// detector's binding to the robot's generated model, its default Parameters<N> as a constant
// expression and their fixed-point quantisation, made by the compiler, so that neither the
// host programs nor an MCU image hold a hand-written copy of any value.
//
//   namespace tauguard::detector::robots::<robot> {
//     kName, kDof, parameters(), kDefaults (Parameters<N>), kFixedConfig (Config<FixedArith, N>)
//   }
//   tauguard::detector::models::<robot>::Model<Arith>   (detector/model_binding.hpp)
#pragma once

#include <string>

#include "tauguard/formats/detector/detector_file.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::codegen {

// `model` is the description the robot's model was generated from (with an identification's
// friction when it replaced the description's); `source` names the detector file in the
// banner (relative to the source root).
std::string detector_header(const detector_file::DetectorFile& d, const robot::RobotDescription& model,
                            const std::string& source);

}  // namespace tauguard::codegen
