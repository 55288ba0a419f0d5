// Compiled with -mgeneral-regs-only (tests/CMakeLists.txt): the fixed-point detector for
// every shipped robot, with a configuration quantized at compile time, must build without
// a single floating-point instruction. The heap is excluded by the link check of
// detector_no_heap (tests/CMakeLists.txt), which links this object without an allocator.
#include "lwr4/lwr4_detector.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model_fx.hpp"
#include "puma560/puma560_detector.hpp"
#include "tauguard/firmware/detector/detector.hpp"
#include "tauguard/firmware/detector/model_binding.hpp"

// lwr4_zero_pattern is a model without a detector file (robots/CMakeLists.txt): its binding
// is made here.
TAUGUARD_DETECTOR_MODEL_BINDING(lwr4_zero_pattern)

namespace tauguard::detector {

template <class Model>
using FixedDetector = Detector<FixedArith, Model>;

const Output<FixedArith, 7>& integer_only_step_lwr4(FixedDetector<models::lwr4::Model<FixedArith>>& d,
                                                    const Input<FixedArith, 7>& in) {
  return d.step(in);
}
const Output<FixedArith, 7>& integer_only_step_lwr4_zero_pattern(
    FixedDetector<models::lwr4_zero_pattern::Model<FixedArith>>& d, const Input<FixedArith, 7>& in) {
  return d.step(in);
}
const Output<FixedArith, 6>& integer_only_step_puma560(FixedDetector<models::puma560::Model<FixedArith>>& d,
                                                       const Input<FixedArith, 6>& in) {
  return d.step(in);
}

// The shipped defaults, quantised by the compiler, in statically allocated detectors
// (constant-initialised: no constructor runs, no guard variable): no floating point either.
FixedDetector<models::lwr4::Model<FixedArith>> default_lwr4(robots::lwr4::kFixedConfig);
FixedDetector<models::puma560::Model<FixedArith>> default_puma560(robots::puma560::kFixedConfig);
const Output<FixedArith, 7>& integer_only_default_lwr4(const Input<FixedArith, 7>& in) { return default_lwr4.step(in); }
const Output<FixedArith, 6>& integer_only_default_puma560(const Input<FixedArith, 6>& in) {
  return default_puma560.step(in);
}

// Gaz et al.'s sigmoid, quantised by the compiler (its table too) and stepped: the kind the
// shipped defaults do not use, integer-only like the others.
inline constexpr FrictionConfig<FixedArith> kSigmoidFriction =
    quantize_friction<FixedArith>({.kind = FrictionKind::kSigmoid, .phi1 = 0.87224, .phi2 = 9.0657, .phi3 = 0.025882}, 1e-3);
FixedArith::Signal integer_only_sigmoid_friction(FrictionState<FixedArith>& s, FixedArith::Signal qd, fx::Status& st) {
  return friction_step(kSigmoidFriction, s, qd, st);
}

}  // namespace tauguard::detector
