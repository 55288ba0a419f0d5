// The stage probe (detector/stage_probe.hpp): the detector marks every stage of a step in
// order, skips the processing stages for a repeated sample, and a probe changes nothing it
// computes (the Cortex-M stages image relies on both, docs/mcu.md).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "tauguard/firmware/detector/detector.hpp"
#include "lwr4/lwr4_detector.hpp"
#include "support/detector_harness.hpp"
#include "support/robots.hpp"

namespace tauguard::detector {
namespace {

constexpr int kN = 7;

struct RecordingProbe {
  static inline std::vector<int> marks;  // -1 for begin(), else the stage that ended
  static void begin() { marks.push_back(-1); }
  static void end(Stage s) { marks.push_back(static_cast<int>(s)); }
};

std::unique_ptr<Parameters<kN>> all_families() {
  auto p = test::base_parameters_for<kN>(test::shipped_robot("lwr4"), 1e-3, 20.0);
  for (int j = 0; j < kN; ++j) {
    for (int f = 0; f < kNumFamilies; ++f) p->enabled[f][j] = true;
    p->constant_beta[j] = p->constant_sensor_beta[j] = 1.0;
    p->model_band_constant[j] = 0.5;
    p->tv_alpha[j] = 1.0;
  }
  p->has_torque_sensors = true;
  return p;
}

Input<FixedArith, kN> sample(std::uint32_t k) {
  Input<FixedArith, kN> in;
  in.sequence = k;
  for (int j = 0; j < kN; ++j) {
    in.q[j] = FixedArith::angle(0.1 * j + 1e-4 * k);
    in.qd[j] = FixedArith::signal(0.1);
    in.tau_m[j] = in.tau_s[j] = FixedArith::signal(0.2 * j - 0.5 + 1e-3 * k);
  }
  return in;
}

TEST(DetectorStages, EveryStageIsMarkedInOrderAndARepeatedSampleSkipsTheProcessing) {
  auto p = all_families();
  const auto cfg = std::make_unique<Config<FixedArith, kN>>(quantize<FixedArith>(*p));
  auto det = std::make_unique<Detector<FixedArith, models::lwr4::Model<FixedArith>, RecordingProbe>>(*cfg);
  RecordingProbe::marks.clear();
  det->step(sample(1));
  std::vector<int> expected = {-1};
  for (int s = 0; s < kNumStages; ++s) expected.push_back(s);
  EXPECT_EQ(RecordingProbe::marks, expected);

  RecordingProbe::marks.clear();
  det->step(sample(1));  // the same sequence number: not fresh
  EXPECT_EQ(RecordingProbe::marks,
            (std::vector<int>{-1, static_cast<int>(Stage::kMonitor), static_cast<int>(Stage::kDecision)}));
}

TEST(DetectorStages, AProbeChangesNothingTheDetectorComputes) {
  auto p = all_families();
  const auto cfg = std::make_unique<Config<FixedArith, kN>>(quantize<FixedArith>(*p));
  auto plain = std::make_unique<Detector<FixedArith, models::lwr4::Model<FixedArith>>>(*cfg);
  auto probed = std::make_unique<Detector<FixedArith, models::lwr4::Model<FixedArith>, RecordingProbe>>(*cfg);
  for (std::uint32_t k = 1; k <= 500; ++k) {
    const auto in = sample(k);
    const auto& a = plain->step(in);
    const auto& b = probed->step(in);
    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "cycle " << k;
  }
  EXPECT_NE(plain->output().r[1].raw, 0);  // the run computed residuals, not zeros
}

}  // namespace
}  // namespace tauguard::detector
