// Compile-time equality of two generated per-joint constant arrays: the defaults of a
// variant robot (puma560_shaft, lwr4_identified) reuse another robot's parameters, and
// static_asserts with this fail the build if the two generated models ever disagree on the
// friction or limits those parameters read.
#pragma once

#include <cstddef>

namespace tauguard::detector::defaults {

template <class T, std::size_t N>
constexpr bool same_constants(const T (&x)[N], const T (&y)[N]) {
  for (std::size_t j = 0; j < N; ++j) {
    if (x[j] != y[j]) return false;
  }
  return true;
}

}  // namespace tauguard::detector::defaults
