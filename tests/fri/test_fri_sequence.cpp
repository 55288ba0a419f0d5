// sendSeqCount continuity: wrap, repeats, reordering, losses and single inserted datagrams.
#include <gtest/gtest.h>

#include "tauguard/hal/fri/sequence_tracker.hpp"

namespace tauguard::fri {
namespace {

TEST(FriSequence, WrapsFrom65535ToZero) {
  SequenceTracker t;
  EXPECT_EQ(t.observe(65534), Rejection::kNone);
  EXPECT_EQ(t.observe(65535), Rejection::kNone);
  EXPECT_EQ(t.observe(0), Rejection::kNone);
  EXPECT_EQ(t.observe(1), Rejection::kNone);
  EXPECT_EQ(t.extended(), 65534u + 3u);  // unwrapped: the detector never sees a wrap
  EXPECT_EQ(t.lost(), 0u);
}

TEST(FriSequence, RepeatAndBackwardAreRejected) {
  SequenceTracker t;
  t.observe(100);
  EXPECT_EQ(t.observe(100), Rejection::kSequenceRepeat);
  EXPECT_EQ(t.observe(99), Rejection::kSequenceBackward);
  EXPECT_EQ(t.observe(static_cast<std::uint16_t>(100 - 32767)), Rejection::kSequenceBackward);
  EXPECT_EQ(t.observe(101), Rejection::kNone);
  EXPECT_EQ(t.last(), 101);
}

TEST(FriSequence, SingleInsertedDatagramDoesNotDerailTheStream) {
  SequenceTracker t;
  t.observe(10);
  EXPECT_EQ(t.observe(5000), Rejection::kSequenceJump);  // masquerading insert
  EXPECT_EQ(t.observe(11), Rejection::kNone);             // the real stream goes on
  EXPECT_EQ(t.extended(), 11u);
  EXPECT_EQ(t.lost(), 0u);
}

TEST(FriSequence, RealLossResynchronisesOnTheSecondDatagram) {
  SequenceTracker t;
  t.observe(65530);
  EXPECT_EQ(t.observe(2), Rejection::kSequenceJump);  // 65531..1 lost (7 datagrams), across the wrap
  EXPECT_EQ(t.observe(3), Rejection::kNone);
  EXPECT_EQ(t.last(), 3);
  EXPECT_EQ(t.lost(), 7u);
  EXPECT_EQ(t.extended(), 65530u + 9u);  // the gap shows in the extended count
  EXPECT_EQ(t.observe(4), Rejection::kNone);
}

TEST(FriSequence, StepOverOnlyTheNextOne) {
  SequenceTracker t;
  t.step_over(5);  // not started by an untrusted counter
  EXPECT_FALSE(t.started());
  t.observe(10);
  t.step_over(500);  // not the next: ignored, no candidate either
  EXPECT_EQ(t.observe(501), Rejection::kSequenceJump);
  t.step_over(11);
  EXPECT_EQ(t.last(), 11);
  EXPECT_EQ(t.observe(12), Rejection::kNone);
  EXPECT_EQ(t.extended(), 12u);
}

}  // namespace
}  // namespace tauguard::fri
