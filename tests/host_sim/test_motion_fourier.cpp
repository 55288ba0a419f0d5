// The finite Fourier series trajectory (host_sim/motion/fourier.hpp): its velocity and
// acceleration are the derivatives of its position, it starts and ends at rest at q0 after
// whole periods, the rest conditions are imposed exactly, bad coefficients are refused, and
// the file kind `fourier` loads to the same trajectory or names what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tauguard/formats/trajectory/fourier.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/formats/robot/load.hpp"

namespace tauguard::sim {
namespace {

FourierOptions two_joints() {
  FourierOptions o;
  o.base_frequency_hz = 0.2;
  o.periods = 2;
  o.q0 = Vec(2);
  o.q0 << 0.3, -0.5;
  o.a = {{0, 0.4, -0.2, 0.1}, {0, -0.3, 0.25, 0.05}};
  o.b = {{0, 0.2, 0.1, -0.3}, {0, 0.1, -0.2, 0.15}};
  impose_rest_at_start(o.a, o.b);
  return o;
}

TEST(MotionFourier, RestConditionsAreImposedExactly) {
  const FourierOptions o = two_joints();
  for (std::size_t j = 0; j < 2; ++j) {
    double sa = 0, sb = 0;
    for (std::size_t l = 0; l < 4; ++l) {
      sa += o.a[j][l];
      sb += static_cast<double>(l + 1) * o.b[j][l];
    }
    EXPECT_NEAR(sa, 0, 1e-15);
    EXPECT_NEAR(sb, 0, 1e-15);
  }
  EXPECT_DOUBLE_EQ(o.a[0][0], -(0.4 - 0.2 + 0.1));
  EXPECT_DOUBLE_EQ(o.b[0][0], -(2 * 0.2 + 3 * 0.1 - 4 * 0.3));
}

TEST(MotionFourier, VelocityAndAccelerationAreTheDerivatives) {
  const FourierTrajectory t(two_joints());
  EXPECT_DOUBLE_EQ(t.duration(), 10.0);
  const double h = 1e-5;
  for (double s = 0.05; s < t.duration(); s += 0.713) {
    const Reference m = t.at(s - h), c = t.at(s), p = t.at(s + h);
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR((p.q[j] - m.q[j]) / (2 * h), c.qd[j], 1e-7) << s;
      EXPECT_NEAR((p.qd[j] - m.qd[j]) / (2 * h), c.qdd[j], 1e-6) << s;
    }
  }
}

TEST(MotionFourier, StartsAndEndsAtRestAtQ0AndRepeatsEveryPeriod) {
  const FourierTrajectory t(two_joints());
  for (double s : {1e-9, 5.0 - 1e-9, 5.0 + 1e-9, 10.0 - 1e-9}) {  // near 0, the period, the end
    const Reference r = t.at(s);
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(r.q[j], t.options().q0[j], 1e-8) << s;
      EXPECT_NEAR(r.qd[j], 0, 1e-8) << s;
      EXPECT_NEAR(r.qdd[j], 0, 1e-7) << s;
    }
  }
  const Reference a = t.at(1.3), b = t.at(6.3);  // one period later
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(a.q[j], b.q[j], 1e-12);
    EXPECT_NEAR(a.qd[j], b.qd[j], 1e-12);
  }
  const Reference after = t.at(20.0);
  EXPECT_EQ(after.q[1], t.options().q0[1]);
  EXPECT_EQ(after.qd[1], 0.0);
  // ... and moves in between.
  double peak = 0;
  for (double s = 0; s < 5; s += 0.01) peak = std::max(peak, std::fabs(t.at(s).qd[0]));
  EXPECT_GT(peak, 0.3);
}

TEST(MotionFourier, CoefficientsThatDoNotStartAtRestAreRefused) {
  FourierOptions o = two_joints();
  o.a[1][2] += 0.01;  // qd(0) = 0.01
  EXPECT_THROW(FourierTrajectory{o}, std::invalid_argument);
  o = two_joints();
  o.b[0][3] += 0.01;  // qdd(0) != 0
  EXPECT_THROW(FourierTrajectory{o}, std::invalid_argument);
  o = two_joints();
  o.periods = 0;
  EXPECT_THROW(FourierTrajectory{o}, std::invalid_argument);
  o = two_joints();
  o.b[1].pop_back();
  EXPECT_THROW(FourierTrajectory{o}, std::invalid_argument);
}

const robot::RobotDescription& puma() {
  static const auto r = robot::load_yaml(std::string(TAUGUARD_SOURCE_DIR) + "/robots/puma560.yaml");
  return r;
}

std::string file(const std::string& a_row1, const std::string& extra = "") {
  return "format: tauguard-trajectory-1\nkind: fourier\nfourier:\n  base_frequency_hz: 0.25\n  periods: 3\n"
         "  q0_deg: [0, 90, -90, 30, 0, 0]\n  a:\n    - " + a_row1 +
         "\n    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n"
         "  b:\n    - [0, 0]\n    - [-0.2, 0.1]\n    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n    - [0, 0]\n" + extra;
}

TEST(MotionFourier, FileLoadsToTheSameTrajectory) {
  const auto t = load_trajectory_string(file("[-0.5, 0.5]"), "f.yaml", puma());
  EXPECT_DOUBLE_EQ(t->duration(), 12.0);
  FourierOptions o;
  o.base_frequency_hz = 0.25;
  o.periods = 3;
  o.q0 = Vec::Zero(6);
  o.q0[1] = 90 * M_PI / 180;
  o.q0[2] = -90 * M_PI / 180;
  o.q0[3] = 30 * M_PI / 180;
  o.a.assign(6, {0, 0});
  o.b.assign(6, {0, 0});
  o.a[0] = {-0.5, 0.5};
  o.b[1] = {-0.2, 0.1};
  const FourierTrajectory direct(o);
  for (double s = 0; s < 12; s += 0.9) {
    const Reference x = t->at(s), y = direct.at(s);
    for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(x.q[j], y.q[j]) << s;
  }
}

TEST(MotionFourier, FileErrorsNameTheField) {
  const auto message = [](const std::string& text) {
    try {
      load_trajectory_string(text, "f.yaml", puma());
    } catch (const TrajectoryFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(file("[0.5, 0.5]")).find("velocity at t = 0"), std::string::npos) << message(file("[0.5, 0.5]"));
  EXPECT_NE(message(file("[-0.5, 0.5, 0]")).find("fourier.a[1]: joint 2 has 2 harmonics, joint 1 has 3"),
            std::string::npos)
      << message(file("[-0.5, 0.5, 0]"));
  EXPECT_NE(message(file("[-0.5, 0.5]", "  sweep: {}\n")).find("unknown field 'sweep'"), std::string::npos);
}

}  // namespace
}  // namespace tauguard::sim
