#include "tauguard/host_sim/scene/detector_settings.hpp"

#include <cstddef>
#include <optional>
#include <tuple>
#include <string>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/firmware/detector/joint_counts.hpp"
#include "tauguard/firmware/detector/shipped_filters.hpp"
#include "tauguard/formats/calibration/calibration_apply.hpp"
#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {
namespace {

namespace det = ::tauguard::detector;

[[noreturn]] void scene_fail(const SceneSpec& s, const std::string& what) { throw SceneError(s.file + ": " + what); }

int family_index(const std::string& name) { return det::family_index(name.c_str()); }

}  // namespace

template <int N>
void apply_detector_settings(const SceneSpec& s, det::Parameters<N>& p) {
  p.sample_time = s.control_period_s;
  // A fitted calibration replaces the defaults' thresholds; the scene's own parameters
  // below still win, and the result must be at the period and K_I it was fitted for.
  std::optional<calibration::Calibration> cal;
  try {
    if (!s.calibration_file.empty()) {
      cal = calibration::load_calibration(s.calibration_file);
      calibration::apply_calibration(*cal, s.robot, p);
    }
  } catch (const calibration::CalibrationError& e) {
    scene_fail(s, std::string("detector.calibration: ") + e.what());
  }
  if (!s.velocity_filter.empty()) {
    const det::SosDesign* design = det::shipped_filter(s.velocity_filter);
    if (!design) {
      scene_fail(s, "detector.velocity_filter: unknown filter '" + s.velocity_filter + "' (" +
                        std::string(det::kShippedFilterNames) + ": firmware/generated/filters/)");
    }
    p.velocity_filter = p.acceleration_filter = *design;
  }

  if (!s.families.empty()) {
    for (auto& row : p.enabled) {
      for (bool& e : row) e = false;
    }
    for (const auto& [name, joints] : s.families) {
      const int f = family_index(name);
      for (int j : joints) {
        if (j < 1 || j > N) {
          scene_fail(s, "detector.families." + name + ": joint " + std::to_string(j) + " outside 1.." + std::to_string(N));
        }
        p.enabled[f][j - 1] = true;
      }
    }
  }
  for (const auto& [name, values] : s.family_parameters) {
    // The per-joint numbers of every family, by their Parameters members (the families'
    // descriptions name them), and the observer gain.
    double* target = name == "observer_gain" ? p.observer_gain : nullptr;
    std::string known;
    det::for_each_family([&]<class F>() {
      const auto members = F::parameters(p);
      det::for_each_parameter_index<F>([&](auto index) {
        constexpr std::size_t i = decltype(index)::value;
        constexpr det::ParamInfo info = F::kParams[i];
        if constexpr (info.kind == det::ParamKind::kSignal || info.kind == det::ParamKind::kCoef) {
          known += std::string(known.empty() ? "" : ", ") + info.member;
          if (name == info.member) target = std::get<i>(members);
        }
      });
    });
    if (target == nullptr) scene_fail(s, "detector.parameters." + name + ": unknown parameter (" + known + ", observer_gain)");
    if (static_cast<int>(values.size()) != N) {
      scene_fail(s, "detector.parameters." + name + ": expected " + std::to_string(N) + " values, got " +
                        std::to_string(values.size()));
    }
    for (int j = 0; j < N; ++j) target[j] = values[static_cast<std::size_t>(j)];
  }
  // A family on r_s (its description's residual) needs the joint torque sensors.
  bool sensor_family = false;
  for (const det::FamilyInfo& f : det::kFamilyInfo) {
    if (f.residual != det::Residual::kSensor) continue;
    for (int j = 0; j < N; ++j) sensor_family = sensor_family || p.enabled[static_cast<int>(f.id)][j];
  }
  if (sensor_family && !p.has_torque_sensors) {
    scene_fail(s, "detector.families: a torque-sensor family is enabled but the robot's detector has no torque sensors");
  }
  try {
    if (cal) calibration::check_calibration_matches(*cal, p);
  } catch (const calibration::CalibrationError& e) {
    scene_fail(s, "detector.calibration: " + s.calibration_file + ": " + e.what());
  }
}

// Every joint count a robot of the build may have (any robot is data, docs/detector-file.md),
// not a list of today's robots.
#define TAUGUARD_INSTANTIATE(n) template void apply_detector_settings<n>(const SceneSpec&, det::Parameters<n>&);
TAUGUARD_JOINT_COUNTS(TAUGUARD_INSTANTIATE)
#undef TAUGUARD_INSTANTIATE

}  // namespace tauguard::sim
