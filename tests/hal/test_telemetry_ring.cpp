// The telemetry ring (hal/telemetry/ring_sink.hpp): records come out in the order they went
// in, a full ring refuses the new record and counts it instead of waiting or overwriting,
// and draining makes room again, across the wrap of its storage.
#include <gtest/gtest.h>

#include <cstdint>

#include "tauguard/hal/interfaces/telemetry_sink.hpp"
#include "tauguard/hal/telemetry/ring_sink.hpp"

namespace tauguard::hal {
namespace {

struct Record {
  std::uint32_t cycle = 0;
  std::int32_t residual = 0;
};
using Ring = RingSink<Record, 4>;
static_assert(TelemetrySink<Ring, Record>);

TEST(TelemetryRing, FirstInFirstOut) {
  Ring ring;
  for (std::uint32_t k = 1; k <= 3; ++k) EXPECT_TRUE(ring.publish({k, -static_cast<std::int32_t>(k)}));
  EXPECT_EQ(ring.size(), 3u);
  Record r;
  for (std::uint32_t k = 1; k <= 3; ++k) {
    ASSERT_TRUE(ring.pop(r));
    EXPECT_EQ(r.cycle, k);
    EXPECT_EQ(r.residual, -static_cast<std::int32_t>(k));
  }
  EXPECT_FALSE(ring.pop(r));
  EXPECT_EQ(ring.size(), 0u);
}

TEST(TelemetryRing, AFullRingDropsTheNewRecordAndKeepsTheOld) {
  Ring ring;
  for (std::uint32_t k = 1; k <= 4; ++k) EXPECT_TRUE(ring.publish({k, 0}));
  EXPECT_FALSE(ring.publish({5, 0}));
  EXPECT_FALSE(ring.publish({6, 0}));
  EXPECT_EQ(ring.dropped(), 2u);
  EXPECT_EQ(ring.published(), 4u);
  Record r;
  ASSERT_TRUE(ring.pop(r));
  EXPECT_EQ(r.cycle, 1u);  // the oldest survived; nothing was overwritten
  EXPECT_TRUE(ring.publish({7, 0}));
  std::uint32_t expected[] = {2, 3, 4, 7};
  for (std::uint32_t e : expected) {
    ASSERT_TRUE(ring.pop(r));
    EXPECT_EQ(r.cycle, e);
  }
}

// A consumer slower than the producer: over many wraps of the storage every record it
// gets is in order, and taken + dropped accounts for every record published.
TEST(TelemetryRing, SlowReaderLosesRecordsButNeverOrder) {
  Ring ring;
  std::uint32_t last = 0, got = 0;
  Record r;
  for (std::uint32_t k = 1; k <= 1000; ++k) {
    ring.publish({k, 0});
    if (k % 3 == 0 && ring.pop(r)) {  // one record every third cycle
      EXPECT_GT(r.cycle, last);
      last = r.cycle;
      ++got;
    }
  }
  while (ring.pop(r)) {
    EXPECT_GT(r.cycle, last);
    last = r.cycle;
    ++got;
  }
  EXPECT_EQ(ring.published() + ring.dropped(), 1000u);
  EXPECT_EQ(got, ring.published());
  EXPECT_GT(ring.dropped(), 0u);
}

}  // namespace
}  // namespace tauguard::hal
