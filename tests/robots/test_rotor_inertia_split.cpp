// One robot, one description, both observers right (issue 22, thesis eq. 4.4 and 4.9): the
// motor-torque observer r needs the link inertia plus the reflected rotor inertia, the
// torque-sensor observer r_s the link inertia alone, because the sensor measures behind the
// rotor. The two test arms (tests/robots/arm2/) differ in their rotor inertias only: 0.05 and
// 0.02 kg m^2 (test_arm2) against 2.6 and 1.3 kg m^2 (test_arm2_rotor), each detector built
// from its own description. The big-rotor arm runs a brisk collision-free scene; what its
// detector received every cycle is then replayed through both detectors. r_s and the
// eq. 3.16 estimate from the sensors must not depend on the rotors the model holds, while r
// must: the plain arm's detector, missing 2.55 kg m^2 of rotor, is off on r by the rotor
// torque.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "detector/detector.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/host_sim/scene/run_scene.hpp"
#include "tauguard/host_sim/scene/scene_spec.hpp"
#include "test_arm2/test_arm2_detector.hpp"
#include "test_arm2_rotor/test_arm2_rotor_detector.hpp"

namespace tauguard::sim {
namespace {

namespace det = detector;
const std::string kArm2 = TAUGUARD_EXTRA_ROBOTS_DIR "/test_arm2";

template <class Arith>
class InputRecorder : public DetectorTap<Arith, 2> {
 public:
  void configured(const det::Config<Arith, 2>&) override {}
  void cycle(const det::Input<Arith, 2>& in, const det::Output<Arith, 2>&) override { inputs.push_back(in); }
  std::vector<det::Input<Arith, 2>> inputs;
};

template <class Arith>
double value(typename Arith::Signal s) {
  if constexpr (Arith::kIsFixed) {
    return static_cast<double>(s.raw) / static_cast<double>(1 << Arith::kSignalFrac);
  } else {
    return s;
  }
}

// The big-rotor arm's scene, the plant exactly its description, recorded.
template <class Arith>
std::vector<det::Input<Arith, 2>> record_big_rotor_run() {
  SceneSpec s = load_scene(kArm2 + "/test_arm2_free.yaml");
  s.robot_file = kArm2 + "/test_arm2_rotor.yaml";
  s.robot = "test_arm2_rotor";
  s.inertial_error = 0;
  s.friction_error = 0;
  // A brisker motion than the scene's (whose file names test_arm2; both arms share
  // kinematics and limits), so that the rotors need torques well above the tolerances.
  const auto motion = load_trajectory_string(R"(format: tauguard-trajectory-1
robot: test_arm2
description: random quintics, both joints, near the velocity limit
kind: random_quintic
random_quintic: {seed: 11, duration_s: 6, joints: [1, 2], margin_deg: 40, speed_fraction: 0.9, min_segment_s: 0.6}
)",
                                             "rotor test motion", robot::load(kArm2 + "/test_arm2.yaml"));
  RunOptions o;
  o.progress = false;
  o.record_trace = false;
  o.duration_s = 6.0;
  o.fixed_point = Arith::kIsFixed;
  o.trajectory = motion.get();
  InputRecorder<Arith> tap;
  o.detector_tap = &tap;
  const RunResult r = run_scene(s, o);
  EXPECT_EQ(r.faults_seen, 0u);
  return std::move(tap.inputs);
}

struct Residuals {
  std::vector<double> r, r_s, tau_c;  // the shoulder's
};

// The robot's own defaults with the model-based family on, so that tau_c (from the sensors,
// the test arm's model_based_torque) is computed too.
template <class Arith, class Model, int N>
Residuals replay(const det::Parameters<N>& defaults, const std::vector<det::Input<Arith, N>>& inputs) {
  auto p = std::make_unique<det::Parameters<N>>(defaults);
  for (int j = 0; j < N; ++j) p->enabled[static_cast<int>(det::Family::kModelBased)][j] = true;
  EXPECT_TRUE(p->model_based_uses_sensor && p->has_torque_sensors);
  const auto config = std::make_unique<det::Config<Arith, N>>(det::quantize<Arith>(*p));
  auto detector = std::make_unique<det::Detector<Arith, Model>>(*config);
  Residuals out;
  for (const auto& in : inputs) {
    const auto& o = detector->step(in);
    out.r.push_back(value<Arith>(o.r[0]));
    out.r_s.push_back(value<Arith>(o.r_s[0]));
    out.tau_c.push_back(value<Arith>(o.tau_c[0]));
  }
  return out;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k]));
  return d;
}

template <class Arith>
void expect_r_s_unchanged_by_the_rotors(double tolerance) {
  const auto inputs = record_big_rotor_run<Arith>();
  ASSERT_GT(inputs.size(), 5000u);
  const Residuals big = replay<Arith, det::models::test_arm2_rotor::Model<Arith>>(det::robots::test_arm2_rotor::kDefaults, inputs);
  const Residuals plain = replay<Arith, det::models::test_arm2::Model<Arith>>(det::robots::test_arm2::kDefaults, inputs);
  // The motor side needs the rotors: without 2.55 kg m^2 of them, r is off by far more than
  // the tolerance (so the motion does exercise them) ...
  EXPECT_GT(largest_difference(big.r, plain.r), 5.0) << "the motion does not accelerate the shoulder's rotor enough";
  // ... the sensor side must not see them.
  EXPECT_LT(largest_difference(big.r_s, plain.r_s), tolerance) << "r_s depends on the model's rotor inertia";
  EXPECT_LT(largest_difference(big.tau_c, plain.tau_c), tolerance) << "tau_c from the sensors depends on the rotor inertia";
}

TEST(RotorInertiaSplit, TorqueSensorSideIsUnchangedByTheRotorsDouble) {
  expect_r_s_unchanged_by_the_rotors<det::DoubleArith>(1e-9);
}

// Q20 signals: the two models' momenta and torques are rounded in their own formats, so a
// few least significant bits (1e-6 N m each) may differ (2.8e-5 N m measured).
TEST(RotorInertiaSplit, TorqueSensorSideIsUnchangedByTheRotorsFixed) {
  expect_r_s_unchanged_by_the_rotors<det::FixedArith>(1e-4);
}

}  // namespace
}  // namespace tauguard::sim
