#include "tauguard/formats/robot/rigid_body_fields.hpp"

namespace tauguard::robot {

using formats::Field;

Eigen::Matrix3d read_inertia(const Field& I) {
  I.only_keys({"xx", "yy", "zz", "xy", "xz", "yz"});
  const double xx = I["xx"].number(), yy = I["yy"].number(), zz = I["zz"].number();
  const double xy = I["xy"].number(), xz = I["xz"].number(), yz = I["yz"].number();
  Eigen::Matrix3d m;
  m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return m;
}

RigidBodyInertia read_rigid_body(const Field& f) {
  f.only_keys({"name", "mass", "com", "inertia_com", "source"});
  RigidBodyInertia b;
  b.mass = f["mass"].number();
  const auto c = f["com"].numbers(3);
  b.com = {c[0], c[1], c[2]};
  b.inertia_com = read_inertia(f["inertia_com"]);
  if (const auto problem = rigid_body_problem(b)) f[problem->field].fail(problem->what);
  return b;
}

}  // namespace tauguard::robot
