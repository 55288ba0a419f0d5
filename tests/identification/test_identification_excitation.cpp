// Excitation trajectories: the conditioning measure tells unexcited parameters from
// excited ones, the search returns the best of its candidates, and the file it writes
// plays in host_sim as exactly the trajectory that was judged.
#include <gtest/gtest.h>

#include <cmath>

#include "excitation/quintic_excitation.hpp"
#include "motion/trajectory_file.hpp"
#include "robot/load.hpp"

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

}  // namespace
}  // namespace tauguard::identification
