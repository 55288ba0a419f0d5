// The stages of Detector::step, for measuring what each one costs. The detector calls
// Probe::begin() when a step starts and Probe::end(stage) after each stage; the default
// probe does nothing and compiles to nothing, so the flashed detector is unchanged. The
// Cortex-M stages image (toolchain/replay/timed_model.hpp) passes a probe that reads a
// timer, which gives instructions per stage under QEMU's -icount (docs/mcu.md).
#pragma once

#include <cstdint>

namespace tauguard::detector {

enum class Stage : std::uint8_t {
  kMonitor,         // HAL fault, freshness, sequence, raw value ranges
  kStateEstimate,   // velocity and acceleration filters, their plausibility
  kObservers,       // model terms, friction, r, r_s, h, the lags; with the model-based
                    // family also its generated terms (inverse dynamics and band)
  kConstantBands,   // constant and constant_sensor (eq. 5.32)
  kModelBasedBand,  // model-based edges from the band of kObservers (eq. 3.36)
  kVelocityBands,   // velocity and velocity_sensor (eq. 4.25 to 4.39)
  kTimeVariantBand, // time-variant (eq. 5.29 to 5.33, 5.39)
  kCrossings,       // every family's band and contact level against its residual
  kDecision,        // combination, latch, candidate link, faults, safe output
};
inline constexpr int kNumStages = 9;

struct NoStageProbe {
  static constexpr void begin() {}
  static constexpr void end(Stage) {}
};

}  // namespace tauguard::detector
