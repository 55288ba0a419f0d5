// The tauguard robot YAML writer; docs/robot-description.md describes every field, and
// load_yaml.cpp reads them.
#include "tauguard/formats/robot/save_yaml.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace tauguard::robot {
namespace {

std::string num(double v) {
  if (v == 0) return "0";  // also -0
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool near(const Transform& x, const Transform& y) {
  return (x.R - y.R).cwiseAbs().maxCoeff() <= 1e-12 && (x.p - y.p).cwiseAbs().maxCoeff() <= 1e-12;
}

struct Dh {
  double alpha = 0, a = 0, d = 0, offset = 0;
};

// The DH parameters of joint i, checked by rebuilding its transforms as load_yaml does.
Dh dh_of(const RobotDescription& r, std::size_t i) {
  const Joint& j = r.joints[i];
  const std::string where = r.file + ": joint " + std::to_string(i + 1) + " '" + j.name + "': ";
  if (j.axis != Eigen::Vector3d::UnitZ()) throw DescriptionError(where + "axis is not z; not a DH joint");
  Dh dh;
  Transform pre, post;
  if (r.convention == "standard_dh") {
    dh.offset = std::atan2(j.pre.R(1, 0), j.pre.R(0, 0));
    dh.alpha = std::atan2(j.post.R(2, 1), j.post.R(1, 1));
    dh.a = j.post.p.x();
    dh.d = j.post.p.z();
    pre = rot_z(dh.offset);
    post = trans(dh.a, 0, dh.d) * rot_x(dh.alpha);
  } else {
    // Rx(alpha) Rz(offset) = [[c_o, -s_o, 0], [c_a s_o, c_a c_o, -s_a], [s_a s_o, s_a c_o, c_a]]
    dh.offset = std::atan2(-j.pre.R(0, 1), j.pre.R(0, 0));
    dh.alpha = std::atan2(-j.pre.R(1, 2), j.pre.R(2, 2));
    dh.a = j.pre.p.x();
    dh.d = j.post.p.z();
    pre = rot_x(dh.alpha) * trans(dh.a, 0, 0) * rot_z(dh.offset);
    post = trans(0, 0, dh.d);
  }
  if (!near(pre, j.pre) || !near(post, j.post)) {
    throw DescriptionError(where + "its frames are not a " + r.convention + " joint (pre and post transforms)");
  }
  return dh;
}

void write_inertia(std::ostream& out, const Eigen::Matrix3d& I) {
  out << "{xx: " << num(I(0, 0)) << ", yy: " << num(I(1, 1)) << ", zz: " << num(I(2, 2)) << ", xy: " << num(I(0, 1))
      << ", xz: " << num(I(0, 2)) << ", yz: " << num(I(1, 2)) << "}";
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

void write_yaml(std::ostream& out, const RobotDescription& r, const std::vector<std::string>& comment_lines) {
  if (r.convention != "standard_dh" && r.convention != "modified_dh") {
    throw DescriptionError(r.file + ": convention '" + r.convention +
                           "': the YAML writer writes DH descriptions only (modified_dh or standard_dh)");
  }
  std::vector<Dh> dh;
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    if (r.links[i].identified_classical) {
      throw DescriptionError(r.file + ": link " + std::to_string(i + 1) +
                             " holds identified parameters; the YAML writer writes descriptions only");
    }
    dh.push_back(dh_of(r, i));
  }
  for (const auto& line : comment_lines) out << "# " << line << "\n";
  out << "format: tauguard-robot-1\nname: " << r.name << "\n";
  out << "gravity: [" << num(r.gravity.x()) << ", " << num(r.gravity.y()) << ", " << num(r.gravity.z()) << "]\n";
  out << "convention: " << r.convention << "\njoints:\n";
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    const Joint& j = r.joints[i];
    const Link& l = r.links[i];
    out << "  - name: " << quoted(j.name) << "\n";
    out << "    dh: {alpha_rad: " << num(dh[i].alpha) << ", a: " << num(dh[i].a) << ", d: " << num(dh[i].d)
        << ", theta_offset_rad: " << num(dh[i].offset) << "}\n";
    out << "    limits: {position_rad: [" << num(j.limits.position_min) << ", " << num(j.limits.position_max)
        << "], velocity_rad_s: " << num(j.limits.velocity) << ", acceleration_rad_s2: " << num(j.limits.acceleration)
        << ", torque: " << num(j.limits.torque) << "}\n";
    const Friction& f = j.friction;
    out << "    friction:\n      coulomb_pos: " << num(f.coulomb_pos) << "\n      coulomb_neg: " << num(f.coulomb_neg)
        << "\n      viscous: " << num(f.viscous) << "\n";
    if (f.lugre) {
      out << "      lugre: {sigma0: " << num(f.lugre->sigma0) << ", sigma1: " << num(f.lugre->sigma1)
          << ", sigma2: " << num(f.lugre->sigma2) << ", coulomb: " << num(f.lugre->coulomb)
          << ", stiction: " << num(f.lugre->stiction) << ", stribeck_velocity: " << num(f.lugre->stribeck_velocity)
          << "}\n";
    }
    if (f.sigmoid) {
      out << "      sigmoid: {phi1: " << num(f.sigmoid->phi1) << ", phi2: " << num(f.sigmoid->phi2)
          << ", phi3: " << num(f.sigmoid->phi3) << "}\n";
    }
    out << "    link:\n      name: " << quoted(l.name) << "\n      mass: " << num(l.mass) << "\n      com: ["
        << num(l.com.x()) << ", " << num(l.com.y()) << ", " << num(l.com.z()) << "]\n      inertia_com: ";
    write_inertia(out, l.inertia_com);
    out << "\n      rotor_inertia: " << num(l.rotor_inertia) << "\n";
    if (l.lumped_reason) out << "      lumped: " << quoted(*l.lumped_reason) << "\n";
  }
  bool any_zero = false;
  for (const auto& z : r.known_zero) {
    for (bool b : z) any_zero = any_zero || b;
  }
  if (any_zero) {
    out << "known_zero:\n";
    for (std::size_t i = 0; i < r.known_zero.size(); ++i) {
      std::string params;
      for (int p = 0; p < kParamsPerLink; ++p) {
        if (r.known_zero[i][static_cast<std::size_t>(p)]) params += std::string(params.empty() ? "" : ", ") + param_name(p);
      }
      if (!params.empty()) out << "  - {links: [" << i + 1 << "], parameters: [" << params << "]}\n";
    }
  }
}

void save_yaml(const std::string& path, const RobotDescription& robot, const std::vector<std::string>& comment_lines) {
  std::ofstream out(path);
  if (!out) throw DescriptionError(path + ": cannot write the robot description");
  write_yaml(out, robot, comment_lines);
  out.close();
  if (!out) throw DescriptionError(path + ": write failed");
}

}  // namespace tauguard::robot
