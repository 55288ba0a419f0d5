#include "tauguard/calibration/fit/fits/decompositions.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace tauguard::linalg {

Eigen::VectorXd qr_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) { return a.householderQr().solve(b); }

Eigen::MatrixXd qr_triangle(const Eigen::MatrixXd& a) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  return qr.matrixQR().topRows(a.cols()).triangularView<Eigen::Upper>();
}

Eigen::VectorXd pivoted_qr_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, Eigen::Index* rank) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (rank) *rank = qr.rank();
  return qr.solve(b);
}

Eigen::MatrixXd pivoted_qr_solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.colPivHouseholderQr().solve(b);
}

PivotedLeastSquares pivoted_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index s = a.cols();
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  PivotedLeastSquares out;
  out.x = qr.solve(b);
  // (a^T a)^-1 = P R_a^-1 R_a^-T P^T.
  const Eigen::MatrixXd ra = qr.matrixR().topLeftCorner(s, s).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd rinv = ra.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(s, s));
  const Eigen::MatrixXd inv_perm = rinv * rinv.transpose();
  const auto& perm = qr.colsPermutation();
  out.gram_inverse = perm * inv_perm * perm.transpose();
  return out;
}

Svd jacobi_svd(const Eigen::MatrixXd& a, unsigned int options) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, options);
  Svd out;
  out.singular_values = svd.singularValues();
  if (svd.computeU()) out.u = svd.matrixU();
  if (svd.computeV()) out.v = svd.matrixV();
  return out;
}

SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& a) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
  return {eig.eigenvalues(), eig.eigenvectors()};
}

Eigen::VectorXd ldlt_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) { return a.ldlt().solve(b); }
Eigen::MatrixXd ldlt_solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return a.ldlt().solve(b); }

Eigen::MatrixXd inverse(const Eigen::MatrixXd& a) { return a.inverse(); }

}  // namespace tauguard::linalg
