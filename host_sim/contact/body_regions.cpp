#include "tauguard/host_sim/contact/body_regions.hpp"

#include <array>
#include <stdexcept>

namespace tauguard::sim {

namespace {

// ISO/TS 15066:2016, Annex A, Table A.3 "Effective mass and spring constants for the body
// model". Copied values (K in N/mm, m_H in kg); the short names are tauguard's.
constexpr std::array<BodyRegion, 12> kRegions{{
    {"skull", "skull and forehead", 150, 4.4},
    {"face", "face", 75, 4.4},
    {"neck", "neck", 50, 1.2},
    {"back", "back and shoulders", 35, 40},
    {"chest", "chest", 25, 40},
    {"abdomen", "abdomen", 10, 40},
    {"pelvis", "pelvis", 25, 40},
    {"upper_arm", "upper arm and elbow joint", 30, 3},
    {"lower_arm", "lower arm and wrist joint", 40, 2},
    {"hand", "hands and fingers", 75, 0.6},
    {"thigh", "thighs and knees", 50, 75},
    {"lower_leg", "lower legs", 60, 75},
}};

}  // namespace

std::span<const BodyRegion> body_regions() { return kRegions; }

const BodyRegion& body_region(std::string_view name) {
  for (const BodyRegion& r : kRegions)
    if (r.name == name) return r;
  std::string valid;
  for (const BodyRegion& r : kRegions) valid += (valid.empty() ? "" : ", ") + std::string(r.name);
  throw std::invalid_argument("body_region: unknown body region '" + std::string(name) +
                              "' (ISO/TS 15066 Table A.3 regions: " + valid + ")");
}

}  // namespace tauguard::sim
