// Every Output field element as a (name, value) pair, in file order, for comparing two
// runs and naming what differs ("r[2]", "upper[time_variant][0]").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tauguard/formats/replay/replay_format.hpp"

namespace tauguard::replay {

struct FieldValue {
  std::string name;
  std::int64_t value;
};

std::vector<FieldValue> flatten(const OutputT& out);

}  // namespace tauguard::replay
