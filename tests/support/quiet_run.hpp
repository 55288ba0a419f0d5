// Run options for a scene run inside a test: no progress line, no trace, the double twin
// (faster, and within 2 mN m of the fixed-point build; the bit-exact tests use the fixed one).
#pragma once

#include "tauguard/host_sim/scene/run_scene.hpp"

namespace tauguard::test {

inline sim::RunOptions quiet_double_run(double duration_s) {
  sim::RunOptions o;
  o.fixed_point = false;
  o.record_trace = false;
  o.progress = false;
  o.duration_s = duration_s;
  return o;
}

}  // namespace tauguard::test
