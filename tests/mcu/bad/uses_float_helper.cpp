// Deliberately needs a floating-point helper: a double converted to a 64-bit integer is
// __aeabi_d2lz on every Cortex-M (no FPU instruction does it). Linked into
// tauguard-bad-float (toolchain/mcu/CMakeLists.txt), whose symbol check must fail (ctest
// mcu_image_check_rejects_float_helper), or the check could not fail.
namespace {
volatile double g_source = 2.5;
volatile long long g_sink = 0;
struct Converts {
  Converts() { g_sink = static_cast<long long>(g_source * 3.0); }
} g_converts;
}  // namespace
