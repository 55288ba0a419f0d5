// Spatial (6D) vector algebra for the rigid-body algorithms, after Featherstone, "Rigid Body
// Dynamics Algorithms" (2008), ch. 2: motion vectors [angular; linear] and force vectors
// [moment; force], both about a frame's origin in that frame's axes. Everything is fixed
// size so that the algorithms run without the heap.
#pragma once

#include <Eigen/Dense>

namespace tauguard::sim::spatial {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Rotation by `angle` about the unit vector `axis` (Rodrigues).
inline Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& axis, double angle) {
  const Eigen::Matrix3d K = skew(axis);
  return Eigen::Matrix3d::Identity() + std::sin(angle) * K + (1.0 - std::cos(angle)) * (K * K);
}

// The Pluecker transform from a parent frame P to a child frame C, stored as E (rotates
// P coordinates into C coordinates, E = R^T for R the child's axes in P) and r (C's origin
// in P coordinates). Applying it with 3x3 blocks costs a fraction of a 6x6 product.
struct Transform {
  Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();

  // Motion vector from P to C coordinates: X m.
  Vec6 motion(const Vec6& m) const {
    Vec6 out;
    out.head<3>() = E * m.head<3>();
    out.tail<3>() = E * (m.tail<3>() - r.cross(m.head<3>()));
    return out;
  }
  // Force vector from C back to P coordinates: X^T f (= X^* inverse).
  Vec6 force_to_parent(const Vec6& f) const {
    Vec6 out;
    out.tail<3>() = E.transpose() * f.tail<3>();
    out.head<3>() = E.transpose() * f.head<3>() + r.cross(out.tail<3>());
    return out;
  }
  // A (symmetric) spatial inertia from C back to P coordinates: X^T I X. X factors as
  // diag(E, E) [1 0; -r^ 1], so the product is a rotation of the four 3x3 blocks and a
  // shift by r: about 60 % of the multiplications of two 6x6 products.
  Mat6 inertia_to_parent(const Mat6& I) const {
    const Eigen::Matrix3d Et = E.transpose();
    const Eigen::Matrix3d A = Et * I.topLeftCorner<3, 3>() * E;
    const Eigen::Matrix3d B = Et * I.topRightCorner<3, 3>() * E;
    const Eigen::Matrix3d C = Et * I.bottomRightCorner<3, 3>() * E;
    const Eigen::Matrix3d R = skew(r);
    const Eigen::Matrix3d BL = B.transpose() - C * R;  // lower-left block
    Mat6 out;
    out.topLeftCorner<3, 3>() = A - B * R + R * BL;
    out.topRightCorner<3, 3>() = BL.transpose();
    out.bottomLeftCorner<3, 3>() = BL;
    out.bottomRightCorner<3, 3>() = C;
    return out;
  }
  // The 6x6 motion transform [E 0; -E r^ E] (for tests of the block formulas).
  Mat6 matrix() const {
    Mat6 X;
    X.topLeftCorner<3, 3>() = E;
    X.topRightCorner<3, 3>().setZero();
    X.bottomLeftCorner<3, 3>() = -E * skew(r);
    X.bottomRightCorner<3, 3>() = E;
    return X;
  }
};

// v x m for motion vectors (Featherstone's crm(v) m).
inline Vec6 cross_motion(const Vec6& v, const Vec6& m) {
  Vec6 out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

// v x* f for a force vector (crf(v) f = -crm(v)^T f).
inline Vec6 cross_force(const Vec6& v, const Vec6& f) {
  Vec6 out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

// Spatial inertia about the frame origin of a body with mass m, centre of mass c and
// rotational inertia Ic about the centre of mass (all in the frame's axes).
inline Mat6 inertia(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic) {
  const Eigen::Matrix3d C = skew(c);
  Mat6 I;
  I.topLeftCorner<3, 3>() = Ic + m * C * C.transpose();
  I.topRightCorner<3, 3>() = m * C;
  I.bottomLeftCorner<3, 3>() = m * C.transpose();
  I.bottomRightCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  return I;
}

}  // namespace tauguard::sim::spatial
