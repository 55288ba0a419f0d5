// Eigen's dense decompositions on dynamic double matrices, as plain functions. Each is the
// Eigen class of its name, called as the code calling it used to (same options, same
// right-hand-side types, so the same results to the last bit); it is compiled once, in
// decompositions.cpp, instead of in every translation unit that solves something
// (calibration/fit/CMakeLists.txt has the figures). Include this and <Eigen/Core> instead
// of <Eigen/Dense> where only these are needed.
#pragma once

#include <Eigen/Core>

namespace tauguard::linalg {

// Eigen::HouseholderQR: the least-squares solution of a x = b (a of full column rank).
Eigen::VectorXd qr_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);
// Its triangle R: the top a.cols() rows of the factorisation, zero below the diagonal
// (R^T R = a^T a). a needs at least as many rows as columns.
Eigen::MatrixXd qr_triangle(const Eigen::MatrixXd& a);

// Eigen::ColPivHouseholderQR: the basic least-squares solution (the unknowns of dependent
// columns at zero); `rank`, when given, receives the numerical rank.
Eigen::VectorXd pivoted_qr_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, Eigen::Index* rank = nullptr);
Eigen::MatrixXd pivoted_qr_solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
// The solution and (a^T a)^-1 = P R^-1 R^-T P^T from the same factorisation (a of full
// column rank, at least as many rows as columns).
struct PivotedLeastSquares {
  Eigen::VectorXd x;
  Eigen::MatrixXd gram_inverse;
};
PivotedLeastSquares pivoted_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

// Eigen::JacobiSVD (column-pivoting QR preconditioner). options as for JacobiSVD
// (Eigen::ComputeThinU, Eigen::ComputeFullV, ...): u and v stay empty unless asked for.
struct Svd {
  Eigen::VectorXd singular_values;  // descending
  Eigen::MatrixXd u, v;
};
Svd jacobi_svd(const Eigen::MatrixXd& a, unsigned int options = 0);

// Eigen::SelfAdjointEigenSolver (eigenvectors computed): values ascending, vectors in columns.
struct SymmetricEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};
SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& a);

// Eigen::LDLT of a symmetric positive (semi)definite a, solving a x = b.
Eigen::VectorXd ldlt_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);
Eigen::MatrixXd ldlt_solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// a.inverse() (Eigen::PartialPivLU for a dynamic matrix).
Eigen::MatrixXd inverse(const Eigen::MatrixXd& a);

}  // namespace tauguard::linalg
