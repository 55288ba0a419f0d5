// The Panda's generated model (robots/panda.yaml, generated in the build tree by
// tests/CMakeLists.txt) and the frames it is written in. ModelVsKdl/"panda" checks the
// derivation against KDL built from the description's own frames; here KDL is built from
// Franka's modified DH table with KDL's own Craig convention (KDL::Frame::DH_Craig1989,
// Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)), so that a misreading of the convention
// (a standard-DH chain, a swapped a or alpha, a link frame one joint off) cannot pass.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <numbers>
#include <random>

#include "panda/panda_model.hpp"
#include "support/model_eval.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

constexpr int kN = 7;
constexpr double kHalfPi = std::numbers::pi / 2;

// Franka's table (docs "Robot and interface specifications", and the authors'
// matlab/utils/Load_Franka_DH.m): a_{i-1}, d_i, alpha_{i-1}, theta offsets 0; row 8 is the
// flange, fixed.
struct DhRow {
  double a, d, alpha;
};
constexpr DhRow kFrankaDh[8] = {{0, 0.333, 0},      {0, 0, -kHalfPi},     {0, 0.316, kHalfPi}, {0.0825, 0, kHalfPi},
                                {-0.0825, 0.384, -kHalfPi}, {0, 0, kHalfPi}, {0.088, 0, kHalfPi}, {0, 0.107, 0}};

// The chain from the table, with each link's mass, COM and inertia about the COM in its MDH
// frame as the description gives them (Gaz et al.'s p_hat): joint i turns about the z axis of
// Rx(alpha) Tx(a), and its segment's tip, at q = 0, is DH_Craig1989(a, alpha, d, 0).
KDL::Chain chain_from_dh(const robot::RobotDescription& r) {
  KDL::Chain chain;
  for (int i = 0; i < kN; ++i) {
    const DhRow& row = kFrankaDh[i];
    const KDL::Frame before_rotation = KDL::Frame::DH_Craig1989(row.a, row.alpha, 0, 0);
    const KDL::Frame tip = KDL::Frame::DH_Craig1989(row.a, row.alpha, row.d, 0);
    const KDL::Joint joint("j" + std::to_string(i + 1), before_rotation.p, before_rotation.M.UnitZ(), KDL::Joint::RotAxis);
    const robot::Link& l = r.links[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d& I = l.inertia_com;
    const KDL::RigidBodyInertia inertia(l.mass, KDL::Vector(l.com.x(), l.com.y(), l.com.z()),
                                        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(l.name, joint, tip, inertia));
  }
  return chain;
}

KDL::JntArray jnt(const double (&v)[kN]) {
  KDL::JntArray a(kN);
  for (int i = 0; i < kN; ++i) a(i) = v[i];
  return a;
}

Eigen::VectorXd vec(const double* v, int n) { return Eigen::Map<const Eigen::VectorXd>(v, n); }

}  // namespace

// The description's joint frames are Franka's rows: pre * post at q = 0 is
// DH_Craig1989(a_{i-1}, alpha_{i-1}, d_i, 0), exactly up to the snapped right angles.
TEST(PandaModel, DescriptionFramesAreFrankasModifiedDhRows) {
  const auto r = test::shipped_robot("panda");
  ASSERT_EQ(r.convention, "modified_dh");
  ASSERT_EQ(r.dof(), kN);
  for (int i = 0; i < kN; ++i) {
    const auto& j = r.joints[static_cast<std::size_t>(i)];
    const robot::Transform t = j.pre * j.post;
    const KDL::Frame f = KDL::Frame::DH_Craig1989(kFrankaDh[i].a, kFrankaDh[i].alpha, kFrankaDh[i].d, 0);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(t.p(a), f.p(a), 1e-15) << "joint " << i + 1;
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(t.R(a, b), f.M(a, b), 1e-15) << "joint " << i + 1;
    }
    EXPECT_EQ(j.axis, Eigen::Vector3d::UnitZ());
  }
}

// At q = 0 the flange (link 7's frame and the fixed row 8) is where Franka's zero pose has
// it: 0.088 m ahead of the base axis, 0.333 + 0.316 + 0.384 - 0.107 = 0.926 m up, its z axis
// pointing down (the alphas add up to a half turn about x). Composed from the description's
// frames, as the derivation composes them.
TEST(PandaModel, FlangeAtZeroIsFrankasZeroPose) {
  const auto r = test::shipped_robot("panda");
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const auto& j : r.joints) {
    const robot::Transform t = j.pre * j.post;
    p += R * t.p;
    R = R * t.R;
  }
  p += R * Eigen::Vector3d(0, 0, kFrankaDh[7].d);
  EXPECT_NEAR(p.x(), 0.088, 1e-15);
  EXPECT_NEAR(p.y(), 0.0, 1e-15);
  EXPECT_NEAR(p.z(), 0.926, 1e-15);
  EXPECT_NEAR((R - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm(), 0.0, 1e-15);
  // And KDL's own chain from the table agrees.
  KDL::Chain chain = chain_from_dh(r);
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame::DH_Craig1989(0, 0, kFrankaDh[7].d, 0)));
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::Frame flange;
  ASSERT_GE(fk.JntToCart(KDL::JntArray(kN), flange), 0);
  EXPECT_NEAR(flange.p.x(), 0.088, 1e-15);
  EXPECT_NEAR(flange.p.z(), 0.926, 1e-15);
  EXPECT_NEAR(flange.M.UnitZ().z(), -1.0, 1e-15);
}

// The compiled generated model against KDL built from the DH table, at 100 random states
// inside the limits: M, C(q, qd) qd, g, tau and p, relative 1e-9 (as test_model_vs_kdl.cpp).
TEST(PandaModel, GeneratedModelAgreesWithKdlFromFrankasTable) {
  namespace G = generated::panda;
  const auto r = test::shipped_robot("panda");
  const KDL::Chain chain = chain_from_dh(r);
  const KDL::Vector gravity(r.gravity.x(), r.gravity.y(), r.gravity.z());
  KDL::ChainDynParam dyn(chain, gravity);
  KDL::ChainIdSolver_RNE rne(chain, gravity);
  std::mt19937_64 rng(2019);
  double worst = 0;
  for (int s = 0; s < 100; ++s) {
    double q[kN], qd[kN], qdd[kN];
    for (int i = 0; i < kN; ++i) {
      q[i] = std::uniform_real_distribution<double>(G::kPositionMin[i], G::kPositionMax[i])(rng);
      qd[i] = std::uniform_real_distribution<double>(-G::kVelocityLimit[i], G::kVelocityLimit[i])(rng);
      qdd[i] = std::uniform_real_distribution<double>(-G::kAccelerationLimit[i], G::kAccelerationLimit[i])(rng);
    }
    double M[kN * kN], C[kN * kN], g[kN], tau[kN], p[kN];
    G::mass_matrix(q, M);
    G::coriolis_matrix(q, qd, C);
    G::gravity(q, g);
    G::inverse_dynamics(q, qd, qdd, tau);
    G::momentum(q, qd, p);
    KDL::JntSpaceInertiaMatrix Mk(kN);
    KDL::JntArray ck(kN), gk(kN), tk(kN);
    ASSERT_GE(dyn.JntToMass(jnt(q), Mk), 0);
    ASSERT_GE(dyn.JntToCoriolis(jnt(q), jnt(qd), ck), 0);
    ASSERT_GE(dyn.JntToGravity(jnt(q), gk), 0);
    KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(rne.CartToJnt(jnt(q), jnt(qd), jnt(qdd), none, tk), 0);
    const Eigen::MatrixXd Mg = Eigen::Map<const Eigen::Matrix<double, kN, kN, Eigen::RowMajor>>(M);
    const Eigen::MatrixXd Cg = Eigen::Map<const Eigen::Matrix<double, kN, kN, Eigen::RowMajor>>(C);
    const double errors[] = {test::relative_error(Mg, Mk.data, 1e-12),
                             test::relative_error(Cg * vec(qd, kN), ck.data, 1e-12),
                             test::relative_error(vec(g, kN), gk.data, 1e-12),
                             test::relative_error(vec(tau, kN), tk.data, 1e-12),
                             test::relative_error(vec(p, kN), Mk.data * vec(qd, kN), 1e-12)};
    for (double e : errors) {
      EXPECT_LT(e, 1e-9) << "state " << s;
      worst = std::max(worst, e);
    }
  }
  std::printf("Panda: generated model against KDL from Franka's DH table, 100 states: largest relative error %.2e\n",
              worst);
  ::testing::Test::RecordProperty("worst_relative_error", std::to_string(worst));
}

// The check can fail: the same chain read as standard DH (Tx(a_i) Rx(alpha_i) after the
// joint) gives another model by far more than the tolerance.
TEST(PandaModel, StandardDhReadingOfTheTableIsRejected) {
  namespace G = generated::panda;
  const auto r = test::shipped_robot("panda");
  KDL::Chain chain;
  for (int i = 0; i < kN; ++i) {
    const robot::Link& l = r.links[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d& I = l.inertia_com;
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame::DH(kFrankaDh[i].a, kFrankaDh[i].alpha, kFrankaDh[i].d, 0),
                                  KDL::RigidBodyInertia(l.mass, KDL::Vector(l.com.x(), l.com.y(), l.com.z()),
                                                        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1),
                                                                               I(0, 2), I(1, 2)))));
  }
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
  const double q[kN] = {0.3, -0.5, 0.7, -1.9, 0.4, 1.6, -0.8};
  KDL::JntArray gk(kN);
  ASSERT_GE(dyn.JntToGravity(jnt(q), gk), 0);
  double g[kN];
  G::gravity(q, g);
  EXPECT_GT(test::relative_error(vec(g, kN), gk.data, 1e-12), 1e-2);
}

// 48 base parameters; IA3..IA7 are among them and 0 (Gaz's model has no separate rotor
// inertia, the description none), IA1 and IA2 regroup into ZZ1R and ZZ2R.
TEST(PandaModel, Has48BaseParametersFiveOfThemZero) {
  EXPECT_EQ(generated::panda::kNumBaseParameters, 48);
  int zero = 0;
  for (double v : generated::panda::kBaseParameters) zero += v == 0.0;
  EXPECT_EQ(zero, 5);
}
