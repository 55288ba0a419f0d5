// The out-of-line step and its empty twin (step_timed.hpp says why they are out of line).
#include "tauguard/toolchain/replay/step_timed.hpp"

namespace tauguard::replay {

[[gnu::noinline]] const OutputT& step_out_of_line(ImageDetector& d, const InputT& in) { return d.step(in); }

[[gnu::noinline]] void empty_out_of_line() { __asm__ volatile(""); }

}  // namespace tauguard::replay
