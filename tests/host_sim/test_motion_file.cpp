// Trajectory files: the shipped thesis trajectories (and their limit findings) and the
// errors of bad files, which must name the file, the line, the field and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tauguard/formats/trajectory/limit_check.hpp"
#include "tauguard/formats/trajectory/random_quintic.hpp"
#include "tauguard/formats/trajectory/sweep.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/trajectory/via_points.hpp"
#include "support/robots.hpp"

namespace tauguard::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(TrajectoryFile, Table5_8ThroughTheLwrsPointsWithinItsLimits) {
  const auto robot = test::shipped_robot("lwr4");
  const auto tr = load_trajectory(test::source_path("host_sim/trajectories/ch5_lwr_table5_8.yaml"), robot);
  const auto* via = dynamic_cast<const ViaPointTrajectory*>(tr.get());
  ASSERT_NE(via, nullptr);
  EXPECT_EQ(tr->dof(), 7);
  EXPECT_DOUBLE_EQ(tr->duration(), 160);
  // Row t = 56 s of Table 5.8: (0, 115, -168) deg, joints 4-7 at 0.
  const Reference r = tr->at(56);
  EXPECT_NEAR(r.q[0], 0, 1e-12);
  EXPECT_NEAR(r.q[1], 115 * kDeg, 1e-12);
  EXPECT_NEAR(r.q[2], -168 * kDeg, 1e-12);
  EXPECT_EQ(r.q.tail(4).norm(), 0);

  // The findings written in the file's comment.
  const LimitReport rep = check_limits(*tr, joint_limits(robot), 1e-3);
  EXPECT_TRUE(rep.ok()) << rep.violations.front();
  EXPECT_NEAR(rep.joints[0].q_max, 168 * kDeg, 1e-9);
  EXPECT_NEAR(rep.joints[1].q_max, 115 * kDeg, 1e-9);
  EXPECT_NEAR(rep.joints[2].q_max, 169 * kDeg, 1e-9);
  EXPECT_NEAR(rep.joints[0].qd_peak, 15.0 * 330 * kDeg / (8 * 11), 1e-6);
  EXPECT_NEAR(rep.joints[1].qd_peak, 15.0 * 170 * kDeg / (8 * 9), 1e-6);
  EXPECT_NEAR(rep.joints[2].qd_peak, 15.0 * 338 * kDeg / (8 * 13), 1e-6);
  EXPECT_NEAR(rep.joints[0].qdd_peak, 10.0 * 25 * kDeg / (std::sqrt(3.0) * 9), 1e-6);
}

TEST(TrajectoryFile, Table5_1ViolatesThePumasPositionAndAssumedRateLimits) {
  const auto robot = test::shipped_robot("puma560");
  const auto tr = load_trajectory(test::source_path("host_sim/trajectories/ch5_puma_table5_1.yaml"), robot);
  EXPECT_EQ(tr->dof(), 6);
  EXPECT_NEAR(tr->at(2.5).q[5], 135 * kDeg, 1e-12);
  const LimitReport rep = check_limits(*tr, joint_limits(robot), 1e-4);
  // Position: joints 2, 3, 4 outside; velocity: joints 4, 6; acceleration: joint 4.
  const bool position_ok[] = {true, false, false, false, true, true};
  const bool velocity_ok[] = {true, true, true, false, true, false};
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(rep.joints[static_cast<std::size_t>(j)].position_ok, position_ok[j]) << "joint " << j + 1;
    EXPECT_EQ(rep.joints[static_cast<std::size_t>(j)].velocity_ok, velocity_ok[j]) << "joint " << j + 1;
    EXPECT_EQ(rep.joints[static_cast<std::size_t>(j)].acceleration_ok, j != 3) << "joint " << j + 1;
  }
  EXPECT_NEAR(rep.joints[3].qd_peak, 15.0 * std::numbers::pi / (8 * 1.25), 1e-6);
  EXPECT_EQ(rep.violations.size(), 6u);
  EXPECT_NE(rep.violations.front().find("joint 2: position range [-90 deg, -45 deg] exceeds the limits [-45 deg"),
            std::string::npos)
      << rep.violations.front();
}

TEST(TrajectoryFile, FrictionSweepRunsTheThesisSpeedsUpTo1_84) {
  const auto robot = test::shipped_robot("lwr4");
  const auto tr = load_trajectory(test::source_path("host_sim/trajectories/friction_sweep_lwr_a1.yaml"), robot);
  const auto* sweep = dynamic_cast<const SweepTrajectory*>(tr.get());
  ASSERT_NE(sweep, nullptr);
  ASSERT_EQ(sweep->plateaus().size(), 24u);
  EXPECT_NEAR(sweep->plateaus().back().velocity, -1.84, 1e-12);
  EXPECT_TRUE(check_limits(*tr, joint_limits(robot), 1e-3).ok());
}

TEST(TrajectoryFile, RandomQuinticFromAFile) {
  const auto robot = test::shipped_robot("lwr4");
  const std::string text = R"(format: tauguard-trajectory-1
kind: random_quintic
random_quintic: {seed: 3, duration_s: 30, joints: [1, 2, 4], margin_deg: 10, speed_fraction: 0.4}
)";
  const auto tr = load_trajectory_string(text, "ch3.yaml", robot);
  RandomQuinticOptions o;
  o.seed = 3;
  o.duration = 30;
  o.moving_joints = {0, 1, 3};
  o.margin = 10 * kDeg;
  o.speed_fraction = 0.4;
  const RandomQuinticTrajectory direct(joint_limits(robot), o);
  for (double t = 0; t < 30; t += 0.7) EXPECT_EQ(tr->at(t).q, direct.at(t).q) << "t = " << t;
}

void expect_error(const std::string& text, const std::string& robot_name, std::initializer_list<const char*> parts) {
  const auto robot = test::shipped_robot(robot_name);
  try {
    load_trajectory_string(text, "bad.yaml", robot);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const TrajectoryFileError& e) {
    for (const char* p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

TEST(TrajectoryFile, ErrorsNameFileLineFieldAndValue) {
  const std::string head = "format: tauguard-trajectory-1\n";
  expect_error("format: tauguard-trajectory-9\nkind: via_points\n", "lwr4",
               {"bad.yaml:1: format: unknown format 'tauguard-trajectory-9'"});
  expect_error(head + "kind: spline\n", "lwr4", {"bad.yaml:2: kind: unknown kind 'spline' (valid: via_points"});
  expect_error(head + "robot: puma560\nkind: via_points\nvia_points: {t_s: [0], q_deg: [[0]]}\n", "lwr4",
               {"bad.yaml:2: robot: the file is for robot 'puma560', it was loaded for 'lwr4'"});
  expect_error(head + "kind: via_points\nvia_points:\n  t_s: [0, 3, 3]\n  q_deg: []\n", "lwr4",
               {"bad.yaml:4: via_points.t_s[2]: time 3 s is not after the previous time 3 s"});
  expect_error(head + "kind: via_points\nvia_points:\n  t_s: [0, 1]\n  q_deg: [[0, 1], [0, 1]]\n", "lwr4",
               {"via_points.q_deg: has 2 joint rows, the robot has 7 joints"});
  expect_error(head +
                   "kind: via_points\nvia_points:\n  t_s: [0, 1]\n  q_rad:\n    - [0, 1]\n    - [0, 1]\n"
                   "    - [0, x]\n    - [0, 1]\n    - [0, 1]\n    - [0, 1]\n",
               "puma560", {"bad.yaml:8: via_points.q_rad[2][1]: expected a finite number, got 'x'"});
  expect_error(head + "kind: via_points\nvia_points: {t_s: [0], q_deg: [[0]], q_rad: [[0]]}\n", "lwr4",
               {"via_points: give either 'q_deg' or 'q_rad', not both"});
  expect_error(head + "kind: random_quintic\nrandom_quintic:\n  seed: 1\n  duration_s: 10\n  joints: [1, 8]\n"
                      "  margin_deg: 5\n  speed_fraction: 0.5\n",
               "lwr4", {"bad.yaml:6: random_quintic.joints[1]: joint 8 does not exist (the robot's joints are 1..7)"});
  expect_error(head + "kind: random_quintic\nrandom_quintic:\n  seed: 1\n  duration_s: 10\n  joints: [1]\n"
                      "  margin_deg: 5\n  speed_fracton: 0.5\n",
               "lwr4", {"bad.yaml:8: random_quintic.speed_fracton: unknown field 'speed_fracton' (valid: seed"});
  expect_error(head + "kind: random_quintic\nrandom_quintic:\n  seed: 1\n  duration_s: 10\n  joints: [2]\n"
                      "  margin_deg: 130\n  speed_fraction: 0.5\n",
               "lwr4", {"bad.yaml:4: random_quintic: RandomQuinticTrajectory: margin = 2.26", "leaves no range of joint 1"});
  expect_error(head + "kind: sweep\nsweep:\n  joint: 1\n  from_deg: 0\n  to_deg: 10\n  speeds_rad_s: [0.5, 3]\n"
                      "  acceleration_rad_s2: 10\n",
               "lwr4", {"bad.yaml:4: sweep: SweepTrajectory: speeds[1] = 3 rad/s needs"});
  expect_error(head + "kind: sweep\nsweep:\n  joint: 1\n  from_deg: 0\n  to_deg: 10\n  speeds_rad_s: [0.5, -1]\n"
                      "  acceleration_rad_s2: 10\n",
               "lwr4", {"bad.yaml:7: sweep.speeds_rad_s[1]: speed -1 rad/s must be positive"});
  expect_error(head + "kind: sweep\nsweep:\n  joint: 1\n  to_deg: 10\n  speeds_rad_s: [0.5]\n  acceleration_rad_s2: 1\n",
               "lwr4", {"sweep: missing field 'from_deg' or 'from_rad'"});
  expect_error(head + "kind: via_points\nvia_points: [1, 2\n", "lwr4", {"bad.yaml:", "not valid YAML"});
  try {
    load_trajectory("/nonexistent/trajectory.yaml", test::shipped_robot("lwr4"));
    ADD_FAILURE() << "no error for a missing file";
  } catch (const TrajectoryFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/trajectory.yaml: cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tauguard::sim
