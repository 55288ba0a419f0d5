// 3-vectors and 3x3 matrices of graph expressions, with the few operations the recursive
// Newton-Euler derivation needs. Constants enter through v3_const() and m3_const(), so exact zeros and
// ones of the description fold away as the graph is built.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "tauguard/codegen/expr/graph.hpp"

namespace tauguard::dynamics {

using expr::Ex;
using expr::Graph;

struct V3 {
  std::array<Ex, 3> v;
  Ex& operator[](int i) { return v[static_cast<std::size_t>(i)]; }
  const Ex& operator[](int i) const { return v[static_cast<std::size_t>(i)]; }
};

struct M3 {
  std::array<std::array<Ex, 3>, 3> m;
  Ex& operator()(int i, int j) { return m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; }
  const Ex& operator()(int i, int j) const { return m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; }
};

V3 zero_v3(Graph& g);
V3 v3_const(Graph& g, const Eigen::Vector3d& v);
M3 m3_const(Graph& g, const Eigen::Matrix3d& m);
V3 operator+(const V3& a, const V3& b);
V3 operator-(const V3& a, const V3& b);
V3 scale(Ex s, const V3& a);
V3 cross(const V3& a, const V3& b);
Ex dot(const V3& a, const V3& b);
V3 mul(const M3& m, const V3& v);    // m v
V3 mul_t(const M3& m, const V3& v);  // m' v
M3 mul(const M3& a, const M3& b);

}  // namespace tauguard::dynamics
