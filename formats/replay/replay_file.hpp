// Host side of the replay files (replay_format.hpp): whole files in memory, checked, for a
// robot of any joint count (read from the file's header). Throws std::runtime_error naming
// the file and what is wrong.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/formats/replay/output_fields.hpp"
#include "tauguard/formats/replay/replay_format.hpp"

namespace tauguard::replay {

// An output file as its bytes: the records are decoded one at a time (fields(k)), since a
// long recording holds tens of thousands of them.
struct OutputFile {
  std::string path;
  Header header;
  int joints = 0;
  std::vector<std::uint8_t> bytes;  // the whole file
  std::size_t header_bytes = 0, record_bytes = 0;
  std::vector<StepTicks> ticks;  // timer ticks of each step (0 in the host's file)

  std::size_t records() const { return ticks.size(); }
  // Record k's Output fields, in file order, with their byte offsets in the file.
  std::vector<FieldValue> fields(std::size_t k) const;
};

OutputFile read_outputs(const std::string& path);
// Writes f's bytes (after a change to them) to path.
void write_output_bytes(const std::string& path, const OutputFile& f);

template <int N>
void write_outputs(const std::string& path, const Header& header, const std::vector<detector::Output<Arith, N>>& outputs,
                   const std::vector<StepTicks>& ticks);
template <int N>
void write_inputs(const std::string& path, const detector::Config<Arith, N>& config,
                  const std::vector<detector::Input<Arith, N>>& inputs);

template <int N, class F>
decltype(auto) with_joints_from(int n, F& f) {
  if (n == N) return f.template operator()<N>();
  if constexpr (N < kMaxJoints) {
    return with_joints_from<N + 1>(n, f);
  } else {
    throw std::runtime_error("replay files carry 1 to " + std::to_string(kMaxJoints) + " joints, not " + std::to_string(n));
  }
}

// Calls f.template operator()<N>() for the joint count n (1 to kMaxJoints); throws for another.
template <class F>
decltype(auto) with_joints(int n, F&& f) {
  return with_joints_from<1>(n, f);
}

}  // namespace tauguard::replay
