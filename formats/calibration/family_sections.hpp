// The threshold families' values per joint, as a calibration file holds them under
// `joints:` (tauguard-calibration-1) and a detector-parameters file holds its defaults
// (tauguard-detector-1): one reader, one writer and one C++ emitter for both, each family's
// section laid out by its description (firmware/detector/families/).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/formats/common/yaml_field.hpp"

namespace tauguard::calibration {

// `velocity_bins: {width_rad_s, count}`: the layout the velocity tables refer to.
VelocityBins read_velocity_bins(const formats::Field& f);
std::string velocity_bins_yaml(const VelocityBins& b);  // the line, with its newline

// The `joints:` list, one entry per joint in order; every velocity table's length is checked
// against `bins` (required when any joint has one).
std::vector<JointCalibration> read_family_sections(const formats::Field& joints, const std::optional<VelocityBins>& bins);
std::string family_sections_yaml(const std::vector<JointCalibration>& joints);  // "joints:\n  - joint: 1 ..."

// C++ for a constexpr function body over a Parameters<N> named `p`: the velocity tables as
// arrays at namespace scope (`arrays`, names from `prefix`) and the assignments (`body`).
struct FamilyAssignmentsCpp {
  std::string arrays, body;
};
FamilyAssignmentsCpp family_assignments_cpp(const std::vector<JointCalibration>& joints,
                                            const std::optional<VelocityBins>& bins, const std::string& prefix);

}  // namespace tauguard::calibration
