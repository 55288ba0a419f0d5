// Writes the seed of the CAN receiver's fuzz target: one clean cycle (begin, a sealed
// position and torque frame of each joint for this cycle from the right sender, end), so
// that the short CI run starts at the payload check. Usage: fuzz_can_make_seed FILE
#include <cstdio>
#include <vector>

#include "fuzz_can_script.hpp"

int main(int argc, char** argv) {
  using namespace tauguard::hal::can::fuzz;
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_can_make_seed FILE\n");
    return 2;
  }
  std::vector<Record> script;
  script.push_back({kOpBegin});
  for (int j = 0; j < kJoints; ++j) {
    // sel: joint j, this cycle ((sel >> 2) % 3 == 1), right sender; 0x40: position.
    script.push_back({kOpSealedFrame, static_cast<std::uint8_t>(0x40 + j), 0, {0x01, 0x02, 0x03, static_cast<std::uint8_t>(j)}, 10});
    script.push_back({kOpSealedFrame, static_cast<std::uint8_t>(0x04 + j), 0, {0x00, 0x40, 0xFF, static_cast<std::uint8_t>(j)}, 10});
  }
  script.push_back({kOpEnd});
  std::vector<std::uint8_t> bytes(script.size() * kRecordBytes);
  for (std::size_t k = 0; k < script.size(); ++k) write_record(script[k], bytes.data() + k * kRecordBytes);
  std::FILE* f = std::fopen(argv[1], "wb");
  if (f == nullptr || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fclose(f) != 0) {
    std::fprintf(stderr, "fuzz_can_make_seed: cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
