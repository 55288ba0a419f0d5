// URDF serial chains of revolute joints, read with urdfdom.
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/formats/robot/friction_fields.hpp"

namespace tauguard::robot {
namespace {

using formats::Field;

Transform to_transform(const urdf::Pose& pose) {
  Transform t;
  const urdf::Rotation& q = pose.rotation;
  t.R = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  snap_rotation(t.R);
  t.p = {pose.position.x, pose.position.y, pose.position.z};
  return t;
}

// A URDF link's <inertial>, in the link's own frame.
RigidBodyInertia body_of(const urdf::Link& link) {
  RigidBodyInertia b;
  if (!link.inertial) return b;
  const Transform t = to_transform(link.inertial->origin);
  const urdf::Inertial& in = *link.inertial;
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  b.mass = in.mass;
  b.com = t.p;
  b.inertia_com = t.R * I * t.R.transpose();
  return b;
}

std::string identifier(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "robot_" + out;
  return out;
}

void apply_overrides(RobotDescription& r, const std::string& path) {
  YAML::Node root_node;
  try {
    root_node = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw DescriptionError(path + ": cannot open the URDF overrides file");
  } catch (const YAML::Exception& e) {
    throw DescriptionError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  const Field root(root_node, "", &path, formats::raise_as<DescriptionError>);
  root.only_keys({"format", "gravity", "joints"});
  if (root["format"].text() != "tauguard-urdf-overrides-1") {
    root["format"].fail("unsupported format '" + root["format"].text() + "' (expected tauguard-urdf-overrides-1)");
  }
  if (root.has("gravity")) {
    const auto g = root["gravity"].numbers(3);
    r.gravity = {g[0], g[1], g[2]};
  }
  const Field joints = root["joints"];
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Field jf = joints.at(i);
    jf.only_keys({"name", "acceleration_rad_s2", "acceleration_deg_s2", "coulomb_pos", "coulomb_neg", "viscous",
                  "sigmoid", "rotor_inertia"});
    const std::string name = jf["name"].text();
    // Errors below name the joint as well as its index, as in the YAML description.
    jf = jf.with_path(jf.path() + " '" + name + "'");
    std::size_t k = 0;
    while (k < r.joints.size() && r.joints[k].name != name) ++k;
    if (k == r.joints.size()) jf["name"].fail("no moving joint named '" + name + "' in the URDF chain");
    Joint& j = r.joints[k];
    const std::string ak = jf.one_of("acceleration_rad_s2", "acceleration_deg_s2");
    j.limits.acceleration = jf[ak].number() * (ak == "acceleration_deg_s2" ? std::numbers::pi / 180 : 1.0);
    if (jf.has("coulomb_pos")) j.friction.coulomb_pos = jf["coulomb_pos"].number();
    if (jf.has("coulomb_neg")) j.friction.coulomb_neg = jf["coulomb_neg"].number();
    if (jf.has("viscous")) j.friction.viscous = jf["viscous"].number();
    if (jf.has("sigmoid")) j.friction.sigmoid = read_sigmoid(jf["sigmoid"]);
    if (jf.has("rotor_inertia")) r.links[k].rotor_inertia = jf["rotor_inertia"].number();
  }
}

}  // namespace

RobotDescription load_urdf_string(const std::string& xml, const std::string& file, const std::string& overrides) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw DescriptionError(file + ": not a valid URDF document (urdfdom could not parse it)");
  RobotDescription r;
  r.file = file;
  r.name = identifier(model->getName());
  r.convention = "urdf";

  Transform pending;  // fixed transforms since the last moving joint (or the root)
  urdf::LinkConstSharedPtr link = model->getRoot();
  int moving_link = -1;  // index of the link that the fixed children merge into
  while (true) {
    if (link->child_joints.size() > 1) {
      std::string names;
      for (const auto& j : link->child_joints) names += (names.empty() ? "" : ", ") + j->name;
      throw DescriptionError(file + ": link '" + link->name + "': not a serial chain: it has " +
                             std::to_string(link->child_joints.size()) + " child joints (" + names + ")");
    }
    if (link->child_joints.empty()) break;
    const urdf::Joint& uj = *link->child_joints.front();
    const urdf::LinkConstSharedPtr child = model->getLink(uj.child_link_name);
    const Transform origin = to_transform(uj.parent_to_joint_origin_transform);
    if (uj.type == urdf::Joint::FIXED) {
      pending = pending * origin;
      if (moving_link >= 0) {
        Link& l = r.links[static_cast<std::size_t>(moving_link)];
        const Transform to_moving = pending;  // child frame -> moving link frame
        attach(l, moved(body_of(*child), to_moving));
      }
      link = child;
      continue;
    }
    if (uj.type != urdf::Joint::REVOLUTE && uj.type != urdf::Joint::CONTINUOUS) {
      static const char* names[] = {"unknown", "revolute", "continuous", "prismatic", "floating", "planar", "fixed"};
      throw DescriptionError(file + ": joint '" + uj.name + "': unknown joint type '" + names[uj.type] +
                             "' (tauguard models revolute joints only)");
    }
    Joint j;
    j.name = uj.name;
    j.pre = pending * origin;
    j.axis = Eigen::Vector3d(uj.axis.x, uj.axis.y, uj.axis.z);
    if (j.axis.norm() == 0) throw DescriptionError(file + ": joint '" + uj.name + "': axis is zero");
    j.axis.normalize();
    for (int c = 0; c < 3; ++c) {
      for (double exact : {-1.0, 0.0, 1.0}) {
        if (std::abs(j.axis(c) - exact) < 1e-12) j.axis(c) = exact;
      }
    }
    if (!uj.limits) {
      throw DescriptionError(file + ": joint '" + uj.name + "': <limit> missing (velocity and effort are required)");
    }
    if (uj.type == urdf::Joint::CONTINUOUS) {
      j.limits.position_min = -std::numbers::pi;
      j.limits.position_max = std::numbers::pi;
    } else {
      j.limits.position_min = uj.limits->lower;
      j.limits.position_max = uj.limits->upper;
    }
    j.limits.velocity = uj.limits->velocity;
    j.limits.torque = uj.limits->effort;
    if (uj.dynamics) {
      j.friction.viscous = uj.dynamics->damping;
      j.friction.coulomb_pos = uj.dynamics->friction;
      j.friction.coulomb_neg = -uj.dynamics->friction;
    }
    const int index = static_cast<int>(r.joints.size());
    const char* axis_names[] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) {
      if (j.pre.p(c) != 0) r.lengths.push_back({j.name + "." + axis_names[c], index, false, c});
    }
    r.joints.push_back(j);
    const RigidBodyInertia b = body_of(*child);
    Link l;
    l.name = child->name;
    l.mass = b.mass;
    l.com = b.com;
    l.inertia_com = b.inertia_com;
    r.links.push_back(l);
    moving_link = index;
    pending = Transform{};
    link = child;
  }
  if (r.joints.empty()) throw DescriptionError(file + ": the URDF chain has no revolute joint");
  if (!overrides.empty()) apply_overrides(r, overrides);
  for (const Joint& j : r.joints) {
    if (!(j.limits.acceleration > 0)) {
      throw DescriptionError(file + ": joint '" + j.name +
                             "': URDF has no acceleration limit; give 'acceleration_rad_s2' for it in an overrides "
                             "file (format tauguard-urdf-overrides-1)");
    }
  }
  validate(r);
  return r;
}

RobotDescription load_urdf(const std::string& path, const std::string& overrides) {
  std::ifstream in(path);
  if (!in) throw DescriptionError(path + ": cannot open the URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_urdf_string(ss.str(), path, overrides);
}

}  // namespace tauguard::robot
