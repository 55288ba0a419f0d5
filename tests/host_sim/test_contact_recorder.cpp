// The recorder's events against profiles sampled at a control period: start and end within
// one cycle of the profile's, peak equal to the sampled maximum.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tauguard/host_sim/contact/force_profile.hpp"
#include "tauguard/host_sim/contact/recorder.hpp"

namespace tauguard::sim {
namespace {

constexpr double kCycle = 1e-3;
const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();

TEST(ContactRecorder, IntervalsAndPeaksAgreeWithTheAppliedProfiles) {
  const std::vector<ForceProfile> profiles{
      ForceProfile::impulse("hit", {2, kZero}, Eigen::Vector3d(0, 0, 1), 80, 0.05, 1.0),
      ForceProfile::ramp("push", {3, kZero}, Eigen::Vector3d(1, 0, 0), 40, 0.2, 0.5, 0.1, 2.0),
      ForceProfile::clamp("pinch", {4, kZero}, Eigen::Vector3d(0, 1, 0), 150, 0.3, 3.0, 4.0),
      ForceProfile::impulse("hit2", {2, kZero}, Eigen::Vector3d(0, 0, 1), 30, 0.02, 5.0)};
  ContactRecorder rec(3);
  for (long k = 0; k <= 6000; ++k) {
    const double t = static_cast<double>(k) * kCycle;
    // Two profiles on one contact: one sample per cycle of their sum.
    rec.record(0, t, (profiles[0].force(t, kZero, kZero) + profiles[3].force(t, kZero, kZero)).norm());
    rec.record(1, t, profiles[1].force(t, kZero, kZero).norm());
    rec.record(2, t, profiles[2].force(t, kZero, kZero).norm());
  }
  const auto events = rec.events();
  ASSERT_EQ(events.size(), 4u);
  const int contact_of[] = {0, 1, 2, 0};
  for (std::size_t k = 0; k < 4; ++k) {
    const ContactEvent& e = events[k];
    const ForceProfile& p = profiles[k];
    EXPECT_EQ(e.contact, contact_of[k]) << p.name();
    EXPECT_GE(e.t_start, p.t_start()) << p.name();
    EXPECT_LE(e.t_start - p.t_start(), kCycle + 1e-9) << p.name();
    EXPECT_LE(e.t_end, p.t_end()) << p.name();
    EXPECT_LE(p.t_end() - e.t_end, kCycle + 1e-9) << p.name();
    EXPECT_NEAR(e.peak, p.peak(), 1e-9) << p.name();  // every peak falls on a sample here
    EXPECT_FALSE(e.ongoing);
  }
  EXPECT_NEAR(events[0].t_peak, 1.025, 1e-9);
}

TEST(ContactRecorder, OpenEventIsReportedAsOngoing) {
  ContactRecorder rec(1, 0.5);
  rec.record(0, 0.0, 0.4);  // below the threshold
  rec.record(0, 0.1, 2.0);
  rec.record(0, 0.2, 3.0);
  const auto e = rec.events(0);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].ongoing);
  EXPECT_DOUBLE_EQ(e[0].t_start, 0.1);
  EXPECT_DOUBLE_EQ(e[0].t_end, 0.2);
  EXPECT_DOUBLE_EQ(e[0].peak, 3.0);
}

TEST(ContactRecorder, BadSamplesNameContactTimeAndValue) {
  ContactRecorder rec(2);
  rec.record(1, 1.0, 0);
  try {
    rec.record(1, 0.5, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact 1 at t = 0.5 s: time goes back (previous sample at 1 s)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(rec.record(2, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(rec.record(0, 1.0, -1), std::invalid_argument);
  EXPECT_THROW(rec.record(0, 1.0, NAN), std::invalid_argument);
}

}  // namespace
}  // namespace tauguard::sim
