// Every Output field element as a (name, value) pair, in file order, for comparing two
// runs and naming what differs ("r[2]", "upper[time_variant][0]"), with where it lies in
// the record (so that a test can flip one bit of it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tauguard/formats/replay/replay_format.hpp"

namespace tauguard::replay {

struct FieldValue {
  std::string name;
  std::int64_t value;
  std::size_t offset = 0;  // bytes from the record's start
};

template <int N>
std::vector<FieldValue> flatten(const detector::Output<Arith, N>& out);

}  // namespace tauguard::replay
