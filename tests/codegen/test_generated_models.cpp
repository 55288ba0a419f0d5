// The compiled generated code of the shipped robots (firmware/generated/) and of the Panda
// (generated in the build tree: tests/CMakeLists.txt) against KDL and against the expression
// graphs it was printed from.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "lwr4/lwr4_model.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model.hpp"
#include "puma560/puma560_model.hpp"
#include "panda/panda_model.hpp"
#include "support/kdl_reference.hpp"
#include "support/model_eval.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

// One robot's generated functions behind one interface, for typed tests: BAND whether it
// has a model band.
#define TAUGUARD_GENERATED_API(NS, BAND)                                                        \
  struct NS##_api {                                                                                     \
    static constexpr const char* name = #NS;                                                            \
    static constexpr bool has_band = BAND;                                                              \
    static constexpr int n = generated::NS::kDof;                                                       \
    static constexpr int nb = generated::NS::kNumBaseParameters;                                        \
    static constexpr int nnz = generated::NS::kNumPieceEntries;                                         \
    using V = double[n];                                                                                \
    static void momentum(const V& q, const V& qd, double (&o)[n]) { generated::NS::momentum(q, qd, o); } \
    static void ctqd(const V& q, const V& qd, double (&o)[n]) { generated::NS::coriolis_transpose_qd(q, qd, o); } \
    static void gravity(const V& q, double (&o)[n]) { generated::NS::gravity(q, o); }                   \
    static void observer(const V& q, const V& qd, double (&o)[3 * n]) { generated::NS::observer_terms(q, qd, o); } \
    static void mass(const V& q, double (&o)[n * n]) { generated::NS::mass_matrix(q, o); }              \
    static void coriolis(const V& q, const V& qd, double (&o)[n * n]) { generated::NS::coriolis_matrix(q, qd, o); } \
    static void tau(const V& q, const V& qd, const V& qdd, double (&o)[n]) {                            \
      generated::NS::inverse_dynamics(q, qd, qdd, o);                                                   \
    }                                                                                                   \
    static void yb(const V& q, const V& qd, const V& qdd, double (&o)[n * nb]) {                        \
      generated::NS::base_regressor(q, qd, qdd, o);                                                     \
    }                                                                                                   \
    static void pieces(const V& q, double (&o)[nnz]) { generated::NS::regressor_pieces(q, o); }         \
    static void yct(const V& q, const V& qd, double (&o)[n * nb]) { generated::NS::coriolis_transpose_regressor(q, qd, o); } \
    static constexpr const auto& theta_b = generated::NS::kBaseParameters;                              \
    static constexpr const auto& entries = generated::NS::kPieceEntries;                                \
    static constexpr const auto& factors = generated::NS::kPieceFactors;                                \
    static constexpr const auto& position_min = generated::NS::kPositionMin;                            \
    static constexpr const auto& position_max = generated::NS::kPositionMax;                            \
    static constexpr const auto& velocity_limit = generated::NS::kVelocityLimit;                        \
    static constexpr const auto& acceleration_limit = generated::NS::kAccelerationLimit;                \
    static constexpr const auto& torque_limit = generated::NS::kTorqueLimit;                            \
    static constexpr const auto& coulomb_pos = generated::NS::kCoulombPositive;                         \
    static constexpr const auto& coulomb_neg = generated::NS::kCoulombNegative;                         \
    static constexpr const auto& viscous = generated::NS::kViscous;                                     \
    static constexpr const auto& has_lugre = generated::NS::kHasLuGre;                                  \
    static constexpr const auto& lugre_sigma0 = generated::NS::kLuGreSigma0;                            \
    static constexpr const auto& lugre_sigma1 = generated::NS::kLuGreSigma1;                            \
    static constexpr const auto& lugre_sigma2 = generated::NS::kLuGreSigma2;                            \
    static constexpr const auto& lugre_coulomb = generated::NS::kLuGreCoulomb;                          \
    static constexpr const auto& lugre_stiction = generated::NS::kLuGreStiction;                        \
    static constexpr const auto& lugre_stribeck = generated::NS::kLuGreStribeckVelocity;                \
    static constexpr const auto& has_sigmoid = generated::NS::kHasSigmoid;                              \
    static constexpr const auto& sigmoid_phi1 = generated::NS::kSigmoidPhi1;                            \
    static constexpr const auto& sigmoid_phi2 = generated::NS::kSigmoidPhi2;                            \
    static constexpr const auto& sigmoid_phi3 = generated::NS::kSigmoidPhi3;                            \
  };
TAUGUARD_GENERATED_API(lwr4, true)
TAUGUARD_GENERATED_API(lwr4_zero_pattern, true)
TAUGUARD_GENERATED_API(puma560, true)
TAUGUARD_GENERATED_API(panda, true)

template <class Api>
class GeneratedModel : public ::testing::Test {
 protected:
  static constexpr int n = Api::n;
  using Vec = Eigen::Matrix<double, Api::n, 1>;
  static robot::RobotDescription robot() { return test::shipped_robot(Api::name); }

  struct State {
    double q[n], qd[n], qdd[n];
    Eigen::VectorXd Q() const { return Eigen::Map<const Eigen::VectorXd>(q, n); }
    Eigen::VectorXd Qd() const { return Eigen::Map<const Eigen::VectorXd>(qd, n); }
    Eigen::VectorXd Qdd() const { return Eigen::Map<const Eigen::VectorXd>(qdd, n); }
  };
  static std::vector<State> states(int count, unsigned seed) {
    const auto r = robot();
    std::mt19937_64 rng(seed);
    std::vector<State> out(static_cast<std::size_t>(count));
    for (auto& s : out) {
      for (int i = 0; i < n; ++i) {
        const auto& l = r.joints[static_cast<std::size_t>(i)].limits;
        s.q[i] = std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng);
        s.qd[i] = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
        s.qdd[i] = std::uniform_real_distribution<double>(-l.acceleration, l.acceleration)(rng);
      }
    }
    return out;
  }
  template <int N>
  static Eigen::VectorXd vec(const double (&a)[N]) {
    return Eigen::Map<const Eigen::VectorXd>(a, N);
  }
  template <int N>
  static Eigen::MatrixXd mat(const double (&a)[N], int rows) {
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(a, rows, N / rows);
  }
};

using Apis = ::testing::Types<lwr4_api, lwr4_zero_pattern_api, puma560_api, panda_api>;
TYPED_TEST_SUITE(GeneratedModel, Apis);

constexpr double kTol = 1e-9;

}  // namespace

// The firmware's compile-time limits and friction are the loaded description's, exactly.
TYPED_TEST(GeneratedModel, LimitsAndFrictionConstantsAreTheDescriptions) {
  const auto r = TestFixture::robot();
  ASSERT_EQ(r.dof(), TypeParam::n);
  static_assert(sizeof(TypeParam::position_min) / sizeof(double) == TypeParam::n);
  int lugre_joints = 0, sigmoid_joints = 0;
  for (int i = 0; i < TypeParam::n; ++i) {
    const auto& j = r.joints[static_cast<std::size_t>(i)];
    EXPECT_EQ(TypeParam::position_min[i], j.limits.position_min) << i;
    EXPECT_EQ(TypeParam::position_max[i], j.limits.position_max) << i;
    EXPECT_EQ(TypeParam::velocity_limit[i], j.limits.velocity) << i;
    EXPECT_EQ(TypeParam::acceleration_limit[i], j.limits.acceleration) << i;
    EXPECT_EQ(TypeParam::torque_limit[i], j.limits.torque) << i;
    EXPECT_EQ(TypeParam::coulomb_pos[i], j.friction.coulomb_pos) << i;
    EXPECT_EQ(TypeParam::coulomb_neg[i], j.friction.coulomb_neg) << i;
    EXPECT_EQ(TypeParam::viscous[i], j.friction.viscous) << i;
    EXPECT_EQ(TypeParam::has_lugre[i], j.friction.lugre.has_value()) << i;
    const robot::LuGre l = j.friction.lugre.value_or(robot::LuGre{});  // zeros where absent
    lugre_joints += j.friction.lugre.has_value();
    EXPECT_EQ(TypeParam::lugre_sigma0[i], l.sigma0) << i;
    EXPECT_EQ(TypeParam::lugre_sigma1[i], l.sigma1) << i;
    EXPECT_EQ(TypeParam::lugre_sigma2[i], l.sigma2) << i;
    EXPECT_EQ(TypeParam::lugre_coulomb[i], l.coulomb) << i;
    EXPECT_EQ(TypeParam::lugre_stiction[i], l.stiction) << i;
    EXPECT_EQ(TypeParam::lugre_stribeck[i], l.stribeck_velocity) << i;
    EXPECT_EQ(TypeParam::has_sigmoid[i], j.friction.sigmoid.has_value()) << i;
    const robot::Sigmoid sg = j.friction.sigmoid.value_or(robot::Sigmoid{});
    sigmoid_joints += j.friction.sigmoid.has_value();
    EXPECT_EQ(TypeParam::sigmoid_phi1[i], sg.phi1) << i;
    EXPECT_EQ(TypeParam::sigmoid_phi2[i], sg.phi2) << i;
    EXPECT_EQ(TypeParam::sigmoid_phi3[i], sg.phi3) << i;
    EXPECT_LT(TypeParam::position_min[i], TypeParam::position_max[i]) << i;
    EXPECT_GT(TypeParam::torque_limit[i], 0.0) << i;
  }
  // The PUMA's description gives LuGre on its first three joints; the LWR's none.
  EXPECT_EQ(lugre_joints, std::string(TypeParam::name) == "puma560" ? 3 : 0);
  // Gaz et al.'s sigmoid on every joint of the Panda, on no shipped robot's.
  EXPECT_EQ(sigmoid_joints, std::string(TypeParam::name) == "panda" ? 7 : 0);
}

TYPED_TEST(GeneratedModel, AgreesWithKdl) {
  using A = TypeParam;
  constexpr int n = A::n;
  const test::KdlReference kdl(test::without_known_zeros(this->robot()));
  for (const auto& s : this->states(50, 11)) {
    double p[n], ctqd[n], g[n], M[n * n], C[n * n], tau[n];
    A::momentum(s.q, s.qd, p);
    A::ctqd(s.q, s.qd, ctqd);
    A::gravity(s.q, g);
    A::mass(s.q, M);
    A::coriolis(s.q, s.qd, C);
    A::tau(s.q, s.qd, s.qdd, tau);
    const Eigen::MatrixXd Mk = kdl.mass_matrix(s.Q());
    EXPECT_LT(test::relative_error(this->mat(M, n), Mk, 1e-12), kTol);
    EXPECT_LT(test::relative_error(this->vec(p), Mk * s.Qd(), 1e-12), kTol);
    EXPECT_LT(test::relative_error(this->vec(g), kdl.gravity(s.Q()), 1e-12), kTol);
    EXPECT_LT(test::relative_error(this->mat(C, n) * s.Qd(), kdl.coriolis(s.Q(), s.Qd()), 1e-12), kTol);
    EXPECT_LT(test::relative_error(this->vec(ctqd), this->mat(C, n).transpose() * s.Qd(), 1e-12), kTol);
    EXPECT_LT(test::relative_error(this->vec(tau), kdl.inverse_dynamics(s.Q(), s.Qd(), s.Qdd()), 1e-12), kTol);
    double Yct[n * A::nb];
    A::yct(s.q, s.qd, Yct);
    const Eigen::VectorXd theta_b = Eigen::Map<const Eigen::VectorXd>(A::theta_b, A::nb);
    EXPECT_LT(test::relative_error(this->mat(Yct, n) * theta_b, this->vec(ctqd), 1e-12), kTol);
    double terms[3 * n];
    A::observer(s.q, s.qd, terms);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(terms[i], p[i]);  // the same graph nodes, so the same rounding
      EXPECT_EQ(terms[n + i], ctqd[i]);
      EXPECT_EQ(terms[2 * n + i], g[i]);
    }
  }
}

TYPED_TEST(GeneratedModel, BaseRegressorAndPiecesReproduceTau) {
  using A = TypeParam;
  constexpr int n = A::n;
  const Eigen::VectorXd theta_b = Eigen::Map<const Eigen::VectorXd>(A::theta_b, A::nb);
  for (const auto& s : this->states(50, 12)) {
    double Y[n * A::nb], tau[n], pieces[A::nnz];
    A::yb(s.q, s.qd, s.qdd, Y);
    A::tau(s.q, s.qd, s.qdd, tau);
    A::pieces(s.q, pieces);
    const Eigen::MatrixXd Yb = this->mat(Y, n);
    EXPECT_LT(test::relative_error(Yb * theta_b, this->vec(tau), 1e-12), kTol);
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n, A::nb);
    for (int e = 0; e < A::nnz; ++e) {
      const auto& pe = A::entries[e];
      const auto& f = A::factors[pe.piece];
      const double Q = f.kind == 0 ? s.qdd[f.i] : f.kind == 1 ? s.qd[f.i] * s.qd[f.j] : f.kind == 2 ? s.qd[f.i] * s.qd[f.i] : 1.0;
      sum(pe.row, pe.col) += pieces[e] * Q;
    }
    EXPECT_LT(test::relative_error(sum, Yb, 1e-12), kTol);
  }
}

TYPED_TEST(GeneratedModel, MatchesTheGraphItWasPrintedFrom) {
  using A = TypeParam;
  constexpr int n = A::n;
  const auto model = dynamics::derive(this->robot());
  test::ModelEval e(model);
  ASSERT_EQ(static_cast<int>(model.base.independent.size()), A::nb);
  ASSERT_EQ(static_cast<int>(model.piece_entries.size()), A::nnz);
  for (const auto& s : this->states(10, 13)) {
    double p[n], pieces[A::nnz];
    A::momentum(s.q, s.qd, p);
    A::pieces(s.q, pieces);
    EXPECT_LT(test::relative_error(this->vec(p), e("momentum", s.Q(), s.Qd()), 1e-12), 1e-13);
    EXPECT_LT(test::relative_error(this->vec(pieces), e("regressor_pieces", s.Q()), 1e-12), 1e-13);
  }
}

TYPED_TEST(GeneratedModel, HasNoNearZeroConstants) {
  // Exact folding: a 90-degree twist must leave 0 and 1, never 6e-17, in the code.
  std::ifstream in(test::generated_robot_path(std::string(TypeParam::name) + "/" + TypeParam::name +
                                     "_model.cpp"));
  std::stringstream ss;
  ss << in.rdbuf();
  // model_band (printed last) is left out: its constants are products of the band file's
  // bounds with the base parameters (B_Q B_theta, 4.8e-5 * 2 % * theta_b for the cross
  // term), legitimately below 1e-14 for a tiny identified parameter; they come from no
  // twist and are checked against eq. 3.36 in test_generated_band.cpp.
  std::string code = ss.str();
  const auto band = code.find("void model_band(");
  ASSERT_EQ(band != std::string::npos, TypeParam::has_band);
  if (TypeParam::has_band) code.resize(band);
  ASSERT_GT(code.size(), 1000u);
  const std::regex literal(R"(\b\d+\.\d*(e-?\d+)?\b)");
  int checked = 0;
  for (auto it = std::sregex_iterator(code.begin(), code.end(), literal); it != std::sregex_iterator(); ++it) {
    const double v = std::stod(it->str());
    ++checked;
    EXPECT_FALSE(v != 0.0 && v < 1e-14) << "suspicious constant " << it->str();
  }
  EXPECT_GT(checked, 10);
}

TEST(GeneratedModel, LwrWithZeroPatternHas25BaseParameters) {
  EXPECT_EQ(generated::lwr4_zero_pattern::kNumBaseParameters, 25);
  EXPECT_EQ(generated::lwr4_zero_pattern::kNumPieces, 36);
}
