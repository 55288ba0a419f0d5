// Measurement datagrams (KRC -> remote, 916 bytes): parsing with validation, and encoding
// (for the fake KRC in host_sim and the tests). Plain, allocation-free C++: no heap, no
// exceptions, no I/O, so that it can be fuzzed and could run on a small target.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tauguard/hal/fri/datagrams.hpp"
#include "tauguard/hal/fri/plausibility.hpp"
#include "tauguard/hal/fri/rejection.hpp"

namespace tauguard::fri {

struct ParseResult {
  Rejection reason = Rejection::kNone;
  const char* field = "";  // the offending wire field ("msrJntPos"), "" when accepted
  int index = -1;          // its element (0-based), -1 for a whole datagram or a scalar
  bool ok() const { return reason == Rejection::kNone; }
};

// Checks, in this order: the length (exactly 916), datagramId (0x2006), packetSize (916),
// every float finite, the enumerations, the sample times, then the ranges. `out` is filled
// completely only when the framing checks passed; the caller must use it only when ok().
ParseResult parse_measurement(const std::uint8_t* data, std::size_t size, const PlausibleRanges& ranges,
                              Measurement& out);

// Writes exactly kMeasurementSize bytes. Does not validate (tests build bad datagrams).
void encode_measurement(const Measurement& m, std::uint8_t* out);

}  // namespace tauguard::fri
