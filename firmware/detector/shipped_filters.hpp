// Every generated velocity/acceleration filter design (firmware/generated/filters/, made by
// tauguard-filter from the TAUGUARD_FILTERS list of codegen/CMakeLists.txt; docs/filters.md)
// by the name that scenes, logs and the calibration tools use: the one list that knows
// them, for host programs that choose a filter at run time. An MCU image includes its
// design directly.
//
// X(name, constant, order, cutoff_hz, rate_hz): a design's constants carry no sample rate,
// so the list pairs each with the rate it was designed for.
#pragma once

#include <string_view>

#include "detector/sos_filter_design.hpp"
#include "filters/butterworth5_20hz_1khz.hpp"
#include "filters/butterworth5_20hz_333hz.hpp"

#define TAUGUARD_SHIPPED_FILTERS(X)                                              \
  X(butterworth5_20hz_1khz, kButterworth5_20Hz1Khz, 5, 20.0, 1000.0)            \
  X(butterworth5_20hz_333hz, kButterworth5_20Hz333Hz, 5, 20.0, 1000.0 / 3.0)

namespace tauguard::detector {

// The design called `name`, or nullptr.
inline const SosDesign* shipped_filter(std::string_view name) {
#define TAUGUARD_FIND(fname, constant, order, cutoff, rate) \
  if (name == #fname) return &::tauguard::generated::filters::constant;
  TAUGUARD_SHIPPED_FILTERS(TAUGUARD_FIND)
#undef TAUGUARD_FIND
  return nullptr;
}

// The names, comma separated, for messages.
#define TAUGUARD_FILTER_NAME(fname, constant, order, cutoff, rate) #fname ", "
inline constexpr std::string_view kShippedFilterNamesJoined = TAUGUARD_SHIPPED_FILTERS(TAUGUARD_FILTER_NAME);
#undef TAUGUARD_FILTER_NAME
inline constexpr std::string_view kShippedFilterNames =
    kShippedFilterNamesJoined.substr(0, kShippedFilterNamesJoined.size() - 2);

}  // namespace tauguard::detector
