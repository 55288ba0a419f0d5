// Compiled with -mgeneral-regs-only (see tests/CMakeLists.txt): GCC refuses any floating
// point or SSE use in this translation unit, so the build fails if the fixed-point runtime
// ever uses floating point. Instantiates every template the runtime offers.
#include "tauguard/firmware/fixed/q_format.hpp"
#include "tauguard/firmware/fixed/trig.hpp"

namespace tauguard::fx {

std::int32_t integer_only_sample(std::int32_t a, std::int32_t b, Status& st) {
  std::int32_t v = mul<28, 30, 29>(a, b, st);
  v = add<27, 28, 30>(v, a, st);
  v = sub<29, 27, 31>(v, b, st);
  v = neg<30, 29>(v, st);
  v = rescale<12, 30>(v, st);
  const SinCos sc = sincos_q28(v);
  const Q<30> s{sc.sin_q30};
  return convert<29>(operator_add<30>(s, Q<30>{sc.cos_q30}, st), st).raw;
}

}  // namespace tauguard::fx
