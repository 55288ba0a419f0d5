// The median of a sample (the mean of the two middle values for an even count); empty
// when there is none. Shared by the scoring and the sensitivity tables.
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

namespace tauguard::sim {

inline std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace tauguard::sim
