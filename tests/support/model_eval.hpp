// Numeric access to a DerivedModel's functions through the expression-graph interpreter:
// the same graphs the emitter prints, for robots whose code is not compiled in (random
// arms) and to compare the compiled code with its source graph.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <memory>
#include <string>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/expr/evaluate.hpp"

namespace tauguard::test {

class ModelEval {
 public:
  explicit ModelEval(const dynamics::DerivedModel& model);
  // Outputs of function `name` at the state (unused rates may be left zero).
  Eigen::VectorXd operator()(const std::string& name, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd = Eigen::VectorXd(),
                             const Eigen::VectorXd& qdd = Eigen::VectorXd());
  // Row-major n x m output as a matrix.
  Eigen::MatrixXd matrix(const std::string& name, int rows, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qd = Eigen::VectorXd(), const Eigen::VectorXd& qdd = Eigen::VectorXd());

 private:
  const dynamics::DerivedModel& model_;
  std::map<std::string, std::unique_ptr<expr::Evaluator>> evals_;
};

// Largest |a - b| over max(|b|, floor): the "relative" error of the KDL comparisons.
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor = 1.0);

}  // namespace tauguard::test
