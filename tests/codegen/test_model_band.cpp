// The model band: loading and validating tauguard-model-band-1 files, and the graph of
// B_c (eq. 3.36) built from them, through the interpreter (the compiled code is tested in
// test_generated_band.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/dynamics/model_band.hpp"
#include "tauguard/codegen/emit/cpp_function.hpp"
#include "tauguard/codegen/expr/evaluate.hpp"
#include "tauguard/formats/robot/model_band.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

// A valid band for the PUMA (6 joints, 15 pairs); tests replace one line of it.
const std::string kPumaBand = R"(format: tauguard-model-band-1
robot: puma560
B_Q:
  qdd: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
  qd_products: 1.0e-5
  qd_squares: [1, 2, 3, 4, 5, 6]
B_theta:
  relative: 0.05
source: "test"
)";

const robot::RobotDescription& puma() {
  static const robot::RobotDescription r = test::shipped_robot("puma560");
  return r;
}

robot::ModelBand load(const std::string& text, std::size_t np = 40) {
  return robot::load_model_band_string(text, "band_test.yaml", puma(), np);
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kPumaBand;
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("test text has no '" + from + "'");
  return s.replace(at, from.size(), to);
}

// The loader's message for `text`, which must be rejected.
std::string error_of(const std::string& text, std::size_t np = 40) {
  try {
    (void)load(text, np);
  } catch (const robot::DescriptionError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

void expect_names(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

}  // namespace

TEST(ModelBandFile, ReadsScalarsAndListsIntoBQInQsOrder) {
  const auto b = load(kPumaBand);
  const auto bq = b.b_q();
  ASSERT_EQ(bq.size(), 28u);  // (36 + 18 + 2) / 2
  EXPECT_EQ(bq[0], 0.1);
  EXPECT_EQ(bq[5], 0.6);
  for (int k = 6; k < 21; ++k) EXPECT_EQ(bq[static_cast<std::size_t>(k)], 1.0e-5) << k;
  EXPECT_EQ(bq[21], 1.0);
  EXPECT_EQ(bq[26], 6.0);
  EXPECT_EQ(bq[27], 0.0);  // the constant 1 of Q
  Eigen::VectorXd theta(3);
  theta << 2.0, -4.0, 0.0;
  const auto bt = b.b_theta(theta);
  EXPECT_DOUBLE_EQ(bt[0], 0.1);
  EXPECT_DOUBLE_EQ(bt[1], 0.2);  // |theta|: a negative parameter has a positive bound
  EXPECT_EQ(bt[2], 0.0);
}

TEST(ModelBandFile, AbsoluteBThetaIsTakenAsGiven) {
  const auto b = load(replaced("  relative: 0.05", "  absolute: [1, 2, 3]"), 3);
  Eigen::VectorXd theta(3);
  theta << 10, 20, 30;
  EXPECT_EQ(b.b_theta(theta), (std::vector<double>{1, 2, 3}));
  Eigen::VectorXd other(4);
  other.setOnes();
  EXPECT_THROW((void)b.b_theta(other), robot::DescriptionError);
}

TEST(ModelBandFile, ShippedFilesLoadWithTheThesisValues) {
  for (const std::string name : {"lwr4", "lwr4_zero_pattern", "puma560", "puma560_shaft"}) {
    const auto r = test::shipped_robot(name);
    const auto m = dynamics::derive(r);
    const auto b = robot::load_model_band(test::source_path("robots/" + name + "_model_band.yaml"), r,
                                          m.base.independent.size());
    EXPECT_EQ(b.robot, name);
    const auto bq = b.b_q();
    EXPECT_EQ(bq.size(), m.piece_factors.size());
    EXPECT_EQ(bq[0], 0.37725) << name;  // Table 3.1, joint 1, largest of the trajectories
    EXPECT_EQ(bq.back(), 0.0);
    EXPECT_TRUE(b.theta_is_relative);
    EXPECT_EQ(b.theta_relative, name.starts_with("puma560") ? 0.15 : 0.02) << name;  // eq. 3.40; thesis 5.4
    EXPECT_FALSE(b.source.empty());
  }
}

TEST(ModelBandFile, CrossTermIsExactOrBoundAndBoundByDefault) {
  EXPECT_EQ(load(kPumaBand).cross_term, robot::ModelBand::CrossTerm::bound);  // key absent
  EXPECT_EQ(load(kPumaBand + "cross_term: exact\n").cross_term, robot::ModelBand::CrossTerm::exact);
  EXPECT_EQ(load(kPumaBand + "cross_term: bound\n").cross_term, robot::ModelBand::CrossTerm::bound);
  expect_names(error_of(kPumaBand + "cross_term: approximate\n"),
               {"band_test.yaml:10", "cross_term", "'approximate'", "'exact' or 'bound'"});
  expect_names(error_of(kPumaBand + "cross_term: Exact\n"), {"band_test.yaml", "cross_term", "'Exact'"});
  expect_names(error_of(kPumaBand + "cross_term: [exact]\n"), {"band_test.yaml", "cross_term", "'exact' or 'bound'"});
  expect_names(error_of(kPumaBand + "cross_term:\n"), {"band_test.yaml", "cross_term"});
  for (const std::string name : {"lwr4", "lwr4_zero_pattern", "puma560", "puma560_shaft"}) {
    const auto r = test::shipped_robot(name);
    const auto b = robot::load_model_band(test::source_path("robots/" + name + "_model_band.yaml"), r, 1000);
    EXPECT_EQ(b.cross_term, robot::ModelBand::CrossTerm::bound) << name;
  }
}

TEST(ModelBandFile, VelocityTermsAreExactOrBoundAndBoundByDefault) {
  EXPECT_EQ(load(kPumaBand).velocity_terms, robot::ModelBand::VelocityTerms::bound);  // key absent
  EXPECT_EQ(load(kPumaBand + "velocity_terms: exact\n").velocity_terms, robot::ModelBand::VelocityTerms::exact);
  EXPECT_EQ(load(kPumaBand + "velocity_terms: bound\n").velocity_terms, robot::ModelBand::VelocityTerms::bound);
  // Independent of cross_term.
  const auto mixed = load(kPumaBand + "velocity_terms: exact\ncross_term: bound\n");
  EXPECT_EQ(mixed.velocity_terms, robot::ModelBand::VelocityTerms::exact);
  EXPECT_EQ(mixed.cross_term, robot::ModelBand::CrossTerm::bound);
  expect_names(error_of(kPumaBand + "velocity_terms: approximate\n"),
               {"band_test.yaml:10", "velocity_terms", "'approximate'", "'exact' or 'bound'"});
  expect_names(error_of(kPumaBand + "velocity_terms: Bound\n"), {"band_test.yaml", "velocity_terms", "'Bound'"});
  expect_names(error_of(kPumaBand + "velocity_terms: [bound]\n"), {"band_test.yaml", "velocity_terms", "'exact' or 'bound'"});
  expect_names(error_of(kPumaBand + "velocity_terms: {a: 1}\n"), {"band_test.yaml", "velocity_terms"});
  expect_names(error_of(kPumaBand + "velocity_terms:\n"), {"band_test.yaml", "velocity_terms"});
  expect_names(error_of(kPumaBand + "velocity_term: bound\n"), {"band_test.yaml", "velocity_term"});
  for (const std::string name : {"lwr4", "lwr4_zero_pattern", "puma560", "puma560_shaft"}) {
    const auto r = test::shipped_robot(name);
    const auto b = robot::load_model_band(test::source_path("robots/" + name + "_model_band.yaml"), r, 1000);
    EXPECT_EQ(b.velocity_terms, robot::ModelBand::VelocityTerms::bound) << name;
  }
}

TEST(ModelBandFile, DefaultPathIsBesideAYamlDescription) {
  EXPECT_EQ(robot::default_model_band_path("robots/lwr4.yaml"), "robots/lwr4_model_band.yaml");
  EXPECT_EQ(robot::default_model_band_path("/a/b/x.yaml"), "/a/b/x_model_band.yaml");
  EXPECT_EQ(robot::default_model_band_path("robots/lwr4.urdf"), "");
  EXPECT_EQ(robot::default_model_band_path(".yaml"), "");
}

TEST(ModelBandFile, NegativeBoundsAreRejectedWithFileFieldAndValue) {
  expect_names(error_of(replaced("qdd: [0.1, 0.2, 0.3,", "qdd: [0.1, 0.2, -0.3,")),
               {"band_test.yaml:4", "B_Q.qdd[2]", "-0.3", ">= 0"});
  expect_names(error_of(replaced("qd_products: 1.0e-5", "qd_products: -1.0e-5")), {"band_test.yaml", "B_Q.qd_products", "-1.0e-5"});
  expect_names(error_of(replaced("relative: 0.05", "relative: -0.02")), {"band_test.yaml", "B_theta.relative", "-0.02"});
  expect_names(error_of(replaced("  relative: 0.05", "  absolute: [1, -2, 3]"), 3), {"B_theta.absolute[1]", "-2"});
}

TEST(ModelBandFile, NonFiniteBoundsAreRejected) {
  expect_names(error_of(replaced("qd_products: 1.0e-5", "qd_products: .inf")), {"band_test.yaml", "B_Q.qd_products", ".inf"});
  expect_names(error_of(replaced("relative: 0.05", "relative: .nan")), {"B_theta.relative", ".nan"});
  expect_names(error_of(replaced("qd_squares: [1, 2, 3,", "qd_squares: [1, two, 3,")), {"B_Q.qd_squares[1]", "two"});
}

TEST(ModelBandFile, WrongListLengthsAreRejected) {
  expect_names(error_of(replaced("qdd: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]", "qdd: [0.1, 0.2, 0.3, 0.4, 0.5]")),
               {"band_test.yaml", "B_Q.qdd", "list of 6", "got a list of 5"});
  expect_names(error_of(replaced("qd_products: 1.0e-5", "qd_products: [1, 2, 3]")),
               {"B_Q.qd_products", "list of 15", "got a list of 3"});
  expect_names(error_of(replaced("qd_squares: [1, 2, 3, 4, 5, 6]", "qd_squares: [1, 2, 3, 4, 5, 6, 7]")),
               {"B_Q.qd_squares", "got a list of 7"});
  expect_names(error_of(replaced("  relative: 0.05", "  absolute: [1, 2, 3]"), 40), {"B_theta.absolute", "list of 40", "got a list of 3"});
  expect_names(error_of(replaced("  relative: 0.05", "  absolute: 0.1"), 40), {"B_theta.absolute", "one per base parameter"});
}

TEST(ModelBandFile, RobotNameMustMatch) {
  expect_names(error_of(replaced("robot: puma560", "robot: lwr4")), {"band_test.yaml:2", "robot", "'lwr4'", "'puma560'"});
}

TEST(ModelBandFile, UnknownKeysAndMissingOrDoubleFieldsAreRejected) {
  expect_names(error_of(kPumaBand + "comment: x\n"), {"band_test.yaml", "unknown field 'comment'"});
  expect_names(error_of(replaced("  qd_squares:", "  qdd_squares: 1\n  qd_squares:")), {"B_Q", "unknown field 'qdd_squares'"});
  expect_names(error_of(replaced("  relative: 0.05", "  relativ: 0.05")), {"B_theta", "unknown field 'relativ'"});
  expect_names(error_of(replaced("  relative: 0.05", "  relative: 0.05\n  absolute: [1]")), {"B_theta", "not both"});
  expect_names(error_of(replaced("  qd_products: 1.0e-5\n", "")), {"B_Q", "missing field 'qd_products'"});
  expect_names(error_of(replaced("source: \"test\"\n", "")), {"missing field 'source'"});
  expect_names(error_of(replaced("source: \"test\"", "source: \"\"")), {"source", "where the numbers come from"});
  expect_names(error_of(replaced("format: tauguard-model-band-1", "format: tauguard-model-band-2")),
               {"format", "tauguard-model-band-2"});
  expect_names(error_of("B_Q: [1\n"), {"band_test.yaml", "not valid YAML"});
  EXPECT_THROW((void)robot::load_model_band("/nonexistent/band.yaml", puma(), 40), robot::DescriptionError);
}

// ---- the graph of B_c ----

namespace {

// The cross term sum_p sum_k |Y_kjp| B_Q[k] B_theta[p] per joint straight from the pieces' entries, through the interpreter.
Eigen::VectorXd cross_term(const dynamics::DerivedModel& m, const std::vector<double>& bq, const std::vector<double>& bt,
                           const std::vector<double>& q) {
  expr::Evaluator ev(*m.graph, m.function("regressor_pieces").outputs);
  std::vector<double> in(q);
  in.resize(static_cast<std::size_t>(3 * m.robot.dof()), 0.0);
  const auto y = ev.run(in);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m.robot.dof());
  for (std::size_t e = 0; e < y.size(); ++e) {
    const auto& pe = m.piece_entries[e];
    c(pe.row) += std::abs(y[e]) * bq[static_cast<std::size_t>(pe.piece)] * bt[static_cast<std::size_t>(pe.col)];
  }
  return c;
}

// The velocity part sum over k = qd_i qd_j, qd_i^2 of |sum_p Y_kjp theta_p| B_Q[k] per joint,
// straight from the pieces' entries, through the interpreter.
Eigen::VectorXd velocity_part(const dynamics::DerivedModel& m, const std::vector<double>& bq, const std::vector<double>& q) {
  expr::Evaluator ev(*m.graph, m.function("regressor_pieces").outputs);
  std::vector<double> in(q);
  in.resize(static_cast<std::size_t>(3 * m.robot.dof()), 0.0);
  const auto y = ev.run(in);
  const int n = m.robot.dof();
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m.piece_factors.size()), n);
  for (std::size_t e = 0; e < y.size(); ++e) {
    const auto& pe = m.piece_entries[e];
    rows(pe.piece, pe.row) += y[e] * m.base.values(pe.col);
  }
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < m.piece_factors.size(); ++k) {
    const int kind = m.piece_factors[k].kind;
    if (kind != 1 && kind != 2) continue;
    for (int j = 0; j < n; ++j) v(j) += std::abs(rows(static_cast<Eigen::Index>(k), j)) * bq[k];
  }
  return v;
}

// A state uniform in the declared ranges, or (s >= count) q at corner s - count of the box.
std::vector<double> state(const robot::RobotDescription& r, std::mt19937_64& rng, int s, int count) {
  const int n = r.dof();
  std::vector<double> x(static_cast<std::size_t>(3 * n));
  for (int i = 0; i < n; ++i) {
    const auto& l = r.joints[static_cast<std::size_t>(i)].limits;
    x[static_cast<std::size_t>(i)] = s < count ? std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng)
                                               : (((s - count) >> i) & 1 ? l.position_max : l.position_min);
    x[static_cast<std::size_t>(n + i)] = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
    x[static_cast<std::size_t>(2 * n + i)] = std::uniform_real_distribution<double>(-l.acceleration, l.acceleration)(rng);
  }
  return x;
}

}  // namespace

TEST(ModelBandGraph, DoublingEveryBoundDoublesBcExceptTheCrossTermWhichQuadruples) {
  auto m = dynamics::derive(puma());
  const int n = m.robot.dof();
  const auto band = load(kPumaBand, m.base.independent.size());
  const auto bq = band.b_q();
  const auto bt = band.b_theta(m.base.values);
  std::vector<double> bq2 = bq, bt2 = bt;
  for (double& v : bq2) v *= 2;
  for (double& v : bt2) v *= 2;
  const auto once = dynamics::model_band_outputs(m, bq, bt);
  const auto twice = dynamics::model_band_outputs(m, bq2, bt2);
  std::vector<expr::Ex> both = once;
  both.insert(both.end(), twice.begin(), twice.end());
  expr::Evaluator ev(*m.graph, both);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int s = 0; s < 50; ++s) {
    std::vector<double> x(static_cast<std::size_t>(3 * n));
    for (double& v : x) v = u(rng);
    const auto b = ev.run(x);
    const Eigen::VectorXd cross = cross_term(m, bq, bt, std::vector<double>(x.begin(), x.begin() + n));
    for (int j = 0; j < n; ++j) {
      const double b1 = b[static_cast<std::size_t>(j)], b2 = b[static_cast<std::size_t>(n + j)];
      // B(2) = 2 (T1 + T3) + 4 T2 = 2 B(1) + 2 T2: exactly twice the cross term is left over,
      // which fails if the cross term were missing, linear, or counted twice.
      EXPECT_GT(cross(j), 0.0) << "joint " << j;
      EXPECT_NEAR(b2 - 2 * b1, 2 * cross(j), 1e-9 * b2) << "joint " << j << " state " << s;
    }
  }
}

TEST(ModelBandGraph, ZeroBoundsPruneEverything) {
  auto m = dynamics::derive(puma());
  const std::vector<double> bq(m.piece_factors.size(), 0.0), bt(m.base.independent.size(), 0.0);
  for (const auto& o : dynamics::model_band_outputs(m, bq, bt)) EXPECT_TRUE(o.is_zero());
  // Only B_theta: no piece is read, the band is sum_p |Y_jp| B_theta[p] alone.
  std::vector<double> bt1(m.base.independent.size(), 0.0);
  bt1[0] = 1.0;
  const auto only = dynamics::model_band_outputs(m, bq, bt1);
  const auto& yb = m.function("base_regressor").outputs;
  const std::size_t nb = m.base.independent.size();
  for (std::size_t j = 0; j < only.size(); ++j) EXPECT_EQ(only[j].id(), expr::abs(yb[j * nb]).id()) << j;
  EXPECT_THROW((void)dynamics::model_band_outputs(m, std::vector<double>(3, 0.0), bt), std::invalid_argument);
  std::vector<double> negative = bq;
  negative[0] = -1;
  EXPECT_THROW((void)dynamics::model_band_outputs(m, negative, bt), std::invalid_argument);
}

TEST(ModelBandGraph, AddsTheBandAndTheDetectorsOnePassFunctionAndRefusesAnotherRobotsBand) {
  auto m = dynamics::derive(puma());
  const std::size_t before = m.functions.size();
  dynamics::add_model_band(m, load(kPumaBand, m.base.independent.size()));
  ASSERT_EQ(m.functions.size(), before + 2);
  const auto& f = m.function("model_band");
  EXPECT_TRUE(f.takes_qd);
  EXPECT_TRUE(f.takes_qdd);
  EXPECT_EQ(f.outputs.size(), 6u);
  EXPECT_GT(emit::count_ops(*m.graph, f.outputs).abs, 0);
  // [p; C' qd; g; tau; B_c]: the same graph nodes as the three functions, in that order, and
  // fewer operations than the three together (they share sines, rotations and products).
  const auto& all = m.function("observer_and_model_terms");
  std::vector<expr::Ex> parts = m.function("observer_terms").outputs;
  for (const char* name : {"inverse_dynamics", "model_band"}) {
    const auto& o = m.function(name).outputs;
    parts.insert(parts.end(), o.begin(), o.end());
  }
  ASSERT_EQ(all.outputs.size(), parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) EXPECT_EQ(all.outputs[k].id(), parts[k].id()) << "output " << k;
  const auto ops = [&](const std::vector<expr::Ex>& o) {
    const auto c = emit::count_ops(*m.graph, o);
    return c.add + c.mul + c.neg + c.abs;
  };
  EXPECT_LT(ops(all.outputs), ops(m.function("observer_terms").outputs) + ops(m.function("inverse_dynamics").outputs) +
                                  ops(f.outputs));
  EXPECT_EQ(m.band_b_q.size(), m.piece_factors.size());
  auto other = load(kPumaBand, m.base.independent.size());
  other.robot = "lwr4";
  EXPECT_THROW(dynamics::add_model_band(m, other), robot::DescriptionError);
}

// cross_term: bound through the interpreter: the constant C_j is the range analysis's upper
// end of the exact cross term, and B_c(bound) - B_c(exact) = C_j - cross term >= 0 at random
// states and at the corners of the position box.
TEST(ModelBandGraph, BoundCrossTermReplacesTheCrossTermByItsProvenSup) {
  auto m = dynamics::derive(puma());
  const int n = m.robot.dof();
  const auto band = load(kPumaBand, m.base.independent.size());
  const auto bq = band.b_q();
  const auto bt = band.b_theta(m.base.values);
  std::vector<double> c;
  const auto exact = dynamics::model_band_outputs(m, bq, bt);
  const auto bound = dynamics::model_band_outputs(m, bq, bt, robot::ModelBand::CrossTerm::bound, &c);
  ASSERT_EQ(c.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(c, dynamics::cross_term_bounds(m, dynamics::model_band_cross_terms(m, bq, bt)));
  std::vector<double> none;
  (void)dynamics::model_band_outputs(m, bq, bt, robot::ModelBand::CrossTerm::exact, &none);
  EXPECT_TRUE(none.empty());
  std::vector<expr::Ex> both = exact;
  both.insert(both.end(), bound.begin(), bound.end());
  // Far fewer operations: the cross term's |Y_kjp| are gone.
  EXPECT_LT(emit::count_ops(*m.graph, bound).abs, emit::count_ops(*m.graph, exact).abs);
  expr::Evaluator ev(*m.graph, both);
  std::mt19937_64 rng(11);
  for (int s = 0; s < 2000 + (1 << n); ++s) {
    std::vector<double> x(static_cast<std::size_t>(3 * n));
    for (int i = 0; i < n; ++i) {
      const auto& l = m.robot.joints[static_cast<std::size_t>(i)].limits;
      x[static_cast<std::size_t>(i)] = s < 2000 ? std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng)
                                                : (((s - 2000) >> i) & 1 ? l.position_max : l.position_min);
      x[static_cast<std::size_t>(n + i)] = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
      x[static_cast<std::size_t>(2 * n + i)] = std::uniform_real_distribution<double>(-l.acceleration, l.acceleration)(rng);
    }
    const auto b = ev.run(x);
    const Eigen::VectorXd cross = cross_term(m, bq, bt, std::vector<double>(x.begin(), x.begin() + n));
    for (int j = 0; j < n; ++j) {
      const double be = b[static_cast<std::size_t>(j)], bb = b[static_cast<std::size_t>(n + j)];
      ASSERT_GE(c[static_cast<std::size_t>(j)], cross(j)) << "joint " << j << " state " << s;
      ASSERT_GE(bb, be) << "joint " << j << " state " << s;
      ASSERT_NEAR(bb - be, c[static_cast<std::size_t>(j)] - cross(j), 1e-9) << "joint " << j << " state " << s;
    }
  }
}

TEST(ModelBandGraph, AddModelBandFoldsTheCrossTermBoundOnlyWhenAsked) {
  auto exact = dynamics::derive(puma());
  dynamics::add_model_band(exact, load(kPumaBand + "cross_term: exact\n", exact.base.independent.size()));
  EXPECT_TRUE(exact.band_cross_term_bound.empty());
  auto bound = dynamics::derive(puma());
  dynamics::add_model_band(bound, load(kPumaBand, bound.base.independent.size()));
  ASSERT_EQ(bound.band_cross_term_bound.size(), 6u);
  for (double v : bound.band_cross_term_bound) EXPECT_GT(v, 0.0);
  EXPECT_LT(emit::count_ops(*bound.graph, bound.function("model_band").outputs).total(),
            emit::count_ops(*exact.graph, exact.function("model_band").outputs).total());
}

// velocity_terms: bound through the interpreter: the constant V_j is the range analysis's
// upper end of the exact velocity part, and B_c(bound) - B_c(exact) = V_j - velocity part >= 0
// at random states and at the corners of the position box; the cross term is untouched.
TEST(ModelBandGraph, BoundVelocityTermsReplaceThemByTheirProvenSup) {
  auto m = dynamics::derive(puma());
  const int n = m.robot.dof();
  const auto band = load(kPumaBand, m.base.independent.size());
  const auto bq = band.b_q();
  const auto bt = band.b_theta(m.base.values);
  using VT = robot::ModelBand::VelocityTerms;
  using CT = robot::ModelBand::CrossTerm;
  std::vector<double> v, c_exact, c_bound;
  const auto exact = dynamics::model_band_outputs(m, bq, bt, CT::exact, &c_exact, VT::exact, nullptr);
  const auto bound = dynamics::model_band_outputs(m, bq, bt, CT::exact, &c_bound, VT::bound, &v);
  ASSERT_EQ(v.size(), static_cast<std::size_t>(n));
  EXPECT_TRUE(c_exact.empty());
  EXPECT_TRUE(c_bound.empty());
  EXPECT_EQ(v, dynamics::velocity_term_bounds(m, dynamics::model_band_velocity_terms(m, bq)));
  std::vector<double> none{1.0};
  (void)dynamics::model_band_outputs(m, bq, bt, CT::exact, nullptr, VT::exact, &none);
  EXPECT_TRUE(none.empty());
  for (double x : v) EXPECT_GT(x, 0.0);
  // Fewer operations: the Coriolis and centrifugal coefficients are gone.
  EXPECT_LT(emit::count_ops(*m.graph, bound).total(), emit::count_ops(*m.graph, exact).total());
  std::vector<expr::Ex> both = exact;
  both.insert(both.end(), bound.begin(), bound.end());
  expr::Evaluator ev(*m.graph, both);
  std::mt19937_64 rng(13);
  for (int s = 0; s < 2000 + (1 << n); ++s) {
    const auto x = state(m.robot, rng, s, 2000);
    const auto b = ev.run(x);
    const Eigen::VectorXd vel = velocity_part(m, bq, std::vector<double>(x.begin(), x.begin() + n));
    for (int j = 0; j < n; ++j) {
      const double be = b[static_cast<std::size_t>(j)], bb = b[static_cast<std::size_t>(n + j)];
      ASSERT_GE(v[static_cast<std::size_t>(j)], vel(j)) << "joint " << j << " state " << s;
      ASSERT_GE(bb, be) << "joint " << j << " state " << s;
      ASSERT_NEAR(bb - be, v[static_cast<std::size_t>(j)] - vel(j), 1e-9) << "joint " << j << " state " << s;
    }
  }
}

// Only the velocity part changes with velocity_terms: with B_Q of the velocity components
// zero, the bound and the exact graphs are the same nodes (and V_j = 0).
TEST(ModelBandGraph, VelocityBoundIsZeroWithoutVelocityBounds) {
  auto m = dynamics::derive(puma());
  const int n = m.robot.dof();
  auto bq = load(kPumaBand, m.base.independent.size()).b_q();
  for (std::size_t k = 0; k < bq.size(); ++k) {
    if (m.piece_factors[k].kind != 0) bq[k] = 0;
  }
  const std::vector<double> bt(m.base.independent.size(), 0.0);
  using VT = robot::ModelBand::VelocityTerms;
  std::vector<double> v;
  const auto exact = dynamics::model_band_outputs(m, bq, bt);
  const auto bound = dynamics::model_band_outputs(m, bq, bt, robot::ModelBand::CrossTerm::bound, nullptr, VT::bound, &v);
  ASSERT_EQ(v, std::vector<double>(static_cast<std::size_t>(n), 0.0));
  for (int j = 0; j < n; ++j) EXPECT_EQ(exact[static_cast<std::size_t>(j)].id(), bound[static_cast<std::size_t>(j)].id()) << j;
  // And what is left is sum_i |M_ji| B_qdd_i, read from the mass matrix.
  const auto& mass = m.function("mass_matrix").outputs;
  std::vector<expr::Ex> all = exact;
  all.insert(all.end(), mass.begin(), mass.end());
  expr::Evaluator ev(*m.graph, all);
  std::mt19937_64 rng(17);
  for (int s = 0; s < 200; ++s) {
    const auto r = ev.run(state(m.robot, rng, s, 200));
    for (int j = 0; j < n; ++j) {
      double want = 0;
      for (int i = 0; i < n; ++i) want += std::abs(r[static_cast<std::size_t>(n + j * n + i)]) * bq[static_cast<std::size_t>(i)];
      ASSERT_NEAR(r[static_cast<std::size_t>(j)], want, 1e-12 * want) << "joint " << j << " state " << s;
    }
  }
}

// The qdd part reads the mass matrix, not the pieces, and the B_theta part the base
// regressor: the band is no larger than mass_matrix + base_regressor + 3 operations (|x|,
// the constant multiply, the add) per mass matrix and regressor entry + the constants.
// Summing Y_k theta_b from the pieces instead costs about twice the mass matrix (they share
// almost nothing with the regressor), so this fails if the band went back to them.
TEST(ModelBandGraph, BoundBandCostsNoMoreThanMassMatrixAndRegressorAndThreePerEntry) {
  for (const std::string name : {"lwr4", "puma560"}) {
    auto m = dynamics::derive(test::shipped_robot(name));
    dynamics::add_model_band(m, robot::load_model_band(test::source_path("robots/" + name + "_model_band.yaml"), m.robot,
                                                       m.base.independent.size()));
    const int n = m.robot.dof();
    const auto& g = *m.graph;
    std::vector<expr::Ex> parts = m.function("mass_matrix").outputs;
    const auto& yb = m.function("base_regressor").outputs;
    parts.insert(parts.end(), yb.begin(), yb.end());
    const int budget = emit::count_ops(g, parts).total() + 3 * static_cast<int>(parts.size()) + 2 * n;
    const int band = emit::count_ops(g, m.function("model_band").outputs).total();
    EXPECT_LE(band, budget) << name;
    RecordProperty(name + "_model_band_ops", band);
  }
}
