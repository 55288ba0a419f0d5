#include "support/model_eval.hpp"

namespace tauguard::test {

ModelEval::ModelEval(const dynamics::DerivedModel& model) : model_(model) {
  for (const auto& f : model.functions) {
    evals_.emplace(f.name, std::make_unique<expr::Evaluator>(*model.graph, f.outputs));
  }
}

Eigen::VectorXd ModelEval::operator()(const std::string& name, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                      const Eigen::VectorXd& qdd) {
  const int n = model_.robot.dof();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * n);
  x.head(n) = q;
  if (qd.size() == n) x.segment(n, n) = qd;
  if (qdd.size() == n) x.tail(n) = qdd;
  auto& e = *evals_.at(name);
  Eigen::VectorXd out(static_cast<Eigen::Index>(e.output_count()));
  e.run(std::span<const double>(x.data(), static_cast<std::size_t>(x.size())),
        std::span<double>(out.data(), static_cast<std::size_t>(out.size())));
  return out;
}

Eigen::MatrixXd ModelEval::matrix(const std::string& name, int rows, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const Eigen::VectorXd v = (*this)(name, q, qd, qdd);
  const int cols = static_cast<int>(v.size()) / rows;
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), rows, cols);
}

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), floor);
}

}  // namespace tauguard::test
