// Velocities and accelerations of a (filtered) position record by central differences,
// qd_k = (q_{k+1} - q_{k-1}) / 2T and qdd_k = (q_{k+1} - 2 q_k + q_{k-1}) / T^2: second-order
// accurate and, like the zero-phase filter before them, without delay. The first and last
// samples have no central difference and are not returned.
#pragma once

#include <vector>

namespace tauguard::identification {

struct Derivatives {
  std::vector<double> qd, qdd;  // for samples 1 .. n-2 of the record
};

Derivatives central_differences(const std::vector<double>& q, double period_s);

}  // namespace tauguard::identification
