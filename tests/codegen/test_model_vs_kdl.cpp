// The derived model (through the expression-graph interpreter, i.e. the graphs the emitter
// prints) against orocos KDL, and its structural properties, for the shipped robots and
// random arms of 2 to 8 joints.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <random>

#include "tauguard/codegen/dynamics/closed_form.hpp"
#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "support/kdl_reference.hpp"
#include "support/model_eval.hpp"
#include "support/random_arm.hpp"
#include "support/robots.hpp"

using namespace tauguard;
using test::relative_error;

namespace {

struct Case {
  std::string name;
  robot::RobotDescription robot;
};

robot::RobotDescription make_robot(const std::string& name) {
  if (name.rfind("random", 0) == 0) {
    const int dof = name[6] - '0';
    const unsigned long long seed = 1000ull * static_cast<unsigned long long>(dof) + (name.back() - '0');
    std::mt19937_64 rng(seed);
    return test::random_arm(dof, rng);
  }
  return test::shipped_robot(name);
}

// Derivations are shared by the tests of one case.
struct Derived {
  dynamics::DerivedModel model;
  std::unique_ptr<test::ModelEval> eval;
  std::unique_ptr<test::KdlReference> kdl;
};

Derived& derived(const std::string& name) {
  static std::map<std::string, Derived> cache;
  auto [it, fresh] = cache.try_emplace(name);
  Derived& d = it->second;  // filled in place: ModelEval keeps a reference to d.model
  if (fresh) {
    d.model = dynamics::derive(make_robot(name));
    d.eval = std::make_unique<test::ModelEval>(d.model);
    d.kdl = std::make_unique<test::KdlReference>(test::without_known_zeros(d.model.robot));
  }
  return d;
}

struct State {
  Eigen::VectorXd q, qd, qdd;
};

std::vector<State> random_states(const robot::RobotDescription& r, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<State> out;
  for (int s = 0; s < count; ++s) {
    State x{Eigen::VectorXd(r.dof()), Eigen::VectorXd(r.dof()), Eigen::VectorXd(r.dof())};
    for (int i = 0; i < r.dof(); ++i) {
      const auto& l = r.joints[static_cast<std::size_t>(i)].limits;
      x.q(i) = std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng);
      x.qd(i) = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
      x.qdd(i) = std::uniform_real_distribution<double>(-l.acceleration, l.acceleration)(rng);
    }
    out.push_back(x);
  }
  return out;
}

class ModelVsKdl : public ::testing::TestWithParam<std::string> {
 protected:
  Derived& d() { return derived(GetParam()); }
  int n() { return d().model.robot.dof(); }
};

constexpr double kTol = 1e-9;

}  // namespace

TEST_P(ModelVsKdl, MassCoriolisGravityAndTorqueAgreeWithKdl) {
  auto& e = *d().eval;
  for (const State& x : random_states(d().model.robot, 20, 1)) {
    const Eigen::MatrixXd M = e.matrix("mass_matrix", n(), x.q);
    EXPECT_LT(relative_error(M, d().kdl->mass_matrix(x.q), 1e-12), kTol);
    const Eigen::MatrixXd C = e.matrix("coriolis_matrix", n(), x.q, x.qd);
    const Eigen::VectorXd Cqd_kdl = d().kdl->coriolis(x.q, x.qd);
    EXPECT_LT(relative_error(C * x.qd, Cqd_kdl, 1e-12), kTol);
    EXPECT_LT(relative_error(e("gravity", x.q), d().kdl->gravity(x.q), 1e-12), kTol);
    EXPECT_LT(relative_error(e("inverse_dynamics", x.q, x.qd, x.qdd), d().kdl->inverse_dynamics(x.q, x.qd, x.qdd),
                             1e-12),
              kTol);
    EXPECT_LT(relative_error(e("momentum", x.q, x.qd), d().kdl->mass_matrix(x.q) * x.qd, 1e-12), kTol);
  }
}

TEST_P(ModelVsKdl, ForwardKinematicsAndJacobiansAgreeWithKdl) {
  dynamics::SymbolicModel model(*d().model.graph, d().model.robot);
  const auto poses = model.forward_kinematics();
  for (const State& x : random_states(d().model.robot, 5, 2)) {
    for (int link = 0; link < n(); ++link) {
      std::vector<expr::Ex> outs;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) outs.push_back(poses[static_cast<std::size_t>(link)].R(a, b));
        outs.push_back(poses[static_cast<std::size_t>(link)].p[a]);
      }
      const auto cols = model.link_jacobian_columns(link);
      for (const auto& c : cols) outs.insert(outs.end(), c.begin(), c.end());
      expr::Evaluator ev(*d().model.graph, outs);
      Eigen::VectorXd in = Eigen::VectorXd::Zero(3 * n());
      in.head(n()) = x.q;
      const auto v = ev.run(std::span<const double>(in.data(), static_cast<std::size_t>(in.size())));
      const Eigen::Matrix4d T = d().kdl->link_pose(x.q, link);
      Eigen::MatrixXd J = d().kdl->link_jacobian(x.q, link);
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 4; ++b) EXPECT_NEAR(v[static_cast<std::size_t>(4 * a + b)], T(a, b), 1e-12);
      }
      for (int k = 0; k < n(); ++k) {
        for (int r = 0; r < 6; ++r) EXPECT_NEAR(v[static_cast<std::size_t>(12 + 6 * k + r)], J(r, k), 1e-12);
      }
    }
  }
}

TEST_P(ModelVsKdl, MassMatrixIsSymmetricPositiveDefinite) {
  for (const State& x : random_states(d().model.robot, 20, 3)) {
    const Eigen::MatrixXd M = d().eval->matrix("mass_matrix", n(), x.q);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(ModelVsKdl, MdotMinusTwoCIsSkewSymmetric) {
  // Mdot from the mass matrix by central differences along qd, independent of C's derivation.
  const double h = 1e-6;
  for (const State& x : random_states(d().model.robot, 10, 4)) {
    const Eigen::MatrixXd Mp = d().eval->matrix("mass_matrix", n(), x.q + h * x.qd);
    const Eigen::MatrixXd Mm = d().eval->matrix("mass_matrix", n(), x.q - h * x.qd);
    const Eigen::MatrixXd Mdot = (Mp - Mm) / (2 * h);
    const Eigen::MatrixXd C = d().eval->matrix("coriolis_matrix", n(), x.q, x.qd);
    const Eigen::MatrixXd S = Mdot - 2 * C;
    EXPECT_LT((S + S.transpose()).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, Mdot.cwiseAbs().maxCoeff()));
    // Without the skew property C' qd would not be the observer's term; check it against C.
    EXPECT_LT(relative_error(d().eval->operator()("coriolis_transpose_qd", x.q, x.qd), C.transpose() * x.qd, 1e-12),
              kTol);
  }
}

TEST_P(ModelVsKdl, BaseRegressorTimesBaseParametersIsTau) {
  const int nb = static_cast<int>(d().model.base.independent.size());
  for (const State& x : random_states(d().model.robot, 20, 5)) {
    const Eigen::MatrixXd Y = d().eval->matrix("base_regressor", n(), x.q, x.qd, x.qdd);
    ASSERT_EQ(Y.cols(), nb);
    EXPECT_LT(relative_error(Y * d().model.base.values, d().kdl->inverse_dynamics(x.q, x.qd, x.qdd), 1e-12), kTol);
  }
}

TEST_P(ModelVsKdl, CoriolisTransposeRegressorTimesBaseParametersIsCTransposeQd) {
  // Y_C' comes from the kinetic energy's regressor by reverse mode; C from M by forward
  // mode (Christoffel): two derivation paths that must agree.
  for (const State& x : random_states(d().model.robot, 10, 8)) {
    const Eigen::MatrixXd Y = d().eval->matrix("coriolis_transpose_regressor", n(), x.q, x.qd);
    const Eigen::MatrixXd C = d().eval->matrix("coriolis_matrix", n(), x.q, x.qd);
    EXPECT_LT(relative_error(Y * d().model.base.values, C.transpose() * x.qd, 1e-12), kTol);
  }
}

TEST_P(ModelVsKdl, RegroupedRandomParametersReproduceTau) {
  // The base regressor does not depend on the inertia: for any other classical parameters,
  // Y_b(q, qd, qdd) regroup(theta) must equal KDL's torque for the robot with that inertia.
  std::mt19937_64 rng(42);
  robot::RobotDescription other = test::without_known_zeros(d().model.robot);
  for (int trial = 0; trial < 3; ++trial) {
    test::randomize_inertia(other, rng);
    robot::RobotDescription patterned = other;
    patterned.known_zero = d().model.robot.known_zero;
    const test::KdlReference kdl(test::without_known_zeros(patterned));
    const Eigen::VectorXd theta_b = d().model.base.regroup(patterned.classical_parameters());
    for (const State& x : random_states(other, 5, 6 + static_cast<unsigned>(trial))) {
      const Eigen::MatrixXd Y = d().eval->matrix("base_regressor", n(), x.q, x.qd, x.qdd);
      EXPECT_LT(relative_error(Y * theta_b, kdl.inverse_dynamics(x.q, x.qd, x.qdd), 1e-12), kTol);
    }
  }
}

TEST_P(ModelVsKdl, BaseParameterCountIsTheRegressorRank) {
  const auto& base = d().model.base;
  EXPECT_EQ(static_cast<int>(base.independent.size()), base.numeric_rank);
  // An independent rank estimate: more samples, another seed, full SVD of every column
  // that the description does not declare zero (columns scaled to unit norm; a column
  // whose norm is rounding noise is no direction and is left at zero).
  const Eigen::MatrixXd Y = dynamics::stacked_regressor(d().model.robot, 80, 777);
  const double max_norm = Y.colwise().norm().maxCoeff();
  std::vector<int> live;
  for (int c = 0; c < Y.cols(); ++c) {
    if (std::find(base.known_zero.begin(), base.known_zero.end(), c) == base.known_zero.end()) live.push_back(c);
  }
  Eigen::MatrixXd Yl(Y.rows(), static_cast<Eigen::Index>(live.size()));
  for (std::size_t k = 0; k < live.size(); ++k) {
    const double norm = Y.col(live[k]).norm();
    Yl.col(static_cast<Eigen::Index>(k)) = norm > 1e-12 * max_norm ? Eigen::VectorXd(Y.col(live[k]) / norm)
                                                                   : Eigen::VectorXd::Zero(Y.rows());
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Yl);
  const Eigen::VectorXd sv = svd.singularValues();
  const int rank = static_cast<int>((sv.array() > 1e-9 * sv(0)).count());
  EXPECT_EQ(static_cast<int>(base.independent.size()), rank);
}

TEST_P(ModelVsKdl, RegressorPiecesSumToBaseRegressor) {
  const auto& m = d().model;
  const int nb = static_cast<int>(m.base.independent.size());
  for (const State& x : random_states(m.robot, 10, 7)) {
    const Eigen::VectorXd compact = (*d().eval)("regressor_pieces", x.q);
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n(), nb);
    for (std::size_t e = 0; e < m.piece_entries.size(); ++e) {
      const auto& pe = m.piece_entries[e];
      const auto& f = m.piece_factors[static_cast<std::size_t>(pe.piece)];
      const double Q = f.kind == 0 ? x.qdd(f.i) : f.kind == 1 ? x.qd(f.i) * x.qd(f.j) : f.kind == 2 ? x.qd(f.i) * x.qd(f.i) : 1.0;
      sum(pe.row, pe.col) += compact(static_cast<Eigen::Index>(e)) * Q;
    }
    const Eigen::MatrixXd Y = d().eval->matrix("base_regressor", n(), x.q, x.qd, x.qdd);
    EXPECT_LT(relative_error(sum, Y, 1e-12), kTol);
  }
  EXPECT_EQ(static_cast<int>(m.piece_factors.size()), (n() * n() + 3 * n() + 2) / 2);
}

TEST_P(ModelVsKdl, ClosedFormBaseParametersEvaluateToTheNumericOnes) {
  const auto& m = d().model;
  const dynamics::ClosedForm cf(m.base, m.robot);
  const Eigen::VectorXd theta = m.robot.classical_parameters();
  for (std::size_t k = 0; k < cf.size(); ++k) {
    EXPECT_NEAR(cf.evaluate(k, theta), m.base.values(static_cast<Eigen::Index>(k)),
                1e-12 * std::max(1.0, std::abs(m.base.values(static_cast<Eigen::Index>(k)))))
        << m.base.names[k] << " = " << cf.text(k);
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedAndRandomArms, ModelVsKdl,
                         ::testing::Values("lwr4", "lwr4_zero_pattern", "puma560", "puma560_shaft", "panda", "random2_1", "random2_2",
                                           "random3_1", "random3_2", "random4_1", "random4_2", "random5_1",
                                           "random5_2", "random6_1", "random6_2", "random7_1", "random7_2",
                                           "random8_1", "random8_2"));
