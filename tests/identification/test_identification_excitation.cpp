// Excitation trajectories: the conditioning measure tells unexcited parameters from
// excited ones, the search returns the best of its candidates, and the file it writes
// plays in host_sim as exactly the trajectory that was judged.
#include <gtest/gtest.h>

#include <cmath>

#include "tauguard/identification/excitation/fourier_excitation.hpp"
#include "tauguard/identification/excitation/quintic_excitation.hpp"
#include "tauguard/formats/trajectory/limit_check.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/robot/load.hpp"

namespace tauguard::identification {
namespace {

TEST(IdentificationExcitation, OneMovingJointCannotExciteEveryParameter) {
  const RobotModel& robot = robot_model("puma560");
  const ColumnLayout layout = make_layout(robot, {});
  QuinticSearch s;
  s.duration_s = 20;
  s.candidates = 1;
  s.joints = {0};
  const auto one = search_quintic_excitation(robot, layout, s);
  EXPECT_LT(one.candidates[0].quality.rank, layout.columns());
  EXPECT_TRUE(std::isinf(one.candidates[0].quality.condition_number));
}

TEST(IdentificationExcitation, SearchKeepsTheBestConditionedSeedAndItsFilePlaysTheSame) {
  const RobotModel& robot = robot_model("puma560");
  const ColumnLayout layout = make_layout(robot, {});
  QuinticSearch s;
  s.duration_s = 30;
  s.candidates = 4;
  s.first_seed = 10;
  const auto r = search_quintic_excitation(robot, layout, s);
  ASSERT_EQ(r.candidates.size(), 4u);
  const double best = r.candidates[r.best].quality.condition_number;
  EXPECT_TRUE(std::isfinite(best));
  EXPECT_EQ(r.candidates[r.best].quality.rank, layout.columns());
  for (const auto& c : r.candidates) EXPECT_LE(best, c.quality.condition_number);
  EXPECT_EQ(r.options.seed, r.candidates[r.best].seed);

  const auto description = robot::load_yaml(std::string(TAUGUARD_SOURCE_DIR) + "/robots/puma560.yaml");
  const auto played = sim::load_trajectory_string(quintic_trajectory_file(robot, r), "excitation.yaml", description);
  const sim::RandomQuinticTrajectory judged(model_limits(robot), r.options);
  ASSERT_DOUBLE_EQ(played->duration(), judged.duration());
  for (double t = 0; t < judged.duration(); t += 0.37) {
    const auto a = played->at(t), b = judged.at(t);
    for (int j = 0; j < robot.dof; ++j) {
      EXPECT_NEAR(a.q[j], b.q[j], 1e-12) << t;
      EXPECT_NEAR(a.qdd[j], b.qdd[j], 1e-9) << t;
    }
  }
  EXPECT_NEAR(excitation_quality(robot, layout, *played, s.sample_dt).condition_number, best, 1e-6 * best);
}

// The Fourier search lowers the condition number from its random start, stays inside the
// limits it was given (every trial is scaled into them), and its file plays in host_sim as
// exactly the trajectory judged.
TEST(IdentificationExcitation, FourierSearchImprovesTheConditionWithinTheLimitsAndItsFilePlaysTheSame) {
  const RobotModel& robot = robot_model("puma560");
  const ColumnLayout layout = make_layout(robot, {});
  FourierSearch s;
  s.harmonics = 4;
  s.base_frequency_hz = 0.1;
  s.periods = 2;
  s.max_evaluations = 150;
  s.seed = 3;
  const FourierSearchResult r = search_fourier_excitation(robot, layout, s);
  EXPECT_EQ(r.best.rank, layout.columns());
  EXPECT_LT(r.best.condition_number, 0.8 * r.start.condition_number);
  EXPECT_EQ(r.evaluations, 150);

  const auto description = robot::load_yaml(std::string(TAUGUARD_SOURCE_DIR) + "/robots/puma560.yaml");
  const auto played = sim::load_trajectory_string(fourier_trajectory_file(robot, s, r), "excitation.yaml", description);
  ASSERT_DOUBLE_EQ(played->duration(), 20.0);
  auto limits = model_limits(robot);
  for (auto& l : limits) {  // the margin and the speed fraction the search was given
    l.position_min += s.margin_rad - 1e-9;
    l.position_max -= s.margin_rad - 1e-9;
    l.velocity *= s.speed_fraction * (1 + 1e-6);
    l.acceleration *= s.speed_fraction * (1 + 1e-6);
  }
  const sim::LimitReport report = sim::check_limits(*played, limits, 1e-3);
  EXPECT_TRUE(report.ok()) << (report.violations.empty() ? "" : report.violations.front());
  // Some joint is driven to its limit: the scaling uses the room it is given.
  double use = 0;
  for (std::size_t j = 0; j < limits.size(); ++j) use = std::max(use, report.joints[j].qd_peak / limits[j].velocity);
  EXPECT_GT(use, 0.5);
  const sim::FourierTrajectory judged([&] {
    sim::FourierOptions o = r.options;
    o.periods = 1;
    return o;
  }());
  for (double t = 0; t < 10; t += 0.37) {
    const auto a = played->at(t), b = judged.at(t);
    for (int j = 0; j < robot.dof; ++j) EXPECT_NEAR(a.q[j], b.q[j], 1e-12) << t;
  }
  EXPECT_NEAR(excitation_quality(robot, layout, judged, s.sample_dt).condition_number, r.best.condition_number,
              1e-9 * r.best.condition_number);
}

}  // namespace
}  // namespace tauguard::identification
