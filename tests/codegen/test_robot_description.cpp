// Robot descriptions: the shipped files load, and every kind of bad input gets an error
// that names the file, the field and the link, never a crash or a silently wrong model.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "tauguard/formats/robot/load.hpp"
#include "support/robots.hpp"

using namespace tauguard::robot;

namespace {

// A valid two-joint arm; tests break one thing at a time.
const std::string kArm = R"(format: tauguard-robot-1
name: arm2
gravity: [0, 0, -9.81]
convention: modified_dh
joints:
  - name: shoulder
    dh: {alpha_deg: 0, a: 0, d: 0}
    limits: {position_deg: [-170, 170], velocity_rad_s: 2, acceleration_rad_s2: 10, torque: 50}
    friction: {coulomb_pos: 0.5, coulomb_neg: -0.5, viscous: 0.1}
    link:
      name: upper
      mass: 2.0
      com: [0, 0.1, 0]
      inertia_com: {xx: 0.02, yy: 0.01, zz: 0.02, xy: 0, xz: 0, yz: 0}
  - name: elbow
    dh: {alpha_deg: 90, a: 0.3, d: 0}
    limits: {position_deg: [-120, 120], velocity_rad_s: 2, acceleration_rad_s2: 10, torque: 30}
    link:
      name: forearm
      mass: 1.5
      com: [0.15, 0, 0]
      inertia_com: {xx: 0.005, yy: 0.01, zz: 0.01, xy: 0, xz: 0, yz: 0}
)";

std::string with(const std::string& from, const std::string& to, std::string s = kArm) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos == std::string::npos) return s;
  return s.replace(pos, from.size(), to);
}

// The error message of loading `text` (fails the test if it loads).
std::string error_of(const std::string& text) {
  try {
    load_yaml_string(text, "arm2.yaml");
  } catch (const DescriptionError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loaded without error";
  return {};
}

void expect_all(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

}  // namespace

TEST(RobotDescription, ValidArmLoadsWithExactRightAngles) {
  const RobotDescription r = load_yaml_string(kArm, "arm2.yaml");
  ASSERT_EQ(r.dof(), 2);
  EXPECT_EQ(r.joints[1].pre.R(1, 1), 0.0);  // cos 90 deg, exactly
  EXPECT_EQ(r.joints[1].pre.R(2, 1), 1.0);  // sin 90 deg, exactly
  EXPECT_EQ(r.joints[1].pre.p.x(), 0.3);
  EXPECT_NEAR(r.joints[0].limits.position_max, 170 * std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(r.joints[0].friction.coulomb_neg, -0.5);
  ASSERT_EQ(r.lengths.size(), 1u);
  EXPECT_EQ(r.lengths[0].name, "a1");
}

TEST(RobotDescription, ShippedRobotsLoad) {
  for (const char* name : {"lwr4", "lwr4_zero_pattern", "puma560", "puma560_shaft", "panda"}) {
    const RobotDescription r = tauguard::test::shipped_robot(name);
    EXPECT_EQ(r.name, name);
    EXPECT_EQ(r.dof(), std::string(name).starts_with("puma560") ? 6 : 7);
  }
}

TEST(RobotDescription, MissingFieldNamesFileLineJointAndField) {
  const std::string m = error_of(with("      mass: 1.5\n", ""));
  expect_all(m, {"arm2.yaml:", "joints[1] 'elbow'.link", "missing field 'mass'"});
}

TEST(RobotDescription, WrongLengthIsReported) {
  expect_all(error_of(with("com: [0.15, 0, 0]", "com: [0.15, 0]")),
             {"arm2.yaml:", "joints[1] 'elbow'.link.com", "expected 3 numbers, got 2"});
  expect_all(error_of(with("position_deg: [-120, 120]", "position_deg: [-120]")),
             {"joints[1] 'elbow'.limits.position_deg", "expected 2 numbers, got 1"});
}

TEST(RobotDescription, NegativeMassIsRejected) {
  expect_all(error_of(with("mass: 1.5", "mass: -1.5")), {"arm2.yaml", "link 'forearm'", ".mass", "negative", "-1.5"});
}

TEST(RobotDescription, ZeroMassNeedsALumpedDeclaration) {
  expect_all(error_of(with("mass: 1.5", "mass: 0")), {"link 'forearm'", "zero mass", "lumped"});
}

TEST(RobotDescription, InertiaNotPositiveDefiniteIsRejected) {
  expect_all(error_of(with("{xx: 0.005, yy: 0.01, zz: 0.01, xy: 0, xz: 0, yz: 0}",
                           "{xx: 0.005, yy: 0.01, zz: 0.01, xy: 0.02, xz: 0, yz: 0}")),
             {"link 'forearm'", "inertia_com", "not positive-definite", "principal moments"});
}

TEST(RobotDescription, TriangleInequalityIsEnforced) {
  expect_all(error_of(with("{xx: 0.005, yy: 0.01, zz: 0.01, xy: 0, xz: 0, yz: 0}",
                           "{xx: 0.001, yy: 0.002, zz: 0.01, xy: 0, xz: 0, yz: 0}")),
             {"link 'forearm'", "triangle inequality", "0.001 + 0.002 < 0.01"});
}

TEST(RobotDescription, LumpedLinkSkipsTheTriangleTestButNotSemiDefiniteness) {
  const std::string lumped = with("      mass: 1.5\n", "      mass: 1.5\n      lumped: \"published that way\"\n");
  const std::string triangle = with("xx: 0.005, yy: 0.01, zz: 0.01", "xx: 0.001, yy: 0.002, zz: 0.01", lumped);
  EXPECT_NO_THROW(load_yaml_string(triangle, "arm2.yaml"));
  const std::string indefinite = with("xx: 0.005", "xx: -0.01", lumped);
  expect_all(error_of(indefinite), {"link 'forearm'", "not positive semi-definite"});
}

TEST(RobotDescription, UnknownJointTypeIsRejected) {
  expect_all(error_of(with("  - name: elbow\n", "  - name: elbow\n    type: prismatic\n")),
             {"arm2.yaml", "joints[1] 'elbow'.type", "unknown joint type 'prismatic'", "revolute"});
}

TEST(RobotDescription, MisspeltFieldIsRejected) {
  expect_all(error_of(with("viscous: 0.1", "viscus: 0.1")), {"joints[0] 'shoulder'.friction", "unknown field 'viscus'"});
}

TEST(RobotDescription, BadValuesNameTheirField) {
  expect_all(error_of(with("mass: 1.5", "mass: heavy")), {"link.mass", "expected a finite number, got 'heavy'"});
  expect_all(error_of(with("position_deg: [-120, 120]", "position_deg: [120, -120]")),
             {"joint 'elbow'", "limits.position", "is not below"});
  expect_all(error_of(with("coulomb_neg: -0.5", "coulomb_neg: 0.5")), {"joint 'shoulder'", "coulomb_neg", "<= 0"});
  expect_all(error_of(with("velocity_rad_s: 2, acceleration_rad_s2: 10, torque: 30",
                           "velocity_rad_s: 2, velocity_deg_s: 100, acceleration_rad_s2: 10, torque: 30")),
             {"joints[1] 'elbow'.limits", "either 'velocity_deg_s' or 'velocity_rad_s'"});
  expect_all(error_of(with("convention: modified_dh", "convention: craig")), {"convention", "unknown convention 'craig'"});
  expect_all(error_of(with("format: tauguard-robot-1", "format: tauguard-robot-9")), {"unsupported format"});
  expect_all(error_of(kArm + "known_zero:\n  - {links: [3], parameters: [XY]}\n"), {"known_zero", "link number must be 1 to 2"});
  expect_all(error_of(kArm + "known_zero:\n  - {links: [2], parameters: [QQ]}\n"), {"unknown parameter 'QQ'"});
}

TEST(RobotDescription, SyntaxErrorsAndMissingFilesAreReported) {
  expect_all(error_of("joints: [\n"), {"arm2.yaml:", "not valid YAML"});
  try {
    load_yaml("/nonexistent/robot.yaml");
    ADD_FAILURE() << "loaded a missing file";
  } catch (const DescriptionError& e) {
    expect_all(e.what(), {"/nonexistent/robot.yaml", "cannot open"});
  }
}

TEST(RobotDescription, SigmoidFrictionIsRead) {
  const RobotDescription r = load_yaml_string(
      with("viscous: 0.1}", "viscous: 0.1, sigmoid: {phi1: 0.6, phi2: 9, phi3: -0.03, source: test}}"), "arm2.yaml");
  ASSERT_TRUE(r.joints[0].friction.sigmoid.has_value());
  EXPECT_EQ(r.joints[0].friction.sigmoid->phi1, 0.6);
  EXPECT_EQ(r.joints[0].friction.sigmoid->phi2, 9.0);
  EXPECT_EQ(r.joints[0].friction.sigmoid->phi3, -0.03);
  EXPECT_FALSE(r.joints[1].friction.sigmoid.has_value());
}

// Each bad phi is named with the file and its line, the joint, the field and the value.
TEST(RobotDescription, BadSigmoidParametersNameTheirField) {
  const auto sigmoid = [](const std::string& fields) {
    return with("viscous: 0.1}", "viscous: 0.1, sigmoid: {" + fields + "}}");
  };
  expect_all(error_of(sigmoid("phi1: -0.2, phi2: 9, phi3: 0")),
             {"arm2.yaml:9:", "joints[0] 'shoulder'.friction.sigmoid.phi1", "must be finite and >= 0", "got -0.2"});
  expect_all(error_of(sigmoid("phi1: 0.6, phi2: 0, phi3: 0")),
             {"arm2.yaml:9:", "joints[0] 'shoulder'.friction.sigmoid.phi2", "positive", "got 0"});
  expect_all(error_of(sigmoid("phi1: 0.6, phi2: -4, phi3: 0")), {"friction.sigmoid.phi2", "got -4"});
  expect_all(error_of(sigmoid("phi1: 0.6, phi2: 9, phi3: .nan")),
             {"arm2.yaml:9:", "sigmoid.phi3", "expected a finite number", ".nan"});
  expect_all(error_of(sigmoid("phi1: 0.6, phi2: 9")), {"arm2.yaml:9:", "friction.sigmoid", "missing field 'phi3'"});
  expect_all(error_of(sigmoid("phi1: 0.6, phi2: 9, phi3: 0, phi4: 1")), {"friction.sigmoid", "unknown field 'phi4'"});
  expect_all(error_of(with("viscous: 0.1}", "viscous: 0.1, sigmoid: {phi1: 0.6, phi2: 9, phi3: 0}, lugre: {sigma0: 1e4, "
                                            "sigma1: 1, sigma2: 0, coulomb: 0.5, stiction: 0.6, stribeck_velocity: 0.1}}")),
             {"arm2.yaml", "joint 'shoulder'", "friction.sigmoid", "'lugre' or 'sigmoid', not both"});
}

// Values that no YAML number can carry (an infinite phi from a program's own description)
// are refused by validate() too.
TEST(RobotDescription, InfiniteSigmoidParametersAreRefused) {
  RobotDescription r = load_yaml_string(kArm, "arm2.yaml");
  r.joints[1].friction.sigmoid = Sigmoid{0.5, std::numeric_limits<double>::infinity(), 0};
  try {
    validate(r);
    ADD_FAILURE() << "an infinite phi2 passed";
  } catch (const DescriptionError& e) {
    expect_all(e.what(), {"arm2.yaml", "joint 'elbow'", "friction.sigmoid.phi2", "inf"});
  }
  r.joints[1].friction.sigmoid = Sigmoid{std::numeric_limits<double>::infinity(), 5, 0};
  EXPECT_THROW(validate(r), DescriptionError);
}

// robots/panda.yaml: every joint has Gaz et al.'s sigmoid (their Table I), and its derived
// Coulomb levels are that sigmoid's limits phi1 (1 - s0) and -phi1 s0 (rounded to 1e-6 N m).
TEST(RobotDescription, PandaCarriesGazSigmoidAndItsLimitsAsCoulombLevels) {
  const RobotDescription r = tauguard::test::shipped_robot("panda");
  ASSERT_EQ(r.dof(), 7);
  EXPECT_EQ(r.convention, "modified_dh");
  for (int j = 0; j < 7; ++j) {
    const Friction& f = r.joints[static_cast<std::size_t>(j)].friction;
    ASSERT_TRUE(f.sigmoid.has_value()) << j;
    const Sigmoid& s = *f.sigmoid;
    const double s0 = 1 / (1 + std::exp(-s.phi2 * s.phi3));
    EXPECT_NEAR(f.coulomb_pos, s.phi1 * (1 - s0), 5.1e-7) << j;
    EXPECT_NEAR(f.coulomb_neg, -s.phi1 * s0, 5.1e-7) << j;
    EXPECT_EQ(f.viscous, 0.0) << j;
  }
  // Gaz et al.'s phi as their own code has them (the fp matrix of
  // matlab/dyn_model_panda/get_FrictionTorque.m in marcocognetti/FrankaEmikaPandaDynModel: rows
  // phi1, -, phi3, phi2), a second transcription beside the reference file's.
  const double phi[3][7] = {{0.54615, 0.87224, 0.64068, 1.2794, 0.83904, 0.30301, 0.56489},
                            {5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336},
                            {0.039533, 0.025882, -0.04607, 0.036194, 0.026226, -0.021047, 0.0035526}};
  for (int j = 0; j < 7; ++j) {
    const Sigmoid& s = *r.joints[static_cast<std::size_t>(j)].friction.sigmoid;
    EXPECT_EQ(s.phi1, phi[0][j]) << j;
    EXPECT_EQ(s.phi2, phi[1][j]) << j;
    EXPECT_EQ(s.phi3, phi[2][j]) << j;
  }
  // Spot checks of the limits: joint 6's asymmetric range, the two torque classes.
  EXPECT_EQ(r.joints[5].limits.position_min, -0.0175);
  EXPECT_EQ(r.joints[5].limits.position_max, 3.7525);
  EXPECT_EQ(r.joints[5].limits.acceleration, 20.0);
  EXPECT_EQ(r.joints[0].limits.torque, 87.0);
  EXPECT_EQ(r.joints[6].limits.torque, 12.0);
}

// The Panda's inertial parameters as the authors' own code lists them ("the values reported in
// tables VIII and IX of the Supplementary material": matlab/ConvertDynPars2VREP/DynPars2VREP.m of
// marcocognetti/FrankaEmikaPandaDynModel; per link xx xy xz yy yz zz about the COM, mass, COM),
// a second transcription beside the reference file's.
TEST(RobotDescription, PandaInertiaIsGazTablesEightAndNine) {
  const RobotDescription r = tauguard::test::shipped_robot("panda");
  const double inertia[7][6] = {{7.0337e-01, -1.3900e-04, 6.7720e-03, 7.0661e-01, 1.9169e-02, 9.1170e-03},
                                {7.9620e-03, -3.9250e-03, 1.0254e-02, 2.8110e-02, 7.0400e-04, 2.5995e-02},
                                {3.7242e-02, -4.7610e-03, -1.1396e-02, 3.6155e-02, -1.2805e-02, 1.0830e-02},
                                {2.5853e-02, 7.7960e-03, -1.3320e-03, 1.9552e-02, 8.6410e-03, 2.8323e-02},
                                {3.5549e-02, -2.1170e-03, -4.0370e-03, 2.9474e-02, 2.2900e-04, 8.6270e-03},
                                {1.9640e-03, 1.0900e-04, -1.1580e-03, 4.3540e-03, 3.4100e-04, 5.4330e-03},
                                {1.2516e-02, -4.2800e-04, -1.1960e-03, 1.0027e-02, -7.4100e-04, 4.8150e-03}};
  const double mass[7] = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 7.35522e-01};
  const double com[7][3] = {{3.875e-03, 2.081e-03, 0},           {-3.141e-03, -2.872e-02, 3.495e-03},
                            {2.7518e-02, 3.9252e-02, -6.6502e-02}, {-5.317e-02, 1.04419e-01, 2.7454e-02},
                            {-1.1953e-02, 4.1065e-02, -3.8437e-02}, {6.0149e-02, -1.4117e-02, -1.0517e-02},
                            {1.0517e-02, -4.252e-03, 6.1597e-02}};
  ASSERT_EQ(r.dof(), 7);
  for (int i = 0; i < 7; ++i) {
    const Link& l = r.links[static_cast<std::size_t>(i)];
    EXPECT_EQ(l.mass, mass[i]) << "link " << i + 1;
    for (int a = 0; a < 3; ++a) EXPECT_EQ(l.com(a), com[i][a]) << "link " << i + 1;
    const Eigen::Matrix3d& I = l.inertia_com;
    const double read[6] = {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)};
    for (int k = 0; k < 6; ++k) EXPECT_EQ(read[k], inertia[i][k]) << "link " << i + 1 << " entry " << k;
    EXPECT_EQ(l.rotor_inertia, 0.0);
  }
  EXPECT_EQ(r.gravity, Eigen::Vector3d(0, 0, -9.80665));
}
