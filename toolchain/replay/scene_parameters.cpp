#include "replay/scene_parameters.hpp"

#include <stdexcept>
#include <string>

#include "detector/defaults/lwr4.hpp"
#include "scene/detector_settings.hpp"

namespace tauguard::replay {

namespace det = tauguard::detector;

det::Parameters<7> scene_parameters(const sim::SceneSpec& s, bool all_families) {
  if (s.robot != "lwr4") throw std::runtime_error(s.file + ": the replay image carries the LWR's detector, not '" + s.robot + "'");
  det::Parameters<7> p = det::defaults::kLwr4Defaults;
  sim::apply_detector_settings(s, p);  // exactly run_scene's setup, calibration included
  if (all_families) {
    for (auto& row : p.enabled) {
      for (bool& e : row) e = true;
    }
  }
  return p;
}

}  // namespace tauguard::replay
