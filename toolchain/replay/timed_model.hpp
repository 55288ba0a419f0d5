// A model binding that times the generated model's functions inside the detector's step:
// the same calls as the image robot's generated binding (it forwards to it), each between two
// timer reads, the ticks added to stage_ticks; and a stage probe
// (detector/stage_probe.hpp) that times the detector's own stages the same way. Used by the stages image
// (tauguard-replay-stages, toolchain/mcu/CMakeLists.txt); its outputs are checked bit-exact
// like the plain image's.
#pragma once

#include <cstdint>

#include "tauguard/firmware/detector/stage_probe.hpp"
#include "tauguard/hal/mps2/board.hpp"
#include "tauguard/hal/mps2/cmsdk_timer.hpp"
#include "tauguard/toolchain/replay/image_robot.hpp"

namespace tauguard::replay {

// Ticks of the current step, per stage; the image clears them before each step.
struct StageTicks {
  std::uint32_t observer_terms = 0;            // p, C'qd, g, without the model-based family
  std::uint32_t observer_and_model_terms = 0;  // the same and tau, B_c (model-based family)
  std::uint32_t stage[detector::kNumStages] = {};  // the detector's stages (stage_probe.hpp)
};
inline StageTicks stage_ticks;

inline std::uint32_t stage_clock() {
  __asm__ volatile("" ::: "memory");
  const std::uint32_t t = hal::mps2::CmsdkTimer(hal::mps2::kTimer0Base).now();
  __asm__ volatile("" ::: "memory");
  return t;
}

// The detector's stage probe: the ticks since the previous mark go to the stage that just
// ended. kObservers includes the model function above (timed inside it as well).
struct TimedStages {
  static inline std::uint32_t last = 0;
  static void begin() { last = stage_clock(); }
  static void end(detector::Stage s) {
    const std::uint32_t now = stage_clock();
    stage_ticks.stage[static_cast<int>(s)] += hal::elapsed(last, now);
    last = now;
  }
};

struct TimedModel {
  using Inner = ImageModel<Arith>;
  static constexpr int kDof = Inner::kDof;
  using A = std::int32_t[kDof];
  using V = Arith::Signal[kDof];

  static void observer_terms(const A& q, const V& qd, V& p, V& ctqd, V& g, fx::Status& st) {
    const std::uint32_t t0 = stage_clock();
    Inner::observer_terms(q, qd, p, ctqd, g, st);
    stage_ticks.observer_terms += stage_clock() - t0;
  }
  static void observer_and_model_terms(const A& q, const V& qd, const V& qdd, V& p, V& ctqd, V& g, V& tau, V& band,
                                       fx::Status& st) {
    const std::uint32_t t0 = stage_clock();
    Inner::observer_and_model_terms(q, qd, qdd, p, ctqd, g, tau, band, st);
    stage_ticks.observer_and_model_terms += stage_clock() - t0;
  }
  // A run's payload (untimed: the recordings the bench replays carry none).
  static constexpr int kPayloadOutputs = Inner::kPayloadOutputs;
  static void payload_observer_regressor(const A& q, const V& qd, Arith::Signal (&y)[3 * kPayloadOutputs], fx::Status& st) {
    Inner::payload_observer_regressor(q, qd, y, st);
  }
  static void payload_regressor(const A& q, const V& qd, const V& qdd, Arith::Signal (&y)[kPayloadOutputs], fx::Status& st) {
    Inner::payload_regressor(q, qd, qdd, y, st);
  }
};

}  // namespace tauguard::replay
