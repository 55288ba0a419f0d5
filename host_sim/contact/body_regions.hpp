// Human body regions as spring and mass, after ISO/TS 15066:2016 "Robots and robotic
// devices - Collaborative robots", Annex A, Table A.3 (effective spring constant K and
// effective mass m_H per body region, the two-body model of transient contact). These are
// facts copied from the standard with citation; see body_regions.cpp for the table.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace tauguard::sim {

struct BodyRegion {
  std::string_view name;         // lookup key, e.g. "chest"
  std::string_view iso_name;     // the region as the standard names it
  double stiffness_n_per_mm;     // K, N/mm (as tabulated)
  double effective_mass_kg;      // m_H, kg
  double stiffness_n_per_m() const { return stiffness_n_per_mm * 1000.0; }
};

// All twelve regions, in the standard's order.
std::span<const BodyRegion> body_regions();

// By name: skull, face, neck, back, chest, abdomen, pelvis, upper_arm, lower_arm, hand,
// thigh, lower_leg. Unknown names throw std::invalid_argument listing the valid ones.
const BodyRegion& body_region(std::string_view name);

}  // namespace tauguard::sim
