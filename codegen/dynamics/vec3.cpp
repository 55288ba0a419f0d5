#include "tauguard/codegen/dynamics/vec3.hpp"

namespace tauguard::dynamics {

V3 zero_v3(Graph& g) { return {{g.zero(), g.zero(), g.zero()}}; }

V3 v3_const(Graph& g, const Eigen::Vector3d& v) { return {{g.constant(v.x()), g.constant(v.y()), g.constant(v.z())}}; }

M3 m3_const(Graph& g, const Eigen::Matrix3d& m) {
  M3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = g.constant(m(i, j));
  }
  return r;
}

V3 operator+(const V3& a, const V3& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
V3 operator-(const V3& a, const V3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
V3 scale(Ex s, const V3& a) { return {{s * a[0], s * a[1], s * a[2]}}; }

V3 cross(const V3& a, const V3& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

Ex dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

V3 mul(const M3& m, const V3& v) {
  V3 r;
  for (int i = 0; i < 3; ++i) r[i] = m(i, 0) * v[0] + m(i, 1) * v[1] + m(i, 2) * v[2];
  return r;
}

V3 mul_t(const M3& m, const V3& v) {
  V3 r;
  for (int i = 0; i < 3; ++i) r[i] = m(0, i) * v[0] + m(1, i) * v[1] + m(2, i) * v[2];
  return r;
}

M3 mul(const M3& a, const M3& b) {
  M3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  }
  return r;
}

}  // namespace tauguard::dynamics
