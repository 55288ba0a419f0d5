// The generator's model from an identified parameter file (tauguard-gen --parameters,
// dynamics/identified_model.hpp): its base parameters are the file's, every torque it
// computes is Y_b theta_identified, and bad files are refused with the file and field.
#include <gtest/gtest.h>

#include <random>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/dynamics/identified_model.hpp"
#include "tauguard/codegen/expr/evaluate.hpp"
#include "tauguard/formats/robot/identified_parameters.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "support/robots.hpp"

using namespace tauguard;

namespace {

// A parameter file for `base` with every value scaled by (1 + scale_k), as tauguard-identify
// writes it (the fields the generator reads).
std::string parameter_file(const std::string& robot, const dynamics::BaseParameterSet& base,
                           const std::vector<double>& values, const std::string& torque = "sensor",
                           const std::string& friction = "") {
  std::string t = "format: tauguard-identification-1\nrobot: " + robot + "\nsources: [a.csv]\ntorque: " + torque +
                  "\nfit: {method: least_squares, equations: 100}\nbase_parameters:\n";
  char buf[128];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(buf, sizeof buf, "  - {name: %s, value: %.17g, standard_error: 0.001, bound: 0.003, significant: true}\n",
                  base.names[k].c_str(), values[k]);
    t += buf;
  }
  t += friction.empty() ? "friction: []\n" : "friction:\n" + friction;
  return t;
}

std::vector<double> perturbed(const dynamics::BaseParameterSet& base) {
  std::vector<double> v;
  for (Eigen::Index k = 0; k < base.values.size(); ++k) {
    v.push_back(base.values[k] * (1.0 + 0.05 * std::sin(1.0 + static_cast<double>(k))) + 1e-3 * static_cast<double>(k % 3));
  }
  return v;
}

class IdentifiedModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    puma_ = new robot::RobotDescription(robot::load_yaml(test::source_path("robots/puma560.yaml")));
    base_ = new dynamics::BaseParameterSet(dynamics::find_base_parameters(*puma_));
  }
  static void TearDownTestSuite() {
    delete puma_;
    delete base_;
  }
  static robot::IdentifiedParameters file(const std::string& text) {
    return robot::load_identified_parameters_string(text, "id.yaml");
  }
  static inline robot::RobotDescription* puma_ = nullptr;
  static inline dynamics::BaseParameterSet* base_ = nullptr;
};

}  // namespace

TEST_F(IdentifiedModelTest, TorquesAreTheBaseRegressorTimesTheIdentifiedParameters) {
  const std::vector<double> theta = perturbed(*base_);
  const auto id = dynamics::with_identified_parameters(*puma_, *base_, file(parameter_file("puma560", *base_, theta)),
                                                       "puma560_identified");
  EXPECT_EQ(id.robot.name, "puma560_identified");
  const dynamics::DerivedModel m = dynamics::derive(id.robot);
  // The same base set (it depends on the kinematics only), now with the file's values.
  ASSERT_EQ(m.base.names, base_->names);
  double worst = 0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    worst = std::max(worst, std::abs(m.base.values[static_cast<Eigen::Index>(k)] - theta[k]) / (1 + std::abs(theta[k])));
  }
  EXPECT_LT(worst, 1e-12);
  // And every torque the model computes is Y_b theta: the nominal model's regressor times
  // the identified values, at random states; the nominal torque differs.
  const dynamics::DerivedModel nominal = dynamics::derive(*puma_);
  expr::Evaluator tau(*m.graph, m.function("inverse_dynamics").outputs);
  expr::Evaluator tau0(*nominal.graph, nominal.function("inverse_dynamics").outputs);
  expr::Evaluator yb(*nominal.graph, nominal.function("base_regressor").outputs);
  const int n = puma_->dof();
  const std::size_t nb = theta.size();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  double err = 0, change = 0;
  for (int s = 0; s < 50; ++s) {
    std::vector<double> x(static_cast<std::size_t>(3 * n));
    for (auto& v : x) v = u(rng);
    const auto t = tau.run(x), t0 = tau0.run(x), y = yb.run(x);
    for (int i = 0; i < n; ++i) {
      double predicted = 0;
      for (std::size_t k = 0; k < nb; ++k) predicted += y[static_cast<std::size_t>(i) * nb + k] * theta[k];
      err = std::max(err, std::abs(t[static_cast<std::size_t>(i)] - predicted));
      change = std::max(change, std::abs(t[static_cast<std::size_t>(i)] - t0[static_cast<std::size_t>(i)]));
    }
  }
  EXPECT_LT(err, 1e-10);
  EXPECT_GT(change, 1e-3);  // the check could tell the identified model from the nominal one
}

TEST_F(IdentifiedModelTest, UnchangedValuesGiveTheDescriptionsTorques) {
  // The description's own base parameters: other classical parameters (zero where
  // regrouped), the same torques, and a consistent physical reading (no warning).
  std::vector<double> theta(base_->values.data(), base_->values.data() + base_->values.size());
  const auto id = dynamics::with_identified_parameters(*puma_, *base_, file(parameter_file("puma560", *base_, theta)), "x");
  EXPECT_TRUE(id.warnings.empty());
  const dynamics::DerivedModel m = dynamics::derive(id.robot), nominal = dynamics::derive(*puma_);
  expr::Evaluator tau(*m.graph, m.function("inverse_dynamics").outputs);
  expr::Evaluator tau0(*nominal.graph, nominal.function("inverse_dynamics").outputs);
  std::vector<double> x(static_cast<std::size_t>(3 * puma_->dof()));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(3.0 * static_cast<double>(i) + 0.5);
  const auto t = tau.run(x), t0 = tau0.run(x);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], t0[i], 1e-10 * (1 + std::abs(t0[i])));
}

TEST_F(IdentifiedModelTest, CommandedFitsReplaceTheFrictionSensorFitsDoNot) {
  std::vector<double> theta(base_->values.data(), base_->values.data() + base_->values.size());
  const std::string friction =
      "  - {joint: 2, coulomb_positive: {value: 1.5, bound: 0.1}, coulomb_negative: {value: -1.25, bound: 0.1}, "
      "viscous: {value: 0.75, bound: 0.1}}\n";
  const auto cmd = dynamics::with_identified_parameters(
      *puma_, *base_, file(parameter_file("puma560", *base_, theta, "commanded", friction)), "x");
  EXPECT_TRUE(cmd.friction_replaced);
  const auto& f = cmd.robot.joints[1].friction;
  EXPECT_EQ(f.coulomb_pos, 1.5);
  EXPECT_EQ(f.coulomb_neg, -1.25);
  EXPECT_EQ(f.viscous, 0.75);
  EXPECT_FALSE(f.lugre.has_value());
  // Joints without friction entries keep the description's.
  EXPECT_EQ(cmd.robot.joints[0].friction.coulomb_pos, puma_->joints[0].friction.coulomb_pos);
  EXPECT_EQ(cmd.robot.joints[0].friction.lugre.has_value(), puma_->joints[0].friction.lugre.has_value());

  const auto sensor = dynamics::with_identified_parameters(
      *puma_, *base_, file(parameter_file("puma560", *base_, theta, "sensor", friction)), "x");
  EXPECT_FALSE(sensor.friction_replaced);
  EXPECT_EQ(sensor.robot.joints[1].friction.coulomb_pos, puma_->joints[1].friction.coulomb_pos);
  ASSERT_EQ(sensor.warnings.size(), 1u);
  EXPECT_NE(sensor.warnings[0].find("not the motor-side friction"), std::string::npos);
}

TEST_F(IdentifiedModelTest, MismatchedFilesAreRefusedByName) {
  std::vector<double> theta(base_->values.data(), base_->values.data() + base_->values.size());
  auto message = [&](const std::string& text) {
    try {
      dynamics::with_identified_parameters(*puma_, *base_, file(text), "x");
    } catch (const robot::DescriptionError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message(parameter_file("lwr4", *base_, theta)).find("id.yaml: robot: 'lwr4', but the description"),
            std::string::npos);
  std::vector<double> fewer(theta.begin(), theta.end() - 1);
  EXPECT_NE(message(parameter_file("puma560", *base_, fewer)).find("base_parameters: " + std::to_string(fewer.size()) +
                                                                   " entries, puma560 has " + std::to_string(theta.size())),
            std::string::npos);
  std::string swapped = parameter_file("puma560", *base_, theta);
  const std::string first = "name: " + base_->names[0] + ",", second = "name: " + base_->names[1] + ",";
  swapped.replace(swapped.find(first), first.size(), second);
  EXPECT_NE(message(swapped).find("base_parameters[0].name: '" + base_->names[1] + "', expected '" + base_->names[0]),
            std::string::npos);
}

TEST_F(IdentifiedModelTest, AnUnphysicalReadingIsReportedNotRefused) {
  // The first base parameter that is a link's ZZ (alone or with others regrouped into it),
  // driven negative: the model is still made (its base parameters are the file's), and the
  // warning names the link.
  std::vector<double> theta(base_->values.data(), base_->values.data() + base_->values.size());
  std::size_t k = 0;
  while (k < base_->independent.size() && base_->independent[k] % robot::kParamsPerLink != robot::ZZ) ++k;
  ASSERT_LT(k, base_->independent.size()) << "no ZZ among the PUMA's base parameters";
  theta[k] = -5.0;
  const int link = base_->independent[k] / robot::kParamsPerLink + 1;
  const auto id = dynamics::with_identified_parameters(*puma_, *base_, file(parameter_file("puma560", *base_, theta)), "x");
  ASSERT_EQ(id.warnings.size(), 1u);
  EXPECT_NE(id.warnings[0].find("link " + std::to_string(link) + " ("), std::string::npos) << id.warnings[0];
  EXPECT_NE(id.warnings[0].find("would be no consistent"), std::string::npos) << id.warnings[0];
  EXPECT_EQ(dynamics::derive(id.robot).base.values[static_cast<Eigen::Index>(k)], -5.0);
}

TEST(IdentifiedParameterFile, BadFieldsNameTheFileAndField) {
  auto message = [](const std::string& text) {
    try {
      robot::load_identified_parameters_string(text, "p.yaml");
    } catch (const robot::DescriptionError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  const std::string head = "format: tauguard-identification-1\nrobot: puma560\ntorque: sensor\nfit: {method: x}\n";
  EXPECT_NE(message("format: tauguard-calibration-1\n").find("p.yaml:1: format: unsupported format 'tauguard-calibration-1'"),
            std::string::npos);
  EXPECT_NE(message(head + "base_parameters:\n  - {name: ZZ1R, value: 1, bound: -2}\n").find("base_parameters[0].bound: a bound must be >= 0"),
            std::string::npos);
  EXPECT_NE(message(head + "base_parameters:\n  - {name: ZZ1R, value: .nan, bound: 2}\n").find("base_parameters[0].value: expected a finite number, got '.nan'"),
            std::string::npos);
  EXPECT_NE(message(head + "base_parameters:\n  - {name: ZZ1R, bound: 2}\n").find("base_parameters[0]: missing field 'value'"),
            std::string::npos);
  EXPECT_NE(message("format: tauguard-identification-1\nrobot: puma560\ntorque: joint\n").find("torque: expected sensor, commanded or mass_matrix, got 'joint'"),
            std::string::npos);
  EXPECT_NE(message(head + "base_parameters:\n  - {name: A, value: 1, bound: 2}\nfriction:\n  - {joint: 0}\n").find("friction[0].joint: a joint number >= 1, got 0"),
            std::string::npos);
  const auto ok = robot::load_identified_parameters_string(
      head + "base_parameters:\n  - {name: A, value: 1.5, bound: 2, significant: false}\nfriction:\n  - {joint: 2, viscous: {value: 0.5, bound: 1}}\n",
      "p.yaml");
  ASSERT_EQ(ok.base.size(), 1u);
  EXPECT_EQ(ok.base[0].value, 1.5);
  EXPECT_FALSE(ok.base[0].significant);
  ASSERT_EQ(ok.friction.size(), 2u);
  EXPECT_FALSE(ok.friction[0].viscous.has_value());
  EXPECT_EQ(ok.friction[1].viscous->value, 0.5);
}
