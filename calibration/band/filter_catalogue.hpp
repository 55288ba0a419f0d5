// The generated velocity/acceleration filter designs with their order, cut-off and rate, from
// the one list of detector/shipped_filters.hpp: B_Q depends on the rate as well as the
// design (the filter's lag in seconds).
#pragma once

#include <string>
#include <vector>

#include "tauguard/firmware/detector/sos_filter_design.hpp"

namespace tauguard::calibration::band {

struct NamedFilter {
  std::string name;   // e.g. butterworth5_20hz_1khz
  int order = 0;
  double cutoff_hz = 0;
  double rate_hz = 0;  // the sample rate the design is for; the estimator runs at 1/rate_hz
  const detector::SosDesign* design = nullptr;
};

// Every shipped design, in the order of TAUGUARD_FILTERS (codegen/CMakeLists.txt); a test
// keeps the two lists equal.
const std::vector<NamedFilter>& shipped_filters();

// The design called `name`; throws std::invalid_argument naming it and listing the shipped ones.
const NamedFilter& filter_named(const std::string& name);

}  // namespace tauguard::calibration::band
