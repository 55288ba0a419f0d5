// tauguard-em as a user runs it (in-process through run_em_command): --help, the printed
// value against the library's, and bad input exiting 2 with a message that names the
// option or file and the value. The binary itself is run by metric.cmake's ctests.
#include <gtest/gtest.h>

#include <sstream>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/apps/tauguard-em/em_command.hpp"
#include "tauguard/apps/tauguard-em/em_options.hpp"
#include "tauguard/calibration/metric/estimation_metric.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/robot/model_band.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

struct EmRun {
  int status;
  std::string out, err;
};

EmRun em(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int status = calibration::run_em_command(args, out, err);
  return {status, out.str(), err.str()};
}

const std::string kRobot = test::source_path("robots/lwr4.yaml");
const std::string kTrajectory = test::source_path("host_sim/trajectories/ch3_lwr_trajectory1.yaml");

void expect_bad_input(const EmRun& r, std::initializer_list<std::string> parts) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << "'" << p << "' not in: " << r.err;
}

// The number after "<label> = " in the output.
double value_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label + " = ");
  if (at == std::string::npos) throw std::runtime_error("no '" + label + "' in:\n" + text);
  return std::stod(text.substr(at + label.size() + 3));
}

}  // namespace

TEST(EmCommand, HelpExitsZeroAndDescribesEveryOption) {
  const EmRun r = em({"--help"});
  EXPECT_EQ(r.status, 0);
  for (const char* option : {"--robot", "--trajectory", "--model-band", "--joint-weights", "--joints", "--held-joints",
                             "--time-weight", "--step", "--per-joint", "trapezoid", "eq. 3.28"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
}

TEST(EmCommand, PrintsTheLibrarysValueAndItsSplit) {
  const EmRun r = em({"--robot", kRobot, "--trajectory", kTrajectory, "--joints", "1,2,4", "--step", "0.005",
                    "--per-joint"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto robot = test::shipped_robot("lwr4");
  const auto model = dynamics::derive(robot);
  const auto band = robot::load_model_band(test::source_path("robots/lwr4_model_band.yaml"), robot,
                                           model.base.independent.size());
  calibration::MetricIntegrand f(model, calibration::bounds_from_band(band, model));
  calibration::MetricOptions opt;
  opt.step = 0.005;
  opt.joint_weights = (Eigen::VectorXd(7) << 1, 1, 0, 1, 0, 0, 0).finished();
  const auto m = calibration::estimation_metric(f, *sim::load_trajectory(kTrajectory, robot), opt);
  EXPECT_NEAR(value_after(r.out, "EM"), m.em, 1e-5 * m.em);
  EXPECT_NEAR(value_after(r.out, "B_Q term    "), m.q_term, 1e-5 * m.q_term);
  EXPECT_NEAR(value_after(r.out, "B_Theta term"), m.theta_term, 1e-5 * m.theta_term);
  EXPECT_NE(r.out.find("joint weights: 1 1 0 1 0 0 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("composite trapezoid, 1400 steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("per joint"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(EmCommand, TimeWeightsAndHeldJointsChangeTheValue) {
  const std::vector<std::string> base = {"--robot", kRobot, "--trajectory", kTrajectory, "--step", "0.01"};
  auto value = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    const EmRun r = em(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return value_after(r.out, "EM");
  };
  const double all = value({});
  EXPECT_NEAR(value({"--time-weight", "0:7:0.5"}), all / 2, 1e-5 * all);
  EXPECT_NEAR(value({"--time-weight", "0:3.5:0", "--time-weight", "3.5:7:0"}), 0.0, 1e-12);
  EXPECT_LT(value({"--held-joints", "3,5,6,7"}), all);
  const EmRun outside = em({"--robot", kRobot, "--trajectory", kTrajectory, "--step", "0.01", "--time-weight", "8:9:0"});
  EXPECT_EQ(outside.status, 0);
  EXPECT_NE(outside.err.find("warning: --time-weight 8:9:0 lies outside"), std::string::npos) << outside.err;
}

TEST(EmCommand, AMissingTrajectoryFileExitsTwoNamingIt) {
  expect_bad_input(em({"--robot", kRobot, "--trajectory", "no/such/trajectory.yaml"}),
                   {"no/such/trajectory.yaml", "cannot open"});
}

TEST(EmCommand, AWeightCountThatDoesNotMatchTheRobotExitsTwo) {
  expect_bad_input(em({"--robot", kRobot, "--trajectory", kTrajectory, "--joint-weights", "1,1,2"}),
                   {"--joint-weights", "3 weights", "7 joints", kRobot});
}

TEST(EmCommand, BadOptionValuesExitTwoNamingOptionAndValue) {
  const std::vector<std::string> base = {"--robot", kRobot, "--trajectory", kTrajectory};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return em(args);
  };
  expect_bad_input(with({"--step", "0"}), {"--step", "'0'"});
  expect_bad_input(with({"--step", "1ms"}), {"--step", "'1ms'"});
  expect_bad_input(with({"--joint-weights", "1,1,-1,1,1,1,1"}), {"--joint-weights", "'-1'"});
  expect_bad_input(with({"--joint-weights", "1,,1"}), {"--joint-weights", "''"});
  expect_bad_input(with({"--joints", "1,9"}), {"--joints", "joint 9", "1..7"});
  expect_bad_input(with({"--joints", "1,1"}), {"--joints", "named twice"});
  expect_bad_input(with({"--held-joints", "0"}), {"--held-joints", "'0'"});
  expect_bad_input(with({"--time-weight", "1:2"}), {"--time-weight", "'1:2'", "T0:T1:W"});
  expect_bad_input(with({"--time-weight", "2:1:1"}), {"--time-weight", "'2:1:1'"});
  expect_bad_input(with({"--time-weight", "0:2:1", "--time-weight", "1:3:0"}), {"--time-weight", "1:3:0", "overlaps"});
  expect_bad_input(with({"--model-band", "no/such/band.yaml"}), {"no/such/band.yaml"});
  expect_bad_input(with({"--frobnicate"}), {"unknown option '--frobnicate'"});
  expect_bad_input(with({"--step"}), {"--step needs a value"});
  expect_bad_input(em({"--trajectory", kTrajectory}), {"--robot is required"});
  expect_bad_input(em({"--robot", kRobot}), {"--trajectory is required"});
  expect_bad_input(em({"--robot", "no/such/robot.yaml", "--trajectory", kTrajectory}), {"no/such/robot.yaml"});
  // A trajectory for another robot: the trajectory loader names the mismatch.
  expect_bad_input(em({"--robot", test::source_path("robots/puma560.yaml"), "--trajectory", kTrajectory}),
                   {"ch3_lwr_trajectory1.yaml"});
}

TEST(EmCommand, OptionParsingKeepsTheValues) {
  const auto o = calibration::parse_em_options({"--robot", "r.yaml", "--trajectory", "t.yaml", "--joint-weights",
                                                "1,0.5", "--joints", "2", "--time-weight", "0.5:1.5:2", "--step",
                                                "2e-3", "--per-joint"});
  EXPECT_EQ(o.robot_path, "r.yaml");
  EXPECT_EQ(o.joint_weights, (std::vector<double>{1, 0.5}));
  ASSERT_TRUE(o.joints.has_value());
  EXPECT_EQ(*o.joints, std::vector<int>{2});
  ASSERT_EQ(o.time_weight.intervals().size(), 1u);
  EXPECT_EQ(o.time_weight.at(1.0), 2.0);
  EXPECT_EQ(o.time_weight.at(1.5), 1.0);  // [T0, T1)
  EXPECT_EQ(o.step, 2e-3);
  EXPECT_TRUE(o.per_joint);
}
