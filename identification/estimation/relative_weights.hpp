// Johnson's relative weights (J. W. Johnson 2000, "A heuristic method for estimating the
// relative weight of predictor variables in multiple regression"; the thesis's ref. [9]):
// the share of the explained variance R^2 that each regressor column carries, with the
// correlation among the columns partitioned rather than ignored (unlike standardized
// betas). With the correlation matrix R_xx = V diag(lambda) V^T of the columns and r_xy of
// the columns with y, Lambda = R_xx^(1/2) = V diag(sqrt lambda) V^T relates the columns to
// their closest orthonormal set Z; beta = Lambda^-1 r_xy regresses y on Z, and column j
// gets eps_j = sum_k Lambda_jk^2 beta_k^2. sum_j eps_j = R^2.
#pragma once

#include <Eigen/Core>

namespace tauguard::identification {

struct RelativeWeights {
  Eigen::VectorXd raw;      // eps_j: shares of the variance of y, sum = r_squared
  Eigen::VectorXd percent;  // 100 eps_j / R^2: percent of the explained variance (Table 2.7's unit)
  double r_squared = 0;
};

// From the correlations: rxx (p x p, unit diagonal), rxy (p). Eigenvalues below
// 1e-12 * the largest are treated as zero (a pseudo-inverse of Lambda), so exactly
// collinear columns share their weight instead of blowing up.
RelativeWeights relative_weights(const Eigen::MatrixXd& rxx, const Eigen::VectorXd& rxy);

// From the data's moments: gram = [W y]^T [W y] ((p+1)-square, y last), the column sums and
// y's sum (p + 1 entries, y last), and the row count. Columns of zero variance (constant
// over the rows) get a weight of zero: correlation cannot see them.
RelativeWeights relative_weights_from_moments(const Eigen::MatrixXd& gram, const Eigen::VectorXd& sums, long rows);

}  // namespace tauguard::identification
