// The plant's rigid-body dynamics against orocos KDL (an independent implementation) and
// against itself (ABA inverts RNEA, Jacobians are derivatives of positions), and the
// energy of the free, frictionless swing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tauguard/host_sim/plant/plant.hpp"
#include "tauguard/host_sim/plant/rigid_body.hpp"
#include "support/kdl_reference.hpp"
#include "support/robots.hpp"

namespace tauguard::sim {
namespace {

Vec random_vec(std::mt19937_64& rng, int n, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

class Dynamics : public ::testing::TestWithParam<const char*> {
 protected:
  robot::RobotDescription robot = test::without_known_zeros(test::shipped_robot(GetParam()));
  RigidBody body{robot};
  test::KdlReference kdl{robot};
  int n = robot.dof();
};

TEST_P(Dynamics, InverseDynamicsMatchesKdl) {
  std::mt19937_64 rng(1);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    const Vec q = random_vec(rng, n, 3.0), qd = random_vec(rng, n, 2.0), qdd = random_vec(rng, n, 5.0);
    const Eigen::VectorXd ref = kdl.inverse_dynamics(q, qd, qdd);
    const double e = rel_err(body.inverse_dynamics(q, qd, qdd), ref);
    worst = std::max(worst, e);
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("[%s] RNEA vs KDL worst relative error %.3g\n", GetParam(), worst);
  EXPECT_LT(worst, 1e-12);
}

TEST_P(Dynamics, MassMatrixGravityCoriolisMatchKdl) {
  std::mt19937_64 rng(2);
  double worst_m = 0, worst_g = 0, worst_c = 0;
  for (int k = 0; k < 50; ++k) {
    const Vec q = random_vec(rng, n, 3.0), qd = random_vec(rng, n, 2.0);
    const Mat M = body.mass_matrix(q);
    worst_m = std::max(worst_m, rel_err(M, kdl.mass_matrix(q)));
    worst_g = std::max(worst_g, rel_err(body.gravity(q), kdl.gravity(q)));
    worst_c = std::max(worst_c, rel_err(body.coriolis(q, qd), kdl.coriolis(q, qd)));
    EXPECT_LT((M - M.transpose()).norm(), 1e-15 * M.norm());
  }
  std::printf("[%s] vs KDL worst relative error: M %.3g, g %.3g, C qd %.3g\n", GetParam(), worst_m, worst_g, worst_c);
  EXPECT_LT(worst_m, 1e-12);
  EXPECT_LT(worst_g, 1e-12);
  EXPECT_LT(worst_c, 1e-12);
}

TEST_P(Dynamics, ForwardDynamicsInvertsInverseDynamics) {
  std::mt19937_64 rng(3);
  double worst = 0, worst_m = 0;
  for (int k = 0; k < 50; ++k) {
    const Vec q = random_vec(rng, n, 3.0), qd = random_vec(rng, n, 2.0), qdd = random_vec(rng, n, 5.0);
    const Vec tau = body.inverse_dynamics(q, qd, qdd);
    worst = std::max(worst, rel_err(body.forward_dynamics(q, qd, tau), qdd));
    // And against the closed form M^-1 (tau - C qd - g) with KDL's terms.
    const Eigen::VectorXd ref =
        kdl.mass_matrix(q).ldlt().solve(Eigen::VectorXd(tau) - kdl.coriolis(q, qd) - kdl.gravity(q));
    worst_m = std::max(worst_m, rel_err(body.forward_dynamics(q, qd, tau), ref));
  }
  std::printf("[%s] ABA(RNEA(qdd)) worst relative error %.3g; ABA vs KDL M^-1(...) %.3g\n", GetParam(), worst,
              worst_m);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_m, 1e-9);
}

TEST_P(Dynamics, KineticEnergyIsHalfQdMQd) {
  std::mt19937_64 rng(4);
  for (int k = 0; k < 10; ++k) {
    const Vec q = random_vec(rng, n, 3.0), qd = random_vec(rng, n, 2.0);
    const double T = 0.5 * qd.dot(body.mass_matrix(q) * qd);
    EXPECT_NEAR(body.kinetic_energy(q, qd), T, 1e-12 * T);
  }
}

TEST_P(Dynamics, GravityIsGradientOfPotentialEnergy) {
  std::mt19937_64 rng(5);
  const Vec q = random_vec(rng, n, 3.0);
  const Vec g = body.gravity(q);
  for (int i = 0; i < n; ++i) {
    const double h = 1e-6;
    Vec qp = q, qm = q;
    qp(i) += h;
    qm(i) -= h;
    const double dV = (body.potential_energy(qp) - body.potential_energy(qm)) / (2 * h);
    EXPECT_NEAR(dV, g(i), 1e-6 * std::max(1.0, g.norm())) << "joint " << i;
  }
}

TEST_P(Dynamics, LinkPoseMatchesKdl) {
  std::mt19937_64 rng(6);
  for (int k = 0; k < 10; ++k) {
    const Vec q = random_vec(rng, n, 3.0);
    for (int l = 0; l < n; ++l) {
      EXPECT_LT((body.link_pose(q, l).matrix() - kdl.link_pose(q, l)).norm(), 1e-13) << "link " << l;
    }
  }
}

TEST_P(Dynamics, PointJacobianMatchesFiniteDifferencesAndKdl) {
  std::mt19937_64 rng(7);
  double worst_fd = 0, worst_kdl = 0;
  for (int k = 0; k < 10; ++k) {
    const Vec q = random_vec(rng, n, 3.0), qd = random_vec(rng, n, 2.0);
    for (int l = 0; l < n; ++l) {
      const Eigen::Vector3d p(0.05, -0.02, 0.1);
      const PointJacobian J = body.point_jacobian(q, l, p);
      for (int j = 0; j < n; ++j) {
        const double h = 1e-6;
        Vec qp = q, qm = q;
        qp(j) += h;
        qm(j) -= h;
        const Eigen::Vector3d fd = (body.point_position(qp, l, p) - body.point_position(qm, l, p)) / (2 * h);
        worst_fd = std::max(worst_fd, (J.col(j) - fd).norm());
      }
      // KDL's Jacobian is for the link frame origin, [v; w]: the point's is v + w x r.
      const Eigen::MatrixXd Jk = kdl.link_jacobian(q, l);
      const Eigen::Vector3d r = body.link_pose(q, l).linear() * p;
      Eigen::MatrixXd Jp(3, n);
      for (int j = 0; j < n; ++j) Jp.col(j) = Jk.block<3, 1>(0, j) + Eigen::Vector3d(Jk.block<3, 1>(3, j)).cross(r);
      worst_kdl = std::max(worst_kdl, (Eigen::MatrixXd(J) - Jp).norm());
      EXPECT_LT((body.point_velocity(q, qd, l, p) - J * qd).norm(), 1e-14);
    }
  }
  std::printf("[%s] point Jacobian: vs finite differences %.3g m/rad, vs KDL %.3g m/rad\n", GetParam(), worst_fd,
              worst_kdl);
  EXPECT_LT(worst_fd, 1e-8);
  EXPECT_LT(worst_kdl, 1e-13);
}

TEST_P(Dynamics, PayloadMatchesKdlWithPayload) {
  // The PUMA scene's shaft: 2.86 kg, 0.1 m along the last link's z.
  const robot::RobotDescription loaded = RigidBody::with_payload(robot, 2.86, Eigen::Vector3d(0, 0, 0.1));
  const RigidBody b(loaded);
  const test::KdlReference k(loaded);
  std::mt19937_64 rng(8);
  const Vec q = random_vec(rng, n, 3.0), qd = random_vec(rng, n, 2.0), qdd = random_vec(rng, n, 5.0);
  EXPECT_LT(rel_err(b.inverse_dynamics(q, qd, qdd), k.inverse_dynamics(q, qd, qdd)), 1e-12);
  // The payload's weight at the flange: the gravity torque differs by J' m g.
  const Eigen::VectorXd dg = b.gravity(q) - body.gravity(q);
  const Eigen::Vector3d weight = 2.86 * robot.gravity;
  const Eigen::MatrixXd J = body.point_jacobian(q, n - 1, Eigen::Vector3d(0, 0, 0.1));
  const Eigen::VectorXd expect = -J.transpose() * weight;
  EXPECT_LT((dg - expect).norm(), 1e-12 * std::max(1.0, expect.norm()));
}

TEST_P(Dynamics, BadSizesThrow) {
  EXPECT_THROW(body.inverse_dynamics(Vec::Zero(n - 1), Vec::Zero(n), Vec::Zero(n)), std::invalid_argument);
  EXPECT_THROW(body.forward_dynamics(Vec::Zero(n), Vec::Zero(n + 1), Vec::Zero(n)), std::invalid_argument);
  EXPECT_THROW(body.link_pose(Vec::Zero(n), n), std::invalid_argument);
  EXPECT_THROW(RigidBody::with_payload(robot, -1.0, Eigen::Vector3d::Zero()), std::invalid_argument);
}

// The free swing: no friction, no command, no contact. Total energy must stay put.
TEST_P(Dynamics, FreeSwingConservesEnergyAtDefaultSubstep) {
  PlantOptions o;
  o.control_period_s = std::string(GetParam()) == "puma560" ? 3e-3 : 1e-3;
  o.friction.enabled = false;
  o.sensors.motor.clip_to_limit = false;
  Plant plant(robot, o);
  std::mt19937_64 rng(9);
  const Vec q0 = random_vec(rng, n, 1.0), qd0 = random_vec(rng, n, 1.0);
  plant.reset(q0, qd0);
  const double E0 = plant.energy();
  double worst = 0, peak_T = 0;
  const int steps = static_cast<int>(std::lround(10.0 / o.control_period_s));
  for (int k = 0; k < steps; ++k) {
    plant.step(Vec::Zero(n), nullptr);
    worst = std::max(worst, std::abs(plant.energy() - E0));
    peak_T = std::max(peak_T, plant.model().kinetic_energy(plant.q(), plant.qd()));
  }
  // Relative to the energy that moves around: the peak kinetic energy of the swing (E0
  // itself depends on where the potential's zero is).
  const double rel = worst / peak_T;
  std::printf("[%s] free swing 10 s, h = %.3g ms: max |E - E0| = %.3g J, peak kinetic %.3g J, relative %.3g "
              "(|E0| = %.3g J)\n",
              GetParam(), plant.substep_s() * 1e3, worst, peak_T, rel, std::abs(E0));
  EXPECT_LT(rel, 1e-6);
}

TEST(Spatial, BlockCongruenceEqualsMatrixForm) {
  std::mt19937_64 rng(10);
  spatial::Transform X;
  X.E = spatial::axis_rotation(Eigen::Vector3d(1, 2, -0.5).normalized(), 0.7);
  X.r = Eigen::Vector3d(0.3, -0.1, 0.25);
  const Eigen::Matrix3d Ic = Eigen::Vector3d(0.2, 0.3, 0.4).asDiagonal();
  const spatial::Mat6 I = spatial::inertia(2.5, Eigen::Vector3d(0.05, 0.1, -0.2), Ic);
  const spatial::Mat6 Xm = X.matrix();
  EXPECT_LT((X.inertia_to_parent(I) - Xm.transpose() * I * Xm).norm(), 1e-14);
  const spatial::Vec6 m = (spatial::Vec6() << 1, -2, 3, 0.5, 0.1, -0.7).finished();
  EXPECT_LT((X.motion(m) - Xm * m).norm(), 1e-14);
  EXPECT_LT((X.force_to_parent(m) - Xm.transpose() * m).norm(), 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Robots, Dynamics, ::testing::Values("lwr4", "puma560"));

}  // namespace
}  // namespace tauguard::sim
