// URDF serial chains of revolute joints (a chosen chain of a tree), read with urdfdom.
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

const char* joint_type_name(int type) {
  static const char* names[] = {"unknown", "revolute", "continuous", "prismatic", "floating", "planar", "fixed"};
  return type >= 0 && type <= urdf::Joint::FIXED ? names[type] : "unknown";
}

bool is_moving(const urdf::Joint& j) { return j.type != urdf::Joint::FIXED; }

// The overrides file, read before the chain is walked (it may choose the chain's ends) and
// applied after (its joints are the chain's).
struct Overrides {
  std::string path;
  YAML::Node root;
};

Overrides read_overrides(const std::string& path) {
  Overrides o{path, {}};
  if (path.empty()) return o;
  try {
    o.root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw DescriptionError(path + ": cannot open the URDF overrides file");
  } catch (const YAML::Exception& e) {
    throw DescriptionError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  const Field root(o.root, "", &o.path, formats::raise_as<DescriptionError>);
  root.only_keys({"format", "gravity", "base_link", "tip_link", "joints"});
  if (root["format"].text() != "tauguard-urdf-overrides-1") {
    root["format"].fail("unsupported format '" + root["format"].text() + "' (expected tauguard-urdf-overrides-1)");
  }
  return o;
}

// One end of the chain as chosen: the link's name and where it was written, for messages
// ("tip_link 'tool1' (from ur5e_urdf_overrides.yaml)").
struct ChainEnd {
  std::string name;
  std::string what;  // "base_link 'x'" plus where it came from; empty for the default
};

ChainEnd chain_end(const char* key, const std::string& from_caller, const Overrides& o) {
  std::string from_file;
  if (!o.path.empty()) {
    const Field root(o.root, "", &o.path, formats::raise_as<DescriptionError>);
    if (root.has(key)) from_file = root[key].text();
    if (!from_file.empty() && !from_caller.empty() && from_file != from_caller) {
      root[key].fail("'" + from_file + "', but the caller chose '" + from_caller + "'");
    }
  }
  if (!from_caller.empty()) return {from_caller, std::string(key) + " '" + from_caller + "'"};
  if (!from_file.empty()) return {from_file, std::string(key) + " '" + from_file + "' (from " + o.path + ")"};
  return {};
}

void apply_overrides(RobotDescription& r, const Overrides& o) {
  if (o.path.empty()) return;
  const Field root(o.root, "", &o.path, formats::raise_as<DescriptionError>);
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

// The first moving joint in the subtree below `link` (depth first), or null.
urdf::JointConstSharedPtr moving_joint_below(const urdf::Link& link) {
  std::vector<const urdf::Link*> todo{&link};
  while (!todo.empty()) {
    const urdf::Link* l = todo.back();
    todo.pop_back();
    for (std::size_t c = 0; c < l->child_joints.size(); ++c) {
      if (is_moving(*l->child_joints[c])) return l->child_joints[c];
      todo.push_back(l->child_links[c].get());
    }
  }
  return nullptr;
}

// The chain: its end links and the joints from the base link to the tip link, base first.
struct ChainPath {
  urdf::LinkConstSharedPtr base, tip;
  std::vector<urdf::JointConstSharedPtr> joints;
  std::string text() const { return "from '" + base->name + "' to '" + tip->name + "'"; }
};

ChainPath chain_path(const urdf::ModelInterface& model, const std::string& file, const ChainEnd& base_end,
                     const ChainEnd& tip_end) {
  auto find = [&](const ChainEnd& end) {
    urdf::LinkConstSharedPtr l = model.getLink(end.name);
    if (!l) throw DescriptionError(file + ": " + end.what + ": no link of that name in the URDF");
    return l;
  };
  ChainPath c;
  c.base = base_end.name.empty() ? model.getRoot() : find(base_end);
  if (!tip_end.name.empty()) {
    c.tip = find(tip_end);
    // Up from the tip: in a tree the way to the base is unique, when the base is above it.
    for (urdf::LinkConstSharedPtr l = c.tip; l != c.base; l = l->getParent()) {
      if (!l->getParent()) {
        throw DescriptionError(file + ": " + tip_end.what + ": not below the base link '" + c.base->name +
                               "' (the chain runs from the base link down to the tip link)");
      }
      c.joints.insert(c.joints.begin(), l->parent_joint);
    }
    return c;
  }
  // Down from the base along the only branch with moving joints; what hangs off it through
  // fixed joints alone is merged, or belongs to the base.
  for (urdf::LinkConstSharedPtr l = c.base;;) {
    std::vector<std::size_t> moving;
    for (std::size_t k = 0; k < l->child_joints.size(); ++k) {
      if (is_moving(*l->child_joints[k]) || moving_joint_below(*l->child_links[k])) moving.push_back(k);
    }
    if (moving.empty()) {
      c.tip = l;
      return c;
    }
    if (moving.size() > 1) {
      std::string names;
      for (std::size_t k : moving) names += (names.empty() ? "'" : ", '") + l->child_joints[k]->name + "'";
      throw DescriptionError(file + ": link '" + l->name + "': not a serial chain: its child joints " + names +
                             " each lead to moving joints; choose the chain's last link with tip_link (in the "
                             "tauguard-urdf-overrides-1 file)");
    }
    c.joints.push_back(l->child_joints[moving.front()]);
    l = l->child_links[moving.front()];
  }
}

// Merges into `target` every body rigidly attached to `link` off the chain (its children
// other than through `next`, the chain's next joint), `link_to_target` mapping link
// coordinates to the target's frame. A moving joint there would move a body the serial
// model cannot carry.
void merge_attached(const urdf::ModelInterface& model, const std::string& file, const urdf::Link& link,
                    const urdf::Joint* next, const Transform& link_to_target, Link& target, const std::string& chain) {
  std::vector<std::pair<const urdf::Link*, Transform>> todo{{&link, link_to_target}};
  while (!todo.empty()) {
    const auto [l, to_target] = todo.back();
    todo.pop_back();
    for (const auto& j : l->child_joints) {
      if (j.get() == next) continue;
      if (is_moving(*j)) {
        throw DescriptionError(file + ": joint '" + j->name + "' (" + joint_type_name(j->type) +
                               "): moves a body off the chain " + chain + " (it hangs from link '" + l->name +
                               "', which link '" + target.name +
                               "' carries); tauguard models one serial chain and would leave that body out");
      }
      const Transform child_to_target = to_target * to_transform(j->parent_to_joint_origin_transform);
      const urdf::LinkConstSharedPtr child = model.getLink(j->child_link_name);
      attach(target, moved(body_of(*child), child_to_target));
      todo.emplace_back(child.get(), child_to_target);
    }
  }
}

// Appends the moving joint `uj` (`pre`: its origin from the previous moving link's frame, or
// the base's) and the link it moves, `child`; returns the link's index.
int append_moving_joint(RobotDescription& r, const urdf::Joint& uj, const urdf::Link& child, const Transform& pre,
                        const std::string& file) {
  if (uj.type != urdf::Joint::REVOLUTE && uj.type != urdf::Joint::CONTINUOUS) {
    throw DescriptionError(file + ": joint '" + uj.name + "': unsupported joint type '" + joint_type_name(uj.type) +
                           "' (tauguard models revolute and continuous joints; fixed joints are merged)");
  }
  Joint j;
  j.name = uj.name;
  j.pre = pre;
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
  const RigidBodyInertia b = body_of(child);
  Link l;
  l.name = child.name;
  l.mass = b.mass;
  l.com = b.com;
  l.inertia_com = b.inertia_com;
  r.links.push_back(l);
  return index;
}

}  // namespace

RobotDescription load_urdf_string(const std::string& xml, const std::string& file, const std::string& overrides_path,
                                  const UrdfChain& choice) {
  const Overrides overrides = read_overrides(overrides_path);
  const ChainEnd base_end = chain_end("base_link", choice.base_link, overrides);
  const ChainEnd tip_end = chain_end("tip_link", choice.tip_link, overrides);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw DescriptionError(file + ": not a valid URDF document (urdfdom could not parse it)");
  RobotDescription r;
  r.file = file;
  r.name = identifier(model->getName());
  r.convention = "urdf";

  const ChainPath found = chain_path(*model, file, base_end, tip_end);
  const auto& path = found.joints;
  const std::string chain = found.text();
  Transform pending;  // fixed transforms since the last moving joint (or the base)
  int moving_link = -1;  // index of the link that rigidly attached bodies merge into
  for (std::size_t k = 0; k < path.size(); ++k) {
    const urdf::Joint& uj = *path[k];
    const urdf::LinkConstSharedPtr child = model->getLink(uj.child_link_name);
    const Transform origin = to_transform(uj.parent_to_joint_origin_transform);
    if (uj.type == urdf::Joint::FIXED) {
      pending = pending * origin;  // child frame -> moving link frame (or base frame)
      if (moving_link >= 0) attach(r.links[static_cast<std::size_t>(moving_link)], moved(body_of(*child), pending));
    } else {
      moving_link = append_moving_joint(r, uj, *child, pending * origin, file);
      pending = Transform{};
    }
    // Before the first moving joint everything hangs from the fixed base and does not matter.
    if (moving_link >= 0) {
      const urdf::Joint* next = k + 1 < path.size() ? path[k + 1].get() : nullptr;
      merge_attached(*model, file, *child, next, pending, r.links[static_cast<std::size_t>(moving_link)], chain);
    }
  }
  if (r.joints.empty()) throw DescriptionError(file + ": the URDF chain " + chain + " has no revolute joint");
  apply_overrides(r, overrides);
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

RobotDescription load_urdf(const std::string& path, const std::string& overrides, const UrdfChain& chain) {
  std::ifstream in(path);
  if (!in) throw DescriptionError(path + ": cannot open the URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_urdf_string(ss.str(), path, overrides, chain);
}

}  // namespace tauguard::robot
