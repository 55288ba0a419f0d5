// The tauguard robot YAML format; docs/robot-description.md describes every field.
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/formats/robot/friction_fields.hpp"
#include "tauguard/formats/robot/rigid_body_fields.hpp"

namespace tauguard::robot {
namespace {

using formats::Field;

constexpr double kDeg = std::numbers::pi / 180.0;

// An angle-like quantity given as '<key>_deg...' or '<key>_rad...'.
double angle_field(const Field& f, const std::string& deg_key, const std::string& rad_key) {
  const std::string k = f.one_of(deg_key, rad_key);
  return f[k].number() * (k == deg_key ? kDeg : 1.0);
}

JointLimits read_limits(const Field& f) {
  f.only_keys({"position_deg", "position_rad", "velocity_deg_s", "velocity_rad_s", "acceleration_deg_s2",
               "acceleration_rad_s2", "torque"});
  JointLimits l;
  const std::string pk = f.one_of("position_deg", "position_rad");
  const auto pos = f[pk].numbers(2);
  const double s = pk == "position_deg" ? kDeg : 1.0;
  l.position_min = pos[0] * s;
  l.position_max = pos[1] * s;
  l.velocity = angle_field(f, "velocity_deg_s", "velocity_rad_s");
  l.acceleration = angle_field(f, "acceleration_deg_s2", "acceleration_rad_s2");
  l.torque = f["torque"].number();
  return l;
}

Friction read_friction(const Field& f) {
  f.only_keys({"coulomb_pos", "coulomb_neg", "viscous", "lugre", "sigmoid", "source"});
  Friction fr;
  fr.coulomb_pos = f["coulomb_pos"].number();
  fr.coulomb_neg = f["coulomb_neg"].number();
  fr.viscous = f["viscous"].number();
  if (f.has("lugre")) {
    const Field g = f["lugre"];
    g.only_keys({"sigma0", "sigma1", "sigma2", "coulomb", "stiction", "stribeck_velocity", "source"});
    LuGre l;
    l.sigma0 = g["sigma0"].number();
    l.sigma1 = g["sigma1"].number();
    l.sigma2 = g["sigma2"].number();
    l.coulomb = g["coulomb"].number();
    l.stiction = g["stiction"].number();
    l.stribeck_velocity = g["stribeck_velocity"].number();
    fr.lugre = l;
  }
  if (f.has("sigmoid")) fr.sigmoid = read_sigmoid(f["sigmoid"]);
  return fr;
}


Link read_link(const Field& f, std::size_t index) {
  f.only_keys({"name", "mass", "com", "inertia_com", "rotor_inertia", "lumped", "source"});
  Link l;
  l.name = f.has("name") ? f["name"].text() : "link" + std::to_string(index + 1);
  l.mass = f["mass"].number();
  const auto c = f["com"].numbers(3);
  l.com = {c[0], c[1], c[2]};
  l.inertia_com = read_inertia(f["inertia_com"]);
  l.rotor_inertia = f.has("rotor_inertia") ? f["rotor_inertia"].number() : 0.0;
  if (f.has("lumped")) l.lumped_reason = f["lumped"].text();
  return l;
}

void read_known_zero(const Field& f, RobotDescription& r) {
  r.known_zero.assign(r.joints.size(), {});
  for (std::size_t e = 0; e < f.size(); ++e) {
    const Field entry = f.at(e);
    entry.only_keys({"links", "parameters"});
    const Field links = entry["links"];
    const Field params = entry["parameters"];
    for (std::size_t li = 0; li < links.size(); ++li) {
      const double v = links.at(li).number();
      if (v != std::floor(v) || v < 1 || v > static_cast<double>(r.joints.size())) {
        links.at(li).fail("link number must be 1 to " + std::to_string(r.joints.size()) + ", got " +
                          std::to_string(v));
      }
      for (std::size_t pi = 0; pi < params.size(); ++pi) {
        const std::string name = params.at(pi).text();
        const auto p = param_from_name(name);
        if (!p) params.at(pi).fail("unknown parameter '" + name + "' (XX XY XZ YY YZ ZZ MX MY MZ M IA)");
        r.known_zero[static_cast<std::size_t>(v) - 1][static_cast<std::size_t>(*p)] = true;
      }
    }
  }
}

// A tool held at the flange: a rigid body in the last link's frame, merged into that link.
// A tool is a real body: it may not be lumped, so read_rigid_body checks it on its own before
// it is hidden inside the link.
void attach_tool(const Field& f, RobotDescription& r) { attach(r.links.back(), read_rigid_body(f)); }

void read_name(const Field& root, RobotDescription& r) {
  r.name = root["name"].text();
  for (char ch : r.name) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) {
      root["name"].fail("must be a C++ identifier (letters, digits, '_'), got '" + r.name + "'");
    }
  }
}

void check_format(const Field& root) {
  const std::string format = root["format"].text();
  if (format != "tauguard-robot-1") root["format"].fail("unsupported format '" + format + "' (expected tauguard-robot-1)");
}

// 'extends' chains deeper than this are taken for a cycle.
constexpr int kMaxExtendsDepth = 8;

RobotDescription load_yaml_at(const std::string& path, int depth);

// A description that is another one plus a tool ('extends: base.yaml', relative to this
// file): the robot holding a known payload, without copying the robot's data.
RobotDescription parse_extension(const Field& root, const std::string& file, int depth) {
  root.only_keys({"format", "name", "description", "sources", "extends", "tool"});
  check_format(root);
  const Field extends = root["extends"];
  if (depth >= kMaxExtendsDepth) {
    extends.fail("more than " + std::to_string(kMaxExtendsDepth) + " levels of 'extends' (a cycle?)");
  }
  const std::string base = extends.text();
  if (base.ends_with(".urdf")) {
    extends.fail("'" + base + "' is a URDF; 'extends' takes a tauguard YAML description (in a URDF, a tool is a "
                 "fixed child link)");
  }
  const auto slash = file.find_last_of('/');
  const std::string base_path = base.starts_with('/') || slash == std::string::npos ? base : file.substr(0, slash + 1) + base;
  RobotDescription r;
  try {
    r = load_yaml_at(base_path, depth + 1);
  } catch (const DescriptionError& e) {
    extends.fail(std::string("in the base description: ") + e.what());
  }
  const std::string base_name = r.name;
  read_name(root, r);
  if (r.name == base_name) {
    root["name"].fail("must differ from the base description's name '" + base_name +
                      "' (generated files and namespaces are named after it)");
  }
  r.file = file;
  if (root.has("tool")) attach_tool(root["tool"], r);
  validate(r);
  return r;
}

RobotDescription parse(const YAML::Node& root_node, const std::string& file, int depth) {
  const Field root(root_node, "", &file, formats::raise_as<DescriptionError>);
  if (root.has("extends")) return parse_extension(root, file, depth);
  root.only_keys({"format", "name", "description", "sources", "gravity", "convention", "joints", "known_zero", "tool"});
  check_format(root);
  RobotDescription r;
  r.file = file;
  read_name(root, r);
  const auto g = root["gravity"].numbers(3);
  r.gravity = {g[0], g[1], g[2]};
  r.convention = root["convention"].text();
  if (r.convention != "modified_dh" && r.convention != "standard_dh") {
    root["convention"].fail("unknown convention '" + r.convention + "' (modified_dh or standard_dh)");
  }
  const bool mdh = r.convention == "modified_dh";
  const Field joints = root["joints"];
  if (joints.size() == 0) joints.fail("the chain has no joint");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Field jf = joints.at(i);
    jf.only_keys({"name", "type", "dh", "limits", "friction", "link"});
    Joint j;
    j.name = jf.has("name") ? jf["name"].text() : "joint" + std::to_string(i + 1);
    // Errors below name the joint as well as its index.
    jf = jf.with_path(jf.path() + " '" + j.name + "'");
    if (jf.has("type") && jf["type"].text() != "revolute") {
      jf["type"].fail("unknown joint type '" + jf["type"].text() + "' in joint '" + j.name +
                      "' (tauguard models revolute joints only)");
    }
    const Field dh = jf["dh"];
    dh.only_keys({"alpha_deg", "alpha_rad", "a", "d", "theta_offset_deg", "theta_offset_rad"});
    const double alpha = angle_field(dh, "alpha_deg", "alpha_rad");
    const double a = dh["a"].number();
    const double d = dh["d"].number();
    double offset = 0;
    if (dh.has("theta_offset_deg") || dh.has("theta_offset_rad")) {
      offset = angle_field(dh, "theta_offset_deg", "theta_offset_rad");
    }
    const int n = static_cast<int>(i) + 1;  // 1-based link number, as in the thesis
    if (mdh) {
      // Craig: T = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i + offset) Tz(d_i)
      j.pre = rot_x(alpha) * trans(a, 0, 0) * rot_z(offset);
      j.post = trans(0, 0, d);
      if (a != 0) r.lengths.push_back({"a" + std::to_string(n - 1), static_cast<int>(i), false, 0});
      if (d != 0) r.lengths.push_back({"d" + std::to_string(n), static_cast<int>(i), true, 2});
    } else {
      // Standard (distal): T = Rz(q_i + offset) Tz(d_i) Tx(a_i) Rx(alpha_i)
      j.pre = rot_z(offset);
      j.post = trans(a, 0, d) * rot_x(alpha);
      if (a != 0) r.lengths.push_back({"a" + std::to_string(n), static_cast<int>(i), true, 0});
      if (d != 0) r.lengths.push_back({"d" + std::to_string(n), static_cast<int>(i), true, 2});
    }
    j.limits = read_limits(jf["limits"]);
    j.friction = jf.has("friction") ? read_friction(jf["friction"]) : Friction{};
    r.joints.push_back(j);
    r.links.push_back(read_link(jf["link"], i));
  }
  if (root.has("known_zero")) read_known_zero(root["known_zero"], r);
  if (root.has("tool")) attach_tool(root["tool"], r);
  validate(r);
  return r;
}

YAML::Node parse_text(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw DescriptionError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DescriptionError(path + ": cannot open the robot description");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RobotDescription load_yaml_at(const std::string& path, int depth) {
  return parse(parse_text(read_text(path), path), path, depth);
}

}  // namespace

RobotDescription load_yaml_string(const std::string& text, const std::string& file) {
  return parse(parse_text(text, file), file, 0);
}

RobotDescription load_yaml(const std::string& path) { return load_yaml_at(path, 0); }

}  // namespace tauguard::robot
