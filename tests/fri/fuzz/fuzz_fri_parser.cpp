// libFuzzer target for the FRI datagram codec (hal/fri/): any byte string as a measurement
// datagram and as a command datagram. Besides "no crash, no undefined behaviour" (ASan,
// UBSan) it checks properties that must hold for every accepted input:
//   - a parsed measurement re-encodes to exactly the same bytes;
//   - the shim's reply to it (mirrored_reply) encodes to a command that parse_command
//     accepts (so an accepted datagram can never make the shim send a NaN or infinity);
//   - a parsed command re-encodes to the same bytes.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "tauguard/hal/fri/command_codec.hpp"
#include "tauguard/hal/fri/measurement_codec.hpp"
#include "tauguard/hal/fri/sequence_tracker.hpp"

namespace {
const tauguard::fri::PlausibleRanges kRanges = tauguard::fri::lwr4_plausible_ranges();
tauguard::fri::SequenceTracker g_sequence;  // carried across inputs, as in the shim
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tauguard::fri;
  Measurement m;
  const ParseResult r = parse_measurement(data, size, kRanges, m);
  if (rejection_name(r.reason)[0] == '\0') std::abort();
  if (r.ok()) {
    std::uint8_t again[kMeasurementSize];
    encode_measurement(m, again);
    if (std::memcmp(again, data, kMeasurementSize) != 0) std::abort();
    (void)g_sequence.observe(m.head.send_seq);
    const Command reply = mirrored_reply(m, 1);
    std::uint8_t bytes[kCommandSize];
    encode_command(reply, bytes);
    Command back;
    if (!parse_command(bytes, sizeof bytes, back).ok()) std::abort();
    if (back.head.refl_seq != m.head.send_seq) std::abort();
  }
  Command c;
  if (parse_command(data, size, c).ok()) {
    std::uint8_t again[kCommandSize];
    encode_command(c, again);
    if (std::memcmp(again, data, kCommandSize) != 0) std::abort();
  }
  return 0;
}
