#include "tauguard/host_sim/scene/detector_settings.hpp"

#include <optional>
#include <string>

#include "tauguard/firmware/detector/shipped_filters.hpp"
#include "tauguard/formats/calibration/calibration_apply.hpp"
#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {
namespace {

namespace det = ::tauguard::detector;

[[noreturn]] void scene_fail(const SceneSpec& s, const std::string& what) { throw SceneError(s.file + ": " + what); }

int family_index(const std::string& name) {
  for (int f = 0; f < det::kNumFamilies; ++f) {
    if (name == column_name(f)) return f;
  }
  return -1;
}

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
    double* target = nullptr;
    if (name == "constant_beta") target = p.constant_beta;
    else if (name == "constant_sensor_beta") target = p.constant_sensor_beta;
    else if (name == "model_band_constant") target = p.model_band_constant;
    else if (name == "tv_alpha") target = p.tv_alpha;
    else if (name == "tv_gamma") target = p.tv_gamma;
    else if (name == "tv_eps_fr") target = p.tv_eps_fr;
    else if (name == "tv_lwr_c") target = p.tv_lwr_c;
    else if (name == "observer_gain") target = p.observer_gain;
    else {
      scene_fail(s, "detector.parameters." + name +
                        ": unknown parameter (constant_beta, constant_sensor_beta, model_band_constant, tv_alpha, "
                        "tv_gamma, tv_eps_fr, tv_lwr_c, observer_gain)");
    }
    if (static_cast<int>(values.size()) != N) {
      scene_fail(s, "detector.parameters." + name + ": expected " + std::to_string(N) + " values, got " +
                        std::to_string(values.size()));
    }
    for (int j = 0; j < N; ++j) target[j] = values[static_cast<std::size_t>(j)];
  }
  const bool sensor_family = [&] {
    for (int j = 0; j < N; ++j) {
      if (p.enabled[static_cast<int>(det::Family::kConstantSensor)][j] ||
          p.enabled[static_cast<int>(det::Family::kVelocitySensor)][j]) {
        return true;
      }
    }
    return false;
  }();
  if (sensor_family && !p.has_torque_sensors) {
    scene_fail(s, "detector.families: a torque-sensor family is enabled but the robot's detector has no torque sensors");
  }
  try {
    if (cal) calibration::check_calibration_matches(*cal, p);
  } catch (const calibration::CalibrationError& e) {
    scene_fail(s, "detector.calibration: " + s.calibration_file + ": " + e.what());
  }
}

template void apply_detector_settings<6>(const SceneSpec&, det::Parameters<6>&);
template void apply_detector_settings<7>(const SceneSpec&, det::Parameters<7>&);

}  // namespace tauguard::sim
