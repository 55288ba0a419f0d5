// One detector step between two timer reads, for the replay image's instruction counts.
// The step is called through a function the compiler may not inline (step_timed.cpp), with
// compiler barriers on both sides: otherwise parts of the step could be scheduled before
// the first or after the second (volatile) timer read.
#pragma once

#include <cstdint>

#include "tauguard/firmware/detector/detector.hpp"
#include "tauguard/hal/mps2/cmsdk_timer.hpp"
#include "tauguard/toolchain/replay/image_robot.hpp"
#if TAUGUARD_REPLAY_STAGES
#include "tauguard/toolchain/replay/timed_model.hpp"
#endif

namespace tauguard::replay {

// The plain image steps exactly the binding host_sim uses; the stages image the same
// detector over the timing wrapper of that binding and with the timing stage probe
// (timed_model.hpp).
#if TAUGUARD_REPLAY_STAGES
using ImageDetector = detector::Detector<Arith, TimedModel, TimedStages>;
#else
using ImageDetector = detector::Detector<Arith, ImageModel<Arith>>;
#endif

// The step, out of line (step_timed.cpp).
const OutputT& step_out_of_line(ImageDetector& d, const InputT& in);
// An empty call with the same shape, for the measurement's own cost.
void empty_out_of_line();

inline void barrier() { __asm__ volatile("" ::: "memory"); }

inline const OutputT& step_timed(ImageDetector& d, const InputT& in, const hal::mps2::CmsdkTimer& timer,
                                 std::uint32_t& ticks) {
  barrier();
  const std::uint32_t t0 = timer.now();
  barrier();
  const OutputT& out = step_out_of_line(d, in);
  barrier();
  const std::uint32_t t1 = timer.now();
  barrier();
  ticks = hal::elapsed(t0, t1);
  return out;
}

inline std::uint32_t measure_empty(const hal::mps2::CmsdkTimer& timer) {
  barrier();
  const std::uint32_t t0 = timer.now();
  barrier();
  empty_out_of_line();
  barrier();
  const std::uint32_t t1 = timer.now();
  barrier();
  return hal::elapsed(t0, t1);
}

}  // namespace tauguard::replay
