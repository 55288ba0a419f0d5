// The largest estimation error of every component of Q (thesis eq. 3.11, 3.18, 3.26):
//   Q = [qdd_i; qd_i qd_j (i < j, i major); qd_i^2; 1],   Q~ = Q^ - Q,
// the products and squares formed from the estimated velocities (Q^_k = qd^_i qd^_j), as
// eq. 3.18 has them, not from their errors alone. Also each joint's largest |qd^ - qd|,
// from which the thesis's Table 3.1 rows 4 to 9 follow (max|qd~_i| max|qd~_j|, see
// docs/calibration.md).
#pragma once

#include <string>
#include <vector>

namespace tauguard::calibration::band {

// Position of pair (i, j), i < j (0-based), in Q's list of products: (0,1), (0,2), ..., (n-2,n-1).
int pair_index(int i, int j, int n);

struct ComponentMax {
  double value = 0;  // largest |error| seen
  double t = 0;      // s, when (trajectory time)
  int trajectory = -1;  // which trajectory of a set, -1: none seen
};

struct QErrorBounds {
  explicit QErrorBounds(int n = 0);
  int n = 0;
  std::vector<ComponentMax> qdd;          // n, rad/s^2
  std::vector<ComponentMax> qd_products;  // n(n-1)/2, rad^2/s^2
  std::vector<ComponentMax> qd_squares;   // n, rad^2/s^2
  std::vector<ComponentMax> qd;           // n, rad/s (not a component of Q)

  // Takes one sample's estimates and true values (n each).
  void add(const double* qd_hat, const double* qdd_hat, const double* qd_true, const double* qdd_true, double t,
           int trajectory);
  // Component-wise maximum with another set (same n).
  void merge(const QErrorBounds& other);
};

}  // namespace tauguard::calibration::band
