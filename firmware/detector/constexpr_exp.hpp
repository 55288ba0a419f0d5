// exp for constant evaluation (std::exp is not constexpr in C++20), for the constants and
// tables quantize() and the friction tables compute in the compiler.
#pragma once

namespace tauguard::detector::config_detail {

// Range reduction by ln 2, then the Taylor series to 1 ulp for |r| <= 0.35.
constexpr double cexp(double x) {
  constexpr double kLn2 = 0.69314718055994530942;
  int k = 0;
  while (x > 0.35) {
    x -= kLn2;
    ++k;
  }
  while (x < -0.35) {
    x += kLn2;
    --k;
  }
  double term = 1, sum = 1;
  for (int i = 1; i < 24; ++i) {
    term *= x / i;
    sum += term;
  }
  for (; k > 0; --k) sum *= 2;
  for (; k < 0; ++k) sum /= 2;
  return sum;
}

}  // namespace tauguard::detector::config_detail
