#include "tauguard/codegen/emit/detector_header.hpp"

#include <filesystem>

#include "tauguard/codegen/filters/butterworth.hpp"
#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/formats/calibration/family_sections.hpp"
#include "tauguard/formats/common/text.hpp"

namespace tauguard::codegen {
namespace {

namespace det = ::tauguard::detector;
using detector_file::DetectorFile;

std::string num(double v) { return formats::cpp_double(v); }

std::string family_enum(const std::string& name) {
  return std::string("Family::k") + det::kFamilyInfo.of(static_cast<det::Family>(det::family_index(name.c_str()))).cpp_name;
}

// The friction of joint j from the model's description, as the detector's observer `which`
// (motor_friction or link_friction) takes it: LuGre or the sigmoid where it has one, else
// Coulomb with separate levels per direction and viscous (thesis eq. 2.7, 2.8, 5.4; Gaz et
// al. 2019).
std::string description_friction(const char* which, const robot::Friction& f, int j, double deadband) {
  const std::string at = std::string("  p.") + which + "[" + std::to_string(j) + "] = {";
  if (f.sigmoid) {
    const robot::Sigmoid& g = *f.sigmoid;
    return at + ".kind = FrictionKind::kSigmoid, .phi1 = " + num(g.phi1) + ", .phi2 = " + num(g.phi2) + ", .phi3 = " +
           num(g.phi3) + "};\n";
  }
  if (f.lugre) {
    const robot::LuGre& l = *f.lugre;
    return at + ".kind = FrictionKind::kLuGre, .viscous = 0.0, .sigma0 = " + num(l.sigma0) + ", .sigma1 = " +
           num(l.sigma1) + ", .sigma2 = " + num(l.sigma2) + ", .fc = " + num(l.coulomb) + ", .fs = " + num(l.stiction) +
           ", .alpha = " + num(l.stribeck_velocity > 0 ? 1.0 / l.stribeck_velocity : 0.0) + "};\n";
  }
  return at + ".kind = FrictionKind::kCoulombViscous, .coulomb_plus = " + num(f.coulomb_pos) + ", .coulomb_minus = " +
         num(f.coulomb_neg) + ", .viscous = " + num(f.viscous) + ", .deadband = " + num(deadband) + "};\n";
}

std::string motor_friction(const DetectorFile& d, const robot::Friction& f, int j) {
  if (!d.motor_friction_from_description) return "";
  return description_friction("motor_friction", f, j, d.motor_coulomb_deadband_rad_s);
}

std::string list(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += "//   " + s + "\n";
  return out;
}

}  // namespace

std::string detector_header(const DetectorFile& d, const robot::RobotDescription& model, const std::string& source) {
  const std::string n = std::to_string(d.dof);
  const std::string& r = d.robot;
  const double rate = 1.0 / d.sample_time_s;
  std::string h = "// GENERATED FILE - DO NOT EDIT.\n// Generator: tauguard-gen --detector " + source +
                  " (codegen/emit/detector_header.cpp)\n//\n// The detector's default parameters for robot '" + r +
                  "' (docs/detector-file.md), its binding to the\n// generated model " + r + "/" + r +
                  "_model*.hpp, and their fixed-point quantisation made by the compiler.\n// Sources:\n" +
                  list(d.sources) + "#pragma once\n\n#include \"detector/config.hpp\"\n#include \"detector/model_binding.hpp\"\n"
                  "#include \"detector/parameters.hpp\"\n#include \"" + r + "/" + r + "_model.hpp\"\n#include \"" + r + "/" + r +
                  "_model_fx.hpp\"\n\nTAUGUARD_DETECTOR_MODEL_BINDING(" + r + ")\n\nnamespace tauguard::detector::robots::" + r +
                  " {\n\ninline constexpr const char* kName = \"" + r + "\";\ninline constexpr int kDof = " + n + ";\n\n";
  const calibration::FamilyAssignmentsCpp families = calibration::family_assignments_cpp(d.joints, d.velocity_bins, "kJoint");
  if (!families.arrays.empty()) h += families.arrays + "\n";
  h += "constexpr Parameters<" + n + "> parameters() {\n  Parameters<" + n + "> p;\n  p.sample_time = " + num(d.sample_time_s) +
       ";  // s\n";
  const auto filter = [&](const char* member, const detector_file::FilterSpec& f) {
    h += "  // Butterworth, order " + std::to_string(f.order) + ", cutoff " + formats::round_trip(f.cutoff_hz) + " Hz at " +
         formats::round_trip(rate) + " Hz\n  p." + member + " = " +
         filters::sos_design_initializer(filters::butterworth_design(f.order, f.cutoff_hz, rate), num, "  ") + ";\n";
  };
  filter("velocity_filter", d.velocity_filter);
  filter("acceleration_filter", d.acceleration_filter);
  if (d.module_velocity) h += "  p.use_module_velocity = true;\n";
  if (d.module_acceleration) h += "  p.use_module_acceleration = true;\n";
  h += std::string("  p.has_torque_sensors = ") + (d.torque_sensors ? "true" : "false") + ";\n";
  if (d.model_based_uses_sensor) h += "  p.model_based_uses_sensor = true;\n";
  h += "  // The model's rotor inertia (the torque-sensor side's M - I_r).\n  for (int j = 0; j < kDof; ++j) p.rotor_inertia[j] = "
       "::tauguard::generated::" + r + "::kRotorInertia[j];\n";
  for (int j = 0; j < d.dof; ++j) {
    const auto J = static_cast<std::size_t>(j);
    const std::string at = "[" + std::to_string(j) + "] = ";
    const robot::Joint& joint = model.joints[J];
    h += "  // joint " + std::to_string(j + 1) + "\n  p.observer_gain" + at + num(d.observer_gain[J]) + ";\n";
    h += motor_friction(d, joint.friction, j);
    if (d.link_friction && d.link_friction->from_description) {
      h += description_friction("link_friction", joint.friction, j, d.link_friction->deadband_rad_s);
    } else if (d.link_friction) {
      const detector_file::LinkFriction& l = *d.link_friction;
      h += "  p.link_friction" + at + "{.kind = FrictionKind::kCoulombViscous, .coulomb_plus = " + num(l.coulomb_plus[J]) +
           ", .coulomb_minus = " + num(l.coulomb_minus[J]) + ", .viscous = " + num(l.viscous[J]) +
           ", .deadband = " + num(l.deadband_rad_s) + "};\n";
    }
    for (const auto& [family, on] : d.enabled) {
      if (on[J]) h += "  p.enabled[static_cast<int>(" + family_enum(family) + ")]" + at + "true;\n";
    }
    // The monitors' plausibility limits from the model's joint limits.
    const robot::JointLimits& lim = joint.limits;
    h += "  p.position_min" + at + num(lim.position_min - d.position_margin_rad) + ";\n  p.position_max" + at +
         num(lim.position_max + d.position_margin_rad) + ";\n  p.motor_torque_max" + at + num(d.torque_factor * lim.torque) +
         ";\n  p.sensor_torque_max" + at + num(d.torque_factor * lim.torque) + ";\n  p.velocity_max" + at +
         num(lim.velocity) + ";\n  p.acceleration_max" + at + num(lim.acceleration) + ";\n";
  }
  for (const auto& [family, ratio] : d.contact_ratio) {
    h += "  p.contact_ratio[static_cast<int>(" + family_enum(family) + ")] = " + num(ratio) + ";\n";
  }
  h += "  // The families' values, joint by joint.\n" + families.body;
  h += "  p.stale_cycles = " + std::to_string(d.stale_cycles) + ";\n";
  if (d.combination == "any") h += "  p.combination = Combination::kAny;\n";
  if (d.combination == "named") h += "  p.combination = Combination::kNamed;\n  p.named_family = " + family_enum(d.named_family) + ";\n";
  if (d.combination == "k_of_n") h += "  p.combination = Combination::kKOfN;\n  p.k_of_n = " + std::to_string(d.k_of_n) + ";\n";
  h += "  return p;\n}\n\ninline constexpr Parameters<" + n + "> kDefaults = parameters();\ninline constexpr Config<FixedArith, " + n +
       "> kFixedConfig = quantize<FixedArith>(kDefaults);\n\n}  // namespace tauguard::detector::robots::" + r + "\n";
  return h;
}

}  // namespace tauguard::codegen
