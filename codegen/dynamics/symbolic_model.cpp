#include "tauguard/codegen/dynamics/symbolic_model.hpp"

#include "tauguard/codegen/expr/calculus.hpp"

namespace tauguard::dynamics {

using robot::kParamsPerLink;

SymbolicModel::SymbolicModel(Graph& g, const robot::RobotDescription& robot)
    : g_(g), robot_(robot), n_(robot.dof()) {
  for (const robot::Joint& j : robot.joints) {
    axis_body_.push_back(v3_const(g_, j.post.R.transpose() * j.axis));
    r_body_.push_back(v3_const(g_, j.post.R.transpose() * j.post.p));
  }
}

Motion SymbolicModel::inputs() const {
  Motion m;
  for (int i = 0; i < n_; ++i) {
    m.qd.push_back(g_.var(qd_var(i)));
    m.qdd.push_back(g_.var(qdd_var(i)));
  }
  return m;
}

Motion SymbolicModel::zero_motion(bool with_gravity) const {
  Motion m;
  m.qd.assign(static_cast<std::size_t>(n_), g_.zero());
  m.qdd.assign(static_cast<std::size_t>(n_), g_.zero());
  m.with_gravity = with_gravity;
  return m;
}

M3 SymbolicModel::joint_rotation(int i) {
  const Eigen::Vector3d u = robot_.joints[static_cast<std::size_t>(i)].axis;
  const Ex c = g_.cos_of(q_var(i));
  const Ex s = g_.sin_of(q_var(i));
  M3 R;
  // Axis-aligned joints get the exact planar rotation (the common case: every DH joint).
  for (int k = 0; k < 3; ++k) {
    if (std::abs(u(k)) == 1.0 && u.squaredNorm() == 1.0) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const Ex ss = u(k) > 0 ? s : -s;
      for (int r = 0; r < 3; ++r) {
        for (int col = 0; col < 3; ++col) R(r, col) = g_.zero();
      }
      R(k, k) = g_.one();
      R(a, a) = c;
      R(b, b) = c;
      R(a, b) = -ss;
      R(b, a) = ss;
      return R;
    }
  }
  // Rodrigues: R = c I + s [u]x + (1 - c) u u'.
  const Ex one_minus_c = g_.one() - c;
  const double K[3][3] = {{0, -u.z(), u.y()}, {u.z(), 0, -u.x()}, {-u.y(), u.x(), 0}};
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) {
      Ex e = g_.constant(K[r][col]) * s + g_.constant(u(r) * u(col)) * one_minus_c;
      if (r == col) e = e + c;
      R(r, col) = e;
    }
  }
  return R;
}

std::vector<SymbolicModel::LinkKinematics> SymbolicModel::kinematics(const Motion& m) {
  std::vector<LinkKinematics> out;
  V3 w = zero_v3(g_), wd = zero_v3(g_);
  V3 a = m.with_gravity ? v3_const(g_, -robot_.gravity) : zero_v3(g_);
  for (int i = 0; i < n_; ++i) {
    const robot::Joint& j = robot_.joints[static_cast<std::size_t>(i)];
    const M3 Rpre = m3_const(g_, j.pre.R);
    const M3 Rpost = m3_const(g_, j.post.R);
    const M3 Rq = mul(Rpre, joint_rotation(i));
    LinkKinematics k;
    k.R = mul(Rq, Rpost);
    k.p = v3_const(g_, j.pre.p) + mul(Rq, v3_const(g_, j.post.p));
    // The joint point is fixed in the parent frame; the link origin is fixed in the link.
    const V3 p_pre = v3_const(g_, j.pre.p);
    const V3 a_joint = a + cross(wd, p_pre) + cross(w, cross(w, p_pre));
    const V3 w_in = mul_t(k.R, w);
    const V3 z = axis_body_[static_cast<std::size_t>(i)];
    const Ex qd = m.qd[static_cast<std::size_t>(i)];
    const Ex qdd = m.qdd[static_cast<std::size_t>(i)];
    k.w = w_in + scale(qd, z);
    k.wd = mul_t(k.R, wd) + scale(qdd, z) + cross(w_in, scale(qd, z));
    const V3& r = r_body_[static_cast<std::size_t>(i)];
    k.a = mul_t(k.R, a_joint) + cross(k.wd, r) + cross(k.w, cross(k.w, r));
    out.push_back(k);
    w = k.w;
    wd = k.wd;
    a = k.a;
  }
  return out;
}

std::vector<SymbolicModel::Pose> SymbolicModel::forward_kinematics() {
  const auto kin = kinematics(zero_motion(false));
  std::vector<Pose> poses;
  Pose T{m3_const(g_, Eigen::Matrix3d::Identity()), zero_v3(g_)};
  for (const auto& k : kin) {
    T = Pose{mul(T.R, k.R), T.p + mul(T.R, k.p)};
    poses.push_back(T);
  }
  return poses;
}

std::vector<std::array<Ex, 6>> SymbolicModel::link_jacobian_columns(int link) {
  const auto poses = forward_kinematics();
  const V3 o = poses[static_cast<std::size_t>(link)].p;
  std::vector<std::array<Ex, 6>> cols;
  for (int k = 0; k < n_; ++k) {
    if (k > link) {
      cols.push_back({g_.zero(), g_.zero(), g_.zero(), g_.zero(), g_.zero(), g_.zero()});
      continue;
    }
    const Pose& P = poses[static_cast<std::size_t>(k)];
    const V3 z = mul(P.R, axis_body_[static_cast<std::size_t>(k)]);
    const V3 joint_point = P.p - mul(P.R, r_body_[static_cast<std::size_t>(k)]);
    const V3 v = cross(z, o - joint_point);
    cols.push_back({v[0], v[1], v[2], z[0], z[1], z[2]});
  }
  return cols;
}

std::vector<Ex> SymbolicModel::newton_euler(const Motion& m) {
  const auto kin = kinematics(m);
  std::vector<Ex> tau(static_cast<std::size_t>(n_));
  V3 F = zero_v3(g_), N = zero_v3(g_);  // wrench of the links beyond, at the child origin
  for (int i = n_ - 1; i >= 0; --i) {
    const auto& k = kin[static_cast<std::size_t>(i)];
    const robot::Link& link = robot_.links[static_cast<std::size_t>(i)];
    const auto th = link.classical();
    auto param = [&](int p) {
      const bool zero = !robot_.known_zero.empty() && robot_.known_zero[static_cast<std::size_t>(i)][static_cast<std::size_t>(p)];
      return g_.constant(zero ? 0.0 : th[static_cast<std::size_t>(p)]);
    };
    M3 I;
    I(0, 0) = param(robot::XX); I(0, 1) = param(robot::XY); I(0, 2) = param(robot::XZ);
    I(1, 0) = I(0, 1);          I(1, 1) = param(robot::YY); I(1, 2) = param(robot::YZ);
    I(2, 0) = I(0, 2);          I(2, 1) = I(1, 2);          I(2, 2) = param(robot::ZZ);
    const V3 h{{param(robot::MX), param(robot::MY), param(robot::MZ)}};
    const Ex mass = param(robot::M);
    const V3 f = scale(mass, k.a) + cross(k.wd, h) + cross(k.w, cross(k.w, h));
    const V3 n = mul(I, k.wd) + cross(k.w, mul(I, k.w)) + cross(h, k.a);
    if (i == n_ - 1) {
      F = f;
      N = n;
    } else {
      const auto& c = kin[static_cast<std::size_t>(i + 1)];
      const V3 RF = mul(c.R, F);
      N = n + mul(c.R, N) + cross(c.p, RF);
      F = f + RF;
    }
    const V3& r = r_body_[static_cast<std::size_t>(i)];
    tau[static_cast<std::size_t>(i)] = dot(axis_body_[static_cast<std::size_t>(i)], N + cross(r, F)) +
                                       param(robot::IA) * m.qdd[static_cast<std::size_t>(i)];
  }
  return tau;
}

std::vector<std::vector<Ex>> SymbolicModel::regressor(const Motion& m, const std::vector<int>& columns) {
  const auto kin = kinematics(m);
  std::vector<std::vector<Ex>> out;
  for (int col : columns) {
    const int link = col / kParamsPerLink;
    const int p = col % kParamsPerLink;
    std::vector<Ex> tau(static_cast<std::size_t>(n_), g_.zero());
    if (p == robot::IA) {
      tau[static_cast<std::size_t>(link)] = m.qdd[static_cast<std::size_t>(link)];
      out.push_back(tau);
      continue;
    }
    const auto& k = kin[static_cast<std::size_t>(link)];
    V3 f = zero_v3(g_), n = zero_v3(g_);
    if (p == robot::M) {
      f = k.a;
    } else if (p == robot::MX || p == robot::MY || p == robot::MZ) {
      V3 e = zero_v3(g_);
      e[p - robot::MX] = g_.one();
      f = cross(k.wd, e) + cross(k.w, cross(k.w, e));
      n = cross(e, k.a);
    } else {
      static constexpr int rc[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};  // XX XY XZ YY YZ ZZ
      M3 E;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) E(a, b) = g_.zero();
      }
      E(rc[p][0], rc[p][1]) = g_.one();
      E(rc[p][1], rc[p][0]) = g_.one();
      n = mul(E, k.wd) + cross(k.w, mul(E, k.w));
    }
    // Carry the wrench down the chain and project it on every joint axis on the way.
    V3 F = f, N = n;
    for (int i = link; i >= 0; --i) {
      if (i < link) {
        const auto& c = kin[static_cast<std::size_t>(i + 1)];
        const V3 RF = mul(c.R, F);
        N = mul(c.R, N) + cross(c.p, RF);
        F = RF;
      }
      const V3& r = r_body_[static_cast<std::size_t>(i)];
      tau[static_cast<std::size_t>(i)] = dot(axis_body_[static_cast<std::size_t>(i)], N + cross(r, F));
    }
    out.push_back(tau);
  }
  return out;
}

std::vector<Ex> SymbolicModel::momentum() {
  // p = M(q) qd as a Newton-Euler pass with qdd := qd, no velocity and no gravity: fewer
  // operations than dT/dqd by reverse mode (362 against 472 for the LWR).
  Motion m = zero_motion(false);
  for (int i = 0; i < n_; ++i) m.qdd[static_cast<std::size_t>(i)] = g_.var(qd_var(i));
  return newton_euler(m);
}
std::vector<Ex> SymbolicModel::gravity() { return newton_euler(zero_motion(true)); }

std::vector<Ex> SymbolicModel::mass_matrix() {
  std::vector<Ex> M(static_cast<std::size_t>(n_ * n_));
  for (int j = 0; j < n_; ++j) {
    Motion m = zero_motion(false);
    m.qdd[static_cast<std::size_t>(j)] = g_.one();
    const auto col = newton_euler(m);
    for (int i = 0; i < n_; ++i) M[static_cast<std::size_t>(i * n_ + j)] = col[static_cast<std::size_t>(i)];
  }
  return M;
}

void SymbolicModel::link_velocities(std::vector<V3>& vs, std::vector<V3>& ws) {
  V3 w = zero_v3(g_), v = zero_v3(g_);
  for (int i = 0; i < n_; ++i) {
    const robot::Joint& j = robot_.joints[static_cast<std::size_t>(i)];
    const M3 R = mul(mul(m3_const(g_, j.pre.R), joint_rotation(i)), m3_const(g_, j.post.R));
    const V3 v_joint = v + cross(w, v3_const(g_, j.pre.p));
    const V3 wi = mul_t(R, w) + scale(g_.var(qd_var(i)), axis_body_[static_cast<std::size_t>(i)]);
    const V3 vi = mul_t(R, v_joint) + cross(wi, r_body_[static_cast<std::size_t>(i)]);
    vs.push_back(vi);
    ws.push_back(wi);
    w = wi;
    v = vi;
  }
}

std::vector<Ex> SymbolicModel::kinetic_energy_regressor(const std::vector<int>& columns) {
  // With the parameters about the link origin, 2T_i = m v'v + 2 v'(w x h) + w' I w, and the
  // rotors add Ia qd^2: each coefficient is one of these terms for a unit parameter.
  std::vector<V3> vs, ws;
  link_velocities(vs, ws);
  const Ex half = g_.constant(0.5);
  std::vector<Ex> out;
  for (int col : columns) {
    const int i = col / kParamsPerLink, p = col % kParamsPerLink;
    const V3& v = vs[static_cast<std::size_t>(i)];
    const V3& w = ws[static_cast<std::size_t>(i)];
    Ex t;
    if (p == robot::M) {
      t = half * dot(v, v);
    } else if (p == robot::MX || p == robot::MY || p == robot::MZ) {
      V3 e = zero_v3(g_);
      e[p - robot::MX] = g_.one();
      t = dot(v, cross(w, e));
    } else if (p == robot::IA) {
      const Ex qd = g_.var(qd_var(i));
      t = half * qd * qd;
    } else {
      static constexpr int rc[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};  // XX XY XZ YY YZ ZZ
      const int a = rc[p][0], b = rc[p][1];
      t = a == b ? half * w[a] * w[a] : w[a] * w[b];
    }
    out.push_back(t);
  }
  return out;
}

Ex SymbolicModel::kinetic_energy() {
  const int P = kParamsPerLink * n_;
  std::vector<int> all(static_cast<std::size_t>(P));
  for (int c = 0; c < P; ++c) all[static_cast<std::size_t>(c)] = c;
  const auto Tc = kinetic_energy_regressor(all);
  const Eigen::VectorXd theta = robot_.classical_parameters();
  Ex T = g_.zero();
  for (int c = 0; c < P; ++c) T = T + g_.constant(theta(c)) * Tc[static_cast<std::size_t>(c)];
  return T;
}

std::vector<Ex> SymbolicModel::coriolis_transpose_regressor(const std::vector<int>& columns) {
  const auto Tc = kinetic_energy_regressor(columns);
  std::vector<int> qs;
  for (int i = 0; i < n_; ++i) qs.push_back(q_var(i));
  std::vector<Ex> out(static_cast<std::size_t>(n_) * columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto grad = expr::gradient(g_, Tc[c], qs);
    for (int i = 0; i < n_; ++i) out[static_cast<std::size_t>(i) * columns.size() + c] = grad[static_cast<std::size_t>(i)];
  }
  return out;
}

std::vector<Ex> SymbolicModel::coriolis_transpose_qd() {
  // M' = C + C' (Christoffel) and Lagrange's equations give C' qd = dT/dq, T = qd' M qd / 2.
  const Ex T = kinetic_energy();
  std::vector<int> qs;
  for (int i = 0; i < n_; ++i) qs.push_back(q_var(i));
  return expr::gradient(g_, T, qs);
}

std::vector<Ex> SymbolicModel::coriolis_matrix() {
  // C = (Mdot + J - J') / 2 with J = d(M qd)/dq at constant qd: entry (k, j) is
  // sum_i (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) qd_i / 2, the Christoffel form.
  const auto M = mass_matrix();
  std::map<int, Ex> along_qd;
  for (int i = 0; i < n_; ++i) along_qd.emplace(q_var(i), g_.var(qd_var(i)));
  const auto Mdot = expr::directional_derivative(g_, M, along_qd);
  const auto p = momentum();
  std::vector<std::vector<Ex>> J(static_cast<std::size_t>(n_));  // J[j][k] = dp_k/dq_j
  for (int j = 0; j < n_; ++j) {
    J[static_cast<std::size_t>(j)] = expr::directional_derivative(g_, p, {{q_var(j), g_.one()}});
  }
  std::vector<Ex> C(static_cast<std::size_t>(n_ * n_));
  for (int k = 0; k < n_; ++k) {
    for (int j = 0; j < n_; ++j) {
      const Ex Jkj = J[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
      const Ex Jjk = J[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
      C[static_cast<std::size_t>(k * n_ + j)] =
          g_.constant(0.5) * (Mdot[static_cast<std::size_t>(k * n_ + j)] + Jkj - Jjk);
    }
  }
  return C;
}

std::vector<Ex> SymbolicModel::inverse_dynamics() { return newton_euler(inputs()); }

}  // namespace tauguard::dynamics
