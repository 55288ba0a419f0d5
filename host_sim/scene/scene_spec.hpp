// A scene: one robot, its controller and trajectory, the plant's imperfections, the
// detector's configuration and the collisions to apply; read from a tauguard-scene-1 YAML
// file (docs/host-sim.md documents every field). Paths in the file are relative to it. A
// scene may name a `base` scene and give only what differs from it.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/formats/robot/description.hpp"
#include "tauguard/host_sim/scene/reference.hpp"

namespace tauguard::sim {

// A bad scene file: the message names the file, the field and the value.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CollisionSpec {
  std::string kind;  // impulse | ramp | clamp | obstacle | strike
  int link = 0;      // 1-based
  std::array<double, 3> point_m{};     // contact point in the link's frame
  std::array<double, 3> direction{};   // profiles: force direction in the link's frame (it turns with the link)
  double start_s = 0;
  double peak_N = 0;                    // profiles
  double duration_s = 0;                // impulse: half-sine length
  double rise_s = 0, hold_s = 0, fall_s = 0;  // ramp; clamp uses rise_s and release_s
  double release_s = 0;
  // Obstacle (a fixed body region, ISO/TS 15066) or strike (the region as a free mass that
  // the robot pushes away): its surface is placed where the contact point is on the
  // reference trajectory at start_s, across the point's motion there; present from start_s
  // until end_s.
  std::string region;
  double end_s = 0;
};

struct SceneSpec {
  std::string file;  // path read from
  std::string base_file;  // `base`: the scene this one is laid over (resolved path), or empty
  std::string name;
  std::string description;
  std::string robot_file;  // resolved path
  // The detector's model (one run_scene has a detector for: supported_robots()): the robot
  // file's stem, or detector.model.
  std::string robot;
  double control_period_s = 1e-3;
  double duration_s = 0;  // 0: the trajectory's duration plus 1 s
  unsigned long long seed = 1;  // sensor noise, and the model error unless model_seed is set
  // The model error's seed (the file's `robot_seed`; campaigns set it too): one robot
  // under runs of other sensor noise.
  std::optional<unsigned long long> model_seed;

  // Model error: the true plant is the description with every link's mass, first
  // moments, inertia and rotor inertia scaled by (1 + u), and every friction level by
  // (1 + v), u, v uniform in [-inertial, inertial] and [-friction, friction] (seeded).
  double inertial_error = 0, friction_error = 0;

  // Plant imperfections.
  int substeps = 0;  // 0: the plant's default
  double encoder_counts_per_rev = 1 << 20;
  double torque_sensor_bias_Nm = 0, torque_sensor_noise_Nm = 0, torque_sensor_hysteresis_Nm = 0;
  std::vector<double> link_coulomb_Nm;  // extra link-side Coulomb friction of the true plant
  // Extra rotor inertia of the true plant (link side, kg m^2), on the motor side of the
  // torque sensor, that the detector's model does not know (the LWR's is not published).
  std::vector<double> motor_inertia_kgm2;
  // Flexible joints of the true plant (eq. 2.1): per joint stiffness K (N m/rad), damping D
  // (N m s/rad) and motor inertia B (kg m^2, link side, replacing the rotor inertia).
  struct Flexible {
    std::vector<double> stiffness, damping, motor_inertia;
    bool sensor_reads_spring_only = false;  // plant.flexible.sensor: spring (eq. 2.1's tau_J)
  };
  std::optional<Flexible> flexible;
  // The tool the robot holds in this run (`tool`): a rigid body in the last link's frame, in
  // the plant and the controller's model, and given to the detector as its payload
  // (Parameters::payload): known, unlike plant.payload below.
  std::optional<robot::RigidBodyInertia> tool;
  std::optional<double> payload_kg;     // point mass at payload_point_m of the last link
  std::array<double, 3> payload_point_m{};

  std::string trajectory_file;  // resolved path

  std::string controller_kind = "pd";  // pd | pid
  std::string controller_preset;       // a named preset of host_sim/motion, or empty
  std::vector<double> kp, ki, kd;      // explicit gains (override the preset)
  bool gravity_compensation = true, friction_compensation = true;

  // Detector.
  std::string velocity_filter;  // name of a generated filter, or empty for the defaults'
  std::map<std::string, std::vector<int>> families;  // family -> joints (1-based); empty: defaults
  std::map<std::string, std::vector<double>> family_parameters;  // e.g. constant_beta -> per joint
  std::string combination = "any";
  // detector.calibration: a tauguard-calibration-1 file (resolved path; empty: none), applied
  // after the robot's defaults and before the scene's own detector.parameters.
  std::string calibration_file;
  std::string reaction = "none";  // none | stop | gravity
  double grace_s = 1.0;  // s after a contact ends in which crossings still count as its detection

  std::vector<CollisionSpec> collisions;

  // Published results of this experiment (the `reference` block), one entry per collision;
  // a derived scene that replaces the collisions drops its base's.
  std::optional<ReferenceResults> reference;
};

SceneSpec load_scene(const std::string& path);

}  // namespace tauguard::sim
