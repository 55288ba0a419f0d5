// The vector and matrix types of host_sim: sized at run time (a scene's robot has 6 or 7
// joints) but with storage for kMaxDof joints inside the object, so that the plant's inner
// loop never touches the heap.
#pragma once

#include <Eigen/Dense>

namespace tauguard::sim {

inline constexpr int kMaxDof = 7;

using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;
// 3 x n: a point's linear-velocity Jacobian.
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof>;

}  // namespace tauguard::sim
