// The compiled model-based threshold model_band of the shipped robots against eq. 3.36
// transcribed directly from the other generated functions (the pieces Y_k, the base
// regressor, theta_b) and the robot's band file read by the loader; and the plan
// interpreter bit for bit against the compiled model_band_fx.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/dynamics/model_band.hpp"
#include "tauguard/codegen/emit/fixed_model_files.hpp"
#include "tauguard/codegen/fixed/fixed_eval.hpp"
#include "lwr4/lwr4_model.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model.hpp"
#include "puma560/puma560_model.hpp"
#include "puma560/puma560_model_fx.hpp"
#include "tauguard/formats/robot/model_band.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

#define TAUGUARD_BAND_API(NS)                                                                                   \
  struct NS##_band_api {                                                                                        \
    static constexpr const char* name = #NS;                                                                    \
    static constexpr int n = generated::NS::kDof;                                                               \
    static constexpr int nb = generated::NS::kNumBaseParameters;                                                \
    static constexpr int l = generated::NS::kNumPieces;                                                         \
    static constexpr int nnz = generated::NS::kNumPieceEntries;                                                 \
    using V = double[n];                                                                                        \
    static void band(const V& q, const V& qd, const V& qdd, double (&o)[n]) { generated::NS::model_band(q, qd, qdd, o); } \
    static void pieces(const V& q, double (&o)[nnz]) { generated::NS::regressor_pieces(q, o); }                 \
    static void yb(const V& q, const V& qd, const V& qdd, double (&o)[n * nb]) {                                \
      generated::NS::base_regressor(q, qd, qdd, o);                                                             \
    }                                                                                                           \
    static constexpr const auto& theta_b = generated::NS::kBaseParameters;                                      \
    static constexpr const auto& entries = generated::NS::kPieceEntries;                                        \
    static constexpr const auto& folded_bq = generated::NS::kModelBandBQ;                                       \
    static constexpr const auto& folded_btheta = generated::NS::kModelBandBTheta;                               \
    static constexpr bool cross_is_bound = generated::NS::kModelBandCrossTermIsBound;                           \
    static constexpr const auto& cross_bound = generated::NS::kModelBandCrossTermBound;                         \
    static constexpr bool velocity_is_bound = generated::NS::kModelBandVelocityTermIsBound;                     \
    static constexpr const auto& velocity_bound = generated::NS::kModelBandVelocityTermBound;                   \
  };
TAUGUARD_BAND_API(lwr4)
TAUGUARD_BAND_API(lwr4_zero_pattern)
TAUGUARD_BAND_API(puma560)

template <class Api>
class GeneratedBand : public ::testing::Test {
 protected:
  static constexpr int n = Api::n, nb = Api::nb, l = Api::l;

  void SetUp() override {
    robot_ = test::shipped_robot(Api::name);
    const auto band = robot::load_model_band(test::source_path(std::string("robots/") + Api::name + "_model_band.yaml"),
                                             robot_, nb);
    bq_ = band.b_q();
    Eigen::VectorXd theta(nb);
    for (int p = 0; p < nb; ++p) theta(p) = Api::theta_b[p];
    btheta_ = band.b_theta(theta);
  }

  // Eq. 3.36 without its constant terms, written out from its definition, term by term:
  // t1 (error of Q) split into its qdd part t1a and its velocity part t1v (the k of
  // qd_i qd_j and qd_i^2), t2 (the cross term), t3 (error of theta), per joint. Everything
  // from the pieces Y_k, as the thesis writes it (the generated code reads M for t1a).
  struct Terms {
    std::vector<double> t1a, t1v, t2, t3;
    double exact(int j) const {
      const std::size_t u = static_cast<std::size_t>(j);
      return t1a[u] + t1v[u] + t2[u] + t3[u];
    }
  };
  // What model_band computes: the velocity part and the cross term exact, or replaced by
  // the header's constants.
  std::vector<double> direct(const double (&q)[n], const double (&qd)[n], const double (&qdd)[n]) const {
    const Terms t = terms(q, qd, qdd);
    std::vector<double> out(n);
    for (int j = 0; j < n; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      out[u] = t.t1a[u] + (Api::velocity_is_bound ? Api::velocity_bound[j] : t.t1v[u]) +
               (Api::cross_is_bound ? Api::cross_bound[j] : t.t2[u]) + t.t3[u];
    }
    return out;
  }
  // The gaps the two constants add over the exact band at this state (0 when exact).
  double velocity_gap(const Terms& t, int j) const {
    return Api::velocity_is_bound ? Api::velocity_bound[j] - t.t1v[static_cast<std::size_t>(j)] : 0.0;
  }
  double cross_gap(const Terms& t, int j) const {
    return Api::cross_is_bound ? Api::cross_bound[j] - t.t2[static_cast<std::size_t>(j)] : 0.0;
  }
  Terms terms(const double (&q)[n], const double (&qd)[n], const double (&qdd)[n]) const {
    double pe[Api::nnz], yb[n * nb];
    Api::pieces(q, pe);
    Api::yb(q, qd, qdd, yb);
    std::vector<double> Y(static_cast<std::size_t>(l * n * nb), 0.0);  // Y[k][j][p], dense
    for (int e = 0; e < Api::nnz; ++e) {
      const auto& en = Api::entries[e];
      Y[(static_cast<std::size_t>(en.piece) * n + en.row) * nb + en.col] = pe[e];
    }
    auto y = [&](int k, int j, int p) { return Y[(static_cast<std::size_t>(k) * n + static_cast<std::size_t>(j)) * nb + static_cast<std::size_t>(p)]; };
    Terms out{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
    for (int j = 0; j < n; ++j) {
      double t1a = 0, t1v = 0, t2 = 0, t3 = 0;
      for (int k = 0; k < l; ++k) {
        double row = 0;
        for (int p = 0; p < nb; ++p) row += y(k, j, p) * Api::theta_b[p];
        (k < n ? t1a : t1v) += std::abs(row) * bq_[static_cast<std::size_t>(k)];  // Q = [qdd; products; squares; 1]
      }
      for (int p = 0; p < nb; ++p) {
        for (int k = 0; k < l; ++k) t2 += std::abs(y(k, j, p)) * bq_[static_cast<std::size_t>(k)] * btheta_[static_cast<std::size_t>(p)];
      }
      for (int p = 0; p < nb; ++p) t3 += std::abs(yb[j * nb + p]) * btheta_[static_cast<std::size_t>(p)];
      out.t1a[static_cast<std::size_t>(j)] = t1a;
      out.t1v[static_cast<std::size_t>(j)] = t1v;
      out.t2[static_cast<std::size_t>(j)] = t2;
      out.t3[static_cast<std::size_t>(j)] = t3;
    }
    return out;
  }

  // A state uniform in the declared ranges; with `corner` >= 0, q at the corner of the
  // position box whose bit i selects joint i's upper limit.
  void draw(std::mt19937_64& rng, double (&q)[n], double (&qd)[n], double (&qdd)[n], long corner = -1) const {
    for (int i = 0; i < n; ++i) {
      const auto& lim = this->robot_.joints[static_cast<std::size_t>(i)].limits;
      q[i] = std::uniform_real_distribution<double>(lim.position_min, lim.position_max)(rng);
      if (corner >= 0) q[i] = (corner >> i) & 1 ? lim.position_max : lim.position_min;
      qd[i] = std::uniform_real_distribution<double>(-lim.velocity, lim.velocity)(rng);
      qdd[i] = std::uniform_real_distribution<double>(-lim.acceleration, lim.acceleration)(rng);
    }
  }

  robot::RobotDescription robot_;
  std::vector<double> bq_, btheta_;
};

using Apis = ::testing::Types<lwr4_band_api, lwr4_zero_pattern_band_api, puma560_band_api>;
TYPED_TEST_SUITE(GeneratedBand, Apis);

}  // namespace

TYPED_TEST(GeneratedBand, FoldedBoundsAreTheBandFilesValues) {
  ASSERT_EQ(this->bq_.size(), static_cast<std::size_t>(TypeParam::l));
  for (int k = 0; k < TypeParam::l; ++k) EXPECT_EQ(TypeParam::folded_bq[k], this->bq_[static_cast<std::size_t>(k)]) << k;
  for (int p = 0; p < TypeParam::nb; ++p) EXPECT_EQ(TypeParam::folded_btheta[p], this->btheta_[static_cast<std::size_t>(p)]) << p;
}

TYPED_TEST(GeneratedBand, EqualsEq336WrittenOutAndIsNeverNegative) {
  constexpr int n = TypeParam::n;
  std::mt19937_64 rng(36);
  double worst = 0;
  for (int s = 0; s < 1000; ++s) {
    double q[n], qd[n], qdd[n];
    for (int i = 0; i < n; ++i) {
      const auto& lim = this->robot_.joints[static_cast<std::size_t>(i)].limits;
      q[i] = std::uniform_real_distribution<double>(lim.position_min, lim.position_max)(rng);
      qd[i] = std::uniform_real_distribution<double>(-lim.velocity, lim.velocity)(rng);
      qdd[i] = std::uniform_real_distribution<double>(-lim.acceleration, lim.acceleration)(rng);
    }
    double got[n];
    TypeParam::band(q, qd, qdd, got);
    const auto want = this->direct(q, qd, qdd);
    for (int j = 0; j < n; ++j) {
      ASSERT_GT(want[static_cast<std::size_t>(j)], 0.0) << "joint " << j;
      ASSERT_GE(got[j], 0.0) << "joint " << j;
      const double rel = std::abs(got[j] - want[static_cast<std::size_t>(j)]) / want[static_cast<std::size_t>(j)];
      worst = std::max(worst, rel);
      ASSERT_LE(rel, 1e-9) << "joint " << j << " state " << s << ": " << got[j] << " vs " << want[static_cast<std::size_t>(j)];
    }
  }
  ::testing::Test::RecordProperty("worst_relative_difference", std::to_string(worst));
}

// cross_term: bound (the shipped files): B_c with the constant C_j is never below B_c
// with the exact cross term, and exceeds it by exactly C_j - cross term, at 10^4 random
// states and at every corner of the position box. The looseness is recorded (and printed)
// for docs/model-derivation.md.
TYPED_TEST(GeneratedBand, BoundCrossTermIsAboveTheExactOneByConstantMinusCrossTerm) {
  constexpr int n = TypeParam::n;
  ASSERT_TRUE(TypeParam::cross_is_bound) << "the shipped band files say cross_term: bound";
  std::mt19937_64 rng(335);
  double max_gap = 0, sum_gap = 0, max_rel = 0, sum_rel = 0, min_margin = INFINITY;
  long count = 0;
  const long corners = 1L << n;
  for (long s = 0; s < 10000 + corners; ++s) {
    double q[n], qd[n], qdd[n];
    this->draw(rng, q, qd, qdd, s < 10000 ? -1 : s - 10000);
    double got[n];
    TypeParam::band(q, qd, qdd, got);
    const auto t = this->terms(q, qd, qdd);
    for (int j = 0; j < n; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      const double exact = t.exact(j);
      const double c = TypeParam::cross_bound[j];
      ASSERT_GE(c, t.t2[u]) << "joint " << j << " state " << s << ": C_j below the cross term";
      ASSERT_GE(got[j], exact) << "joint " << j << " state " << s;
      // The velocity part's constant adds its own gap (its test below).
      ASSERT_NEAR(got[j] - exact - this->velocity_gap(t, j), c - t.t2[u], 1e-9) << "joint " << j << " state " << s;
      min_margin = std::min(min_margin, c - t.t2[u]);
      if (s < 10000) {
        const double gap = c - t.t2[u];
        max_gap = std::max(max_gap, gap);
        sum_gap += gap;
        max_rel = std::max(max_rel, gap / got[j]);
        sum_rel += gap / got[j];
        ++count;
      }
    }
  }
  double cmax = 0;
  for (int j = 0; j < n; ++j) cmax = std::max(cmax, TypeParam::cross_bound[j]);
  std::printf("[ looseness ] %s: C_j - cross term over 10^4 states x %d joints: max %.4g N m, mean %.4g N m; "
              "relative to B_c: max %.3g %%, mean %.3g %%; largest C_j %.4g N m; smallest margin (corners too) %.3g N m\n",
              TypeParam::name, n, max_gap, sum_gap / static_cast<double>(count), 100 * max_rel,
              100 * sum_rel / static_cast<double>(count), cmax, min_margin);
  ::testing::Test::RecordProperty("max_gap_Nm", std::to_string(max_gap));
  ::testing::Test::RecordProperty("max_relative_gap", std::to_string(max_rel));
}

// velocity_terms: bound (the shipped files): the same for the velocity part of the first
// sum, V_j against sum over k = qd_i qd_j, qd_i^2 of |Y_kj theta_b| B_Q[k] from the pieces.
// The looseness is printed for docs/model-derivation.md, alone and with the cross term's.
TYPED_TEST(GeneratedBand, BoundVelocityTermsAreAboveTheExactOnesByConstantMinusVelocityPart) {
  constexpr int n = TypeParam::n;
  ASSERT_TRUE(TypeParam::velocity_is_bound) << "the shipped band files say velocity_terms: bound";
  std::mt19937_64 rng(336);
  double max_gap = 0, sum_gap = 0, max_rel = 0, sum_rel = 0, min_margin = INFINITY, max_both_rel = 0, sum_both_rel = 0;
  long count = 0;
  const long corners = 1L << n;
  for (long s = 0; s < 10000 + corners; ++s) {
    double q[n], qd[n], qdd[n];
    this->draw(rng, q, qd, qdd, s < 10000 ? -1 : s - 10000);
    double got[n];
    TypeParam::band(q, qd, qdd, got);
    const auto t = this->terms(q, qd, qdd);
    for (int j = 0; j < n; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      const double exact = t.exact(j);
      const double v = TypeParam::velocity_bound[j];
      ASSERT_GE(v, t.t1v[u]) << "joint " << j << " state " << s << ": V_j below the velocity part";
      ASSERT_GE(got[j], exact) << "joint " << j << " state " << s;
      ASSERT_NEAR(got[j] - exact - this->cross_gap(t, j), v - t.t1v[u], 1e-9) << "joint " << j << " state " << s;
      min_margin = std::min(min_margin, v - t.t1v[u]);
      if (s < 10000) {
        const double gap = v - t.t1v[u];
        max_gap = std::max(max_gap, gap);
        sum_gap += gap;
        max_rel = std::max(max_rel, gap / got[j]);
        sum_rel += gap / got[j];
        const double both = (got[j] - exact) / got[j];
        max_both_rel = std::max(max_both_rel, both);
        sum_both_rel += both;
        ++count;
      }
    }
  }
  double vmax = 0;
  for (int j = 0; j < n; ++j) vmax = std::max(vmax, TypeParam::velocity_bound[j]);
  std::printf("[ looseness ] %s: V_j - velocity part over 10^4 states x %d joints: max %.4g N m, mean %.4g N m; "
              "relative to B_c: max %.3g %%, mean %.3g %%; largest V_j %.4g N m; smallest margin (corners too) %.3g N m; "
              "both constants relative to B_c: max %.3g %%, mean %.3g %%\n",
              TypeParam::name, n, max_gap, sum_gap / static_cast<double>(count), 100 * max_rel,
              100 * sum_rel / static_cast<double>(count), vmax, min_margin, 100 * max_both_rel,
              100 * sum_both_rel / static_cast<double>(count));
  ::testing::Test::RecordProperty("max_gap_Nm", std::to_string(max_gap));
  ::testing::Test::RecordProperty("max_relative_gap", std::to_string(max_rel));
}

TEST(GeneratedBandFixed, InterpreterIsBitExactWithTheCompiledCode) {
  namespace G = generated::puma560;
  const auto robot = test::shipped_robot("puma560");
  auto m = dynamics::derive(robot);
  dynamics::add_model_band(m, robot::load_model_band(test::source_path("robots/puma560_model_band.yaml"), robot,
                                                     m.base.independent.size()));
  const auto& f = m.function("model_band");
  const auto declared = emit::declared_input_ranges(robot);
  std::map<int, int> input_frac;
  for (int v = 6; v < 18; ++v) input_frac[v] = fixed::frac_for(declared[static_cast<std::size_t>(v)].magnitude());
  const auto plan = fixed::plan_fixed(*m.graph, f.outputs, emit::fixed_input_ranges(robot), input_frac);
  fixed::FixedEvaluator ev(*m.graph, plan, f.outputs, declared, 6);
  std::mt19937_64 rng(9);
  for (int s = 0; s < 100; ++s) {
    std::int32_t q[6], qd[6], qdd[6];
    std::vector<std::int32_t> raw(18);
    for (int i = 0; i < 6; ++i) {
      const auto& lim = robot.joints[static_cast<std::size_t>(i)].limits;
      auto u = [&](double lo, double hi, int frac) {
        return static_cast<std::int32_t>(std::llround(std::ldexp(std::uniform_real_distribution<double>(lo, hi)(rng), frac)));
      };
      raw[static_cast<std::size_t>(i)] = q[i] = u(lim.position_min, lim.position_max, G::kAngleFrac);
      raw[static_cast<std::size_t>(6 + i)] = qd[i] = u(-lim.velocity, lim.velocity, G::kQdFrac[i]);
      raw[static_cast<std::size_t>(12 + i)] = qdd[i] = u(-lim.acceleration, lim.acceleration, G::kQddFrac[i]);
    }
    fx::Status st_c, st_i;
    std::int32_t out[6];
    G::model_band_fx(q, qd, qdd, out, st_c);
    const auto v = ev.run(raw, st_i);
    for (int j = 0; j < 6; ++j) {
      ASSERT_EQ(v[static_cast<std::size_t>(j)], out[j]) << "joint " << j;
      ASSERT_EQ(ev.output_frac(static_cast<std::size_t>(j)), static_cast<int>(G::k_model_band_frac[j]));
      ASSERT_GE(out[j], 0);
    }
    ASSERT_FALSE(st_c.saturated);
    ASSERT_FALSE(st_i.saturated);
  }
}
