// Deliberately allocates: linked into tauguard-bad-heap (toolchain/mcu/CMakeLists.txt), whose
// link must fail on the wrapped heap symbols (ctest mcu_link_rejects_heap), or the no-heap
// check could not fail.
#include <cstdlib>

namespace {
int* volatile g_sink = nullptr;
struct Allocates {
  Allocates() {
    g_sink = new int[4];
    g_sink = static_cast<int*>(std::malloc(16));
  }
} g_allocates;
}  // namespace
