// A rigid body held at the flange as the detector's payload of a run (Parameters::payload,
// firmware/detector/parameters.hpp), and the one text of it that log headers carry (its
// `tool` line, docs/calibration.md, "The log format, tauguard-log-1"): a scene's tool
// reaches the detector, and a log of that run its replay, the same way.
#pragma once

#include <string>

#include "tauguard/firmware/detector/parameters.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::robot {

detector::Payload detector_payload(const RigidBodyInertia& body);

// "mass=<kg> com=<x>,<y>,<z> inertia_com=<xx>,<xy>,<xz>,<yy>,<yz>,<zz>" (m, kg m^2, the last
// link's frame), numbers that read back to the same doubles.
std::string payload_text(const detector::Payload& p);
// The inverse; a malformed text or a body that is no rigid body (rigid_body_problem) throws
// std::invalid_argument naming `where` (e.g. "run.csv: header 'tool'"), the part and the value.
detector::Payload payload_from_text(const std::string& text, const std::string& where);

}  // namespace tauguard::robot
