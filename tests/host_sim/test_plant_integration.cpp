// The Plant as an integrator: no heap in the hot path, stability with the default
// friction at the scenes' control periods, the external-torque interface, and the
// flexible-joint model of thesis eq. 2.1.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <tuple>

#include "tauguard/host_sim/plant/plant.hpp"
#include "support/robots.hpp"

// Counts global allocations while `counting` is set (this test executable only).
namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

// Not inlined: GCC would otherwise see `new` paired with the `free` inside the replacement
// delete and warn (-Wmismatched-new-delete) although both replacements match.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (counting.load()) allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace tauguard::sim {
namespace {

TEST(NoHeap, ForwardDynamicsAndStepDoNotAllocate) {
  for (const char* name : {"lwr4", "puma560"}) {
    const auto robot = test::shipped_robot(name);
    const int n = robot.dof();
    PlantOptions o;
    o.sensors.torque_sensor.noise_stddev = Vec::Constant(n, 0.01);
    Plant plant(robot, o);
    const RigidBody& body = plant.model();
    const Vec q = Vec::Constant(n, 0.3), qd = Vec::Constant(n, 0.2), tau = Vec::Constant(n, 1.0);
    plant.reset(q, qd);
    allocations = 0;
    counting = true;
    Vec acc = body.forward_dynamics(q, qd, tau);
    acc += body.inverse_dynamics(q, qd, acc);
    const Mat M = body.mass_matrix(q);
    const PointJacobian J = body.point_jacobian(q, n - 1, Eigen::Vector3d(0, 0, 0.1));
    plant.step(tau, nullptr);
    const Measurement& m = plant.measure();
    counting = false;
    EXPECT_EQ(allocations.load(), 0) << name;
    EXPECT_TRUE(acc.allFinite() && M.allFinite() && J.allFinite() && m.tau_s->allFinite());
  }
}

// Computed torque (with the plant's own M, c, g but no friction compensation) along a
// sinusoid through zero velocity, where friction is stiffest, default friction, at the
// scenes' control periods. Returns the final state for comparison between sub-steps.
Eigen::VectorXd run_swing(const char* name, double period, int substeps, double eps, double duration = 1.5) {
  const auto robot = test::shipped_robot(name);
  const int n = robot.dof();
  PlantOptions o;
  o.control_period_s = period;
  o.substeps = substeps;
  o.friction.coulomb_velocity_eps = eps;
  Plant plant(robot, o);
  plant.reset(Vec::Zero(n), Vec::Zero(n));
  for (int k = 0; k < static_cast<int>(std::lround(duration / period)); ++k) {
    const double t = plant.time();
    Vec qr(n), qdr(n), qddr(n);
    for (int i = 0; i < n; ++i) {
      qr(i) = 0.5 * std::sin(2.0 * t + i);
      qdr(i) = 1.0 * std::cos(2.0 * t + i);
      qddr(i) = -2.0 * std::sin(2.0 * t + i);
    }
    const Vec a = qddr + 100.0 * (qr - plant.q()) + 20.0 * (qdr - plant.qd());
    plant.step(plant.model().inverse_dynamics(plant.q(), plant.qd(), a), nullptr);
    if (!plant.qd().allFinite()) break;
  }
  Eigen::VectorXd x(2 * n);
  x << plant.q(), plant.qd();
  return x;
}

TEST(Stability, DefaultSubstepsAtSceneControlPeriods) {
  // The same motion at the default sub-step and at a 4x finer one (RK4: 256 times less
  // error), the Coulomb regularisation fixed at a value both accept, so that the model is
  // the same. 1.5 s of tracking keeps the test short under the sanitizers.
  for (const auto& [name, period, eps] : {std::tuple{"lwr4", 1e-3, 0.5}, std::tuple{"puma560", 3e-3, 0.01}}) {
    const Eigen::VectorXd coarse = run_swing(name, period, kDefaultSubsteps, eps);
    const Eigen::VectorXd fine = run_swing(name, period, 4 * kDefaultSubsteps, eps);
    ASSERT_TRUE(coarse.allFinite()) << name;
    const double diff = (coarse - fine).cwiseAbs().maxCoeff();
    std::printf("%s at %.0f ms, 1.5 s of tracking: default vs 4x finer sub-step differ by %.3g (rad, rad/s)\n", name,
                period * 1e3, diff);
    EXPECT_LT(diff, 1e-6) << name;
  }
  // And with the plant's own regularisation floor (default options).
  EXPECT_TRUE(run_swing("lwr4", 1e-3, kDefaultSubsteps, 0.01).allFinite());
}

TEST(Stability, TooFewSubstepsThrowsNamingTheCount) {
  PlantOptions o;
  o.control_period_s = 3e-3;
  o.substeps = 2;  // 1.5 ms: the PUMA's LuGre bristles relax faster than that
  try {
    Plant p(test::shipped_robot("puma560"), o);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("PlantOptions.substeps = 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("LuGre"), std::string::npos) << e.what();
  }
  o = PlantOptions{};
  o.flexible = FlexibleJoints{Vec::Constant(7, 1e6), Vec::Zero(7), Vec::Constant(7, 0.5)};
  EXPECT_THROW(Plant(test::shipped_robot("lwr4"), o), std::invalid_argument);
}

TEST(Stability, CoulombRegularisationFloorPerJoint) {
  for (const char* name : {"lwr4", "puma560"}) {
    const auto robot = test::shipped_robot(name);
    PlantOptions o;
    o.control_period_s = std::string(name) == "lwr4" ? 1e-3 : 3e-3;
    Plant plant(robot, o);
    std::printf("%s v_eps per joint (rad/s):", name);
    for (int i = 0; i < robot.dof(); ++i) {
      std::printf(" %.3g%s", plant.friction().coulomb_velocity_eps(i), plant.friction().is_lugre(i) ? "(LuGre)" : "");
      EXPECT_GE(plant.friction().coulomb_velocity_eps(i), o.friction.coulomb_velocity_eps);
    }
    std::printf("\n");
  }
}

// A spring to a fixed point on the last link, evaluated at every stage.
struct Spring : ExternalTorque {
  const RigidBody* body = nullptr;
  Eigen::Vector3d anchor;
  double k = 0;
  int calls = 0;
  Vec joint_torque(double, const Vec& q, const Vec&) override {
    ++calls;
    const int n = body->dof();
    const Eigen::Vector3d x = body->point_position(q, n - 1, Eigen::Vector3d::Zero());
    const Eigen::Vector3d F = k * (anchor - x);
    return body->point_jacobian(q, n - 1, Eigen::Vector3d::Zero()).transpose() * F;
  }
};

TEST(ExternalTorqueInterface, CalledPerStageAndRecorded) {
  const auto robot = test::shipped_robot("lwr4");
  PlantOptions o;
  o.friction.enabled = false;
  Plant plant(robot, o);
  Vec q0(7);
  q0 << 0.1, 0.5, 0, -1.0, 0, 0.6, 0;
  plant.reset(q0, Vec::Zero(7));
  Spring s;
  s.body = &plant.model();
  s.anchor = plant.model().point_position(q0, 6, Eigen::Vector3d::Zero()) + Eigen::Vector3d(0.01, 0, 0);
  s.k = 2000;
  const Vec g = plant.model().gravity(q0);
  plant.step(g, &s);
  EXPECT_EQ(s.calls, 4 * o.substeps + 1);
  // At the end, the recorded torque is the spring's at the end state.
  Spring probe = s;
  EXPECT_LT((plant.tau_ext_end() - probe.joint_torque(plant.time(), plant.q(), plant.qd())).norm(), 1e-12);
  // The mean over the period lies between the start and the end value (monotone here).
  const Vec start = probe.joint_torque(0, q0, Vec::Zero(7));
  for (int i = 0; i < 7; ++i) {
    const double lo = std::min(start(i), plant.tau_ext_end()(i)), hi = std::max(start(i), plant.tau_ext_end()(i));
    EXPECT_GE(plant.tau_ext_mean()(i), lo - 1e-12);
    EXPECT_LE(plant.tau_ext_mean()(i), hi + 1e-12);
  }
  // The spring pulls the flange towards +x: the state responds (it is not ignored).
  for (int k = 0; k < 20; ++k) plant.step(g, &s);
  EXPECT_GT((plant.model().point_position(plant.q(), 6, Eigen::Vector3d::Zero()) -
             plant.model().point_position(q0, 6, Eigen::Vector3d::Zero()))
                .x(),
            1e-4);
}

TEST(Flexible, SpringTorqueAndEnergy) {
  const auto robot = test::shipped_robot("lwr4");
  PlantOptions o;
  o.friction.enabled = false;
  o.sensors.encoder.counts_per_revolution = 0;
  o.flexible = FlexibleJoints{Vec::Constant(7, 5000.0), Vec::Zero(7), Vec::Constant(7, 0.5)};
  Plant plant(robot, o);
  Vec q0(7);
  q0 << 0.2, 0.7, -0.3, -1.2, 0.4, 0.5, 0.1;
  plant.reset(q0, Vec::Constant(7, 0.3));
  const double E0 = plant.energy();
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    plant.step(Vec::Zero(7), nullptr);
    worst = std::max(worst, std::abs(plant.energy() - E0));
  }
  std::printf("flexible LWR (K = 5000, D = 0, B = 0.5) 2 s free: max |E - E0| = %.3g J of %.3g J\n", worst,
              std::abs(E0));
  EXPECT_LT(worst, 1e-6 * std::max(1.0, std::abs(E0)));
  // tau_J = K (theta - q), and the motor position is measured.
  const Vec expect = 5000.0 * (plant.theta() - plant.q());
  EXPECT_LT((plant.tau_J() - expect).norm(), 1e-9);
  EXPECT_LT((*plant.measure().tau_s - expect).norm(), 1e-9);
  ASSERT_TRUE(plant.measure().theta_encoder.has_value());
  EXPECT_LT((*plant.measure().theta_encoder - plant.theta()).norm(), 1e-15);
}

TEST(Flexible, SettlesWithSpringCarryingGravity) {
  const auto robot = test::shipped_robot("lwr4");
  Vec q0(7);
  q0 << 0, 0.6, 0, -0.9, 0, 0.5, 0;
  const RigidBody rigid(robot);
  const Mat M = rigid.mass_matrix(q0);
  PlantOptions o;
  o.sensors.encoder.counts_per_revolution = 0;
  const double K = 5000;
  Vec D(7);  // ~0.5 of critical damping on each joint's own inertia
  for (int i = 0; i < 7; ++i) D(i) = std::sqrt(K * M(i, i));
  o.flexible = FlexibleJoints{Vec::Constant(7, K), D, Vec::Constant(7, 0.5)};
  Plant plant(robot, o);
  const Vec g = plant.model().gravity(q0);
  plant.reset(q0, Vec::Zero(7));
  for (int k = 0; k < 3000; ++k) plant.step(g, nullptr);
  // Near rest the spring carries the link's gravity; it differs from the command g by the
  // motor-side friction at most. (The tanh-regularised Coulomb friction does not stick:
  // the motor creeps at ~v_eps atanh(imbalance / C), hence "near" rest.)
  EXPECT_LT(plant.qd().norm(), 2e-2);
  EXPECT_LT((plant.tau_J() - plant.model().gravity(plant.q())).norm(), 5e-2);
  for (int i = 0; i < 7; ++i) {
    EXPECT_LE(std::abs(plant.tau_J()(i) - g(i)), 0.5 + 1e-2) << "joint " << i;
  }
}

// The sensor of a flexible joint reads the spring and the damper by default (the torque
// that drives the link, eq. 2.1c's tau_L) or, with Sensor::kSpring, the spring alone (eq.
// 2.1's tau_J). The choice changes the reading only, never the motion.
TEST(Flexible, SensorReadsTheSpringAloneWhenAsked) {
  const auto robot = test::shipped_robot("lwr4");
  Vec q0(7);
  q0 << 0, 0.6, 0, -0.9, 0, 0.5, 0;
  PlantOptions o;
  o.sensors.encoder.counts_per_revolution = 0;
  const Vec K = Vec::Constant(7, 5000.0);
  const Mat M = RigidBody(robot).mass_matrix(q0);
  Vec D(7);  // about half of critical damping on each joint's own inertia, as above
  for (int i = 0; i < 7; ++i) D(i) = std::sqrt(K(i) * M(i, i));
  o.flexible = FlexibleJoints{K, D, Vec::Constant(7, 0.5), FlexibleJoints::Sensor::kSpringAndDamper};
  PlantOptions spring_only = o;
  spring_only.flexible->sensor = FlexibleJoints::Sensor::kSpring;
  Plant a(robot, o), b(robot, spring_only);
  a.reset(q0, Vec::Zero(7));
  b.reset(q0, Vec::Zero(7));
  double damper_seen = 0;
  for (int k = 0; k < 500; ++k) {
    Vec u = a.model().gravity(a.q());
    u(1) += 3.0 * std::sin(0.02 * k);  // keep joint 2 moving against its spring
    a.step(u, nullptr);
    b.step(u, nullptr);
    ASSERT_EQ(a.q(), b.q());  // bit for bit the same motion
    const Vec spring = K.cwiseProduct(b.theta() - b.q());
    const Vec damper = D.cwiseProduct(b.theta_d() - b.qd());
    EXPECT_LT((*b.measure().tau_s - spring).norm(), 1e-9);
    EXPECT_LT((*a.measure().tau_s - spring - damper).norm(), 1e-9);
    EXPECT_LT((a.tau_J() - spring - damper).norm(), 1e-9);  // tau_J() is the link's torque either way
    damper_seen = std::max(damper_seen, damper.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(damper_seen, 1e-3);  // the two readings really differed
}

}  // namespace
}  // namespace tauguard::sim
