// The robot description every tauguard tool works from: a serial chain of revolute joints,
// each link with its inertial data, limits and friction, in the link frames of the
// description's own convention (modified DH, standard DH or URDF joint frames).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tauguard::robot {

// A bad description: the message names the file, the field, the link and the value.
class DescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Transform operator*(const Transform& o) const { return {R * o.R, R * o.p + p}; }
};

// Rotations by an angle within 1e-9 rad of a multiple of 90 degrees use exact 0 and +-1,
// so that a 90 degree twist never leaves a 6e-17 in the model.
double snapped_sin(double angle);
double snapped_cos(double angle);
Transform rot_x(double angle);
Transform rot_z(double angle);
Transform trans(double x, double y, double z);
// Entries within 1e-12 of 0 or +-1 set exactly (for rotations read from URDF rpy).
void snap_rotation(Eigen::Matrix3d& R);

struct JointLimits {
  double position_min = 0, position_max = 0;  // rad
  double velocity = 0;                        // rad/s, symmetric
  double acceleration = 0;                    // rad/s^2, symmetric
  double torque = 0;                          // N m, symmetric
};

struct LuGre {
  double sigma0 = 0;  // bristle stiffness, N m/rad
  double sigma1 = 0;  // bristle damping, N m s/rad
  double sigma2 = 0;  // viscous, N m s/rad
  double coulomb = 0; // F_c, N m
  double stiction = 0;  // F_s, N m
  double stribeck_velocity = 0;  // v_s, rad/s
};

// Gaz et al. (IEEE RA-L 4(4), 2019, the friction model of their Panda identification; the
// same formula as matlab/dyn_model_panda/get_FrictionTorque.m of their repository
// marcocognetti/FrankaEmikaPandaDynModel): a smooth Coulomb-like law without a dead band,
// centred at qd = -phi3 and offset so that it is zero at rest,
//   tau_f(qd) = phi1 / (1 + exp(-phi2 (qd + phi3))) - phi1 / (1 + exp(-phi2 phi3)),
// with the sign of the other kinds (the torque the joint needs to move at qd, added to
// M qdd + C qd + g). It rises monotonically from -phi1 s0 (qd -> -inf) to phi1 (1 - s0)
// (qd -> +inf), s0 = 1 / (1 + exp(-phi2 phi3)), with the slope phi1 phi2 / 4 at its centre
// (docs/robot-description.md; the detector's evaluation: docs/detector.md, "Friction").
struct Sigmoid {
  double phi1 = 0;  // N m, the span between the two limits (>= 0)
  double phi2 = 0;  // s/rad, steepness (> 0)
  double phi3 = 0;  // rad/s, the centre sits at qd = -phi3
};

// Link-side friction. Coulomb with separate levels per direction (thesis eq. 2.7, 2.8):
// tau_fr = coulomb_pos for qd > 0 and coulomb_neg (<= 0) for qd < 0, plus viscous * qd.
// A joint may carry a richer law besides, LuGre or the sigmoid (not both); the Coulomb and
// viscous values stay its plain approximation (what tools without that law read).
struct Friction {
  double coulomb_pos = 0;
  double coulomb_neg = 0;
  double viscous = 0;
  std::optional<LuGre> lugre;
  std::optional<Sigmoid> sigmoid;
};

// Classical inertial parameters of one link, about the link frame origin, in the order
// used everywhere in tauguard (after Khalil and Dombre).
enum Param : int { XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M, IA, kParamsPerLink };
const char* param_name(int p);
std::optional<int> param_from_name(const std::string& s);

struct Link {
  std::string name;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the link frame, m
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  // about the COM, link-frame axes
  double rotor_inertia = 0;  // link-side rotor inertia Ia, kg m^2
  // Set when the description declares this link's inertia lumped (not a rigid body):
  // then only m >= 0 and a positive semi-definite inertia are required.
  std::optional<std::string> lumped_reason;
  // Set for a model made from identified base parameters (dynamics/identified_model.hpp):
  // the classical parameters exactly as solved, which classical() then returns as they are
  // (mass, com and inertia_com hold their rigid-body reading; converting back and forth
  // would leave 1e-19 where the identification has an exact zero).
  std::optional<std::array<double, kParamsPerLink>> identified_classical;

  // The 11 classical parameters [XX XY XZ YY YZ ZZ MX MY MZ M Ia].
  std::array<double, kParamsPerLink> classical() const;
};

// A rigid body's inertia expressed in some frame: mass, centre of mass and the inertia
// about the centre of mass with that frame's axes. Used to merge bodies into a link (a
// URDF's fixed children, a tool held at the flange).
struct RigidBodyInertia {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();
};
// `b` given in frame B, expressed in frame A, where `b_to_a` maps B coordinates to A.
RigidBodyInertia moved(const RigidBodyInertia& b, const Transform& b_to_a);
// The two bodies as one (both in the same frame): the mass adds, the COM is the weighted
// mean and each inertia moves to the common COM by the parallel-axis theorem.
RigidBodyInertia combined(const RigidBodyInertia& a, const RigidBodyInertia& b);
// Adds `body` (in the link's frame) to the link's mass, COM and inertia.
void attach(Link& link, const RigidBodyInertia& body);
// Why `b` is not a physically consistent rigid body (finite, m > 0, inertia about the COM
// positive-definite and satisfying the triangle inequality I1 + I2 >= I3): the field
// ("mass", "com" or "inertia_com") and the reason; nothing if it is one.
struct BodyProblem {
  std::string field, what;
};
std::optional<BodyProblem> rigid_body_problem(const RigidBodyInertia& b);
// Why `s` is not a friction law (phi1 >= 0 and phi2 > 0, every phi finite): the field
// ("phi1", "phi2" or "phi3") and the reason; nothing if it is one. The readers report it at
// the line of the field, validate() for descriptions made in code.
std::optional<BodyProblem> sigmoid_problem(const Sigmoid& s);

struct Joint {
  std::string name;
  Transform pre;          // parent link frame -> joint frame before the rotation
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  Transform post;         // rotated joint frame -> this link's frame
  JointLimits limits;
  Friction friction;
};

// A scalar length of the kinematics that base-parameter formulas are written in (d3 or
// a2 for DH, a URDF origin component), with where it sits.
struct LengthRef {
  std::string name;
  int joint = 0;
  bool in_post = false;
  int component = 0;
};

struct RobotDescription {
  std::string name;
  std::string file;        // path it was read from
  std::string convention;  // "modified_dh", "standard_dh" or "urdf"
  std::vector<Joint> joints;
  std::vector<Link> links;  // links[i] moves with joints[i]
  Eigen::Vector3d gravity{0, 0, -9.81};  // in the base frame, m/s^2
  // known_zero[i][p]: classical parameter p of link i is zero by structure (Table 2.5).
  std::vector<std::array<bool, kParamsPerLink>> known_zero;
  std::vector<LengthRef> lengths;

  int dof() const { return static_cast<int>(joints.size()); }
  // Classical parameter vector, link after link, with the known zeros applied.
  Eigen::VectorXd classical_parameters() const;
  std::string parameter_label(int index) const;  // e.g. "ZZ1"
  double length(const LengthRef& l) const;
  void set_length(const LengthRef& l, double v);
};

// Physical consistency and completeness checks; throws DescriptionError.
void validate(const RobotDescription& robot);

}  // namespace tauguard::robot
