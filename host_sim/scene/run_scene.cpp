#include "tauguard/host_sim/scene/run_scene.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "tauguard/formats/robot/payload.hpp"
#include "tauguard/host_sim/can_link/can_sensor_link.hpp"
#include "tauguard/host_sim/can_link/fault_campaign.hpp"
#include "tauguard/formats/common/text.hpp"
#include "tauguard/host_sim/contact/body_regions.hpp"
#include "tauguard/host_sim/contact/force_profile.hpp"
#include "tauguard/host_sim/contact/free_body.hpp"
#include "tauguard/host_sim/contact/obstacle.hpp"
#include "tauguard/host_sim/contact/recorder.hpp"
#include "tauguard/firmware/detector/detector.hpp"
#include "tauguard_robots.hpp"
#include "tauguard/formats/log/log_writer.hpp"
#include "tauguard/host_sim/motion/controller.hpp"
#include "tauguard/host_sim/motion/gains.hpp"
#include "tauguard/formats/trajectory/trajectory_file.hpp"
#include "tauguard/host_sim/plant/plant.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/host_sim/scene/detector_settings.hpp"
#include "tauguard/host_sim/scene/model_error.hpp"

namespace tauguard::sim {
namespace {

namespace det = ::tauguard::detector;

[[noreturn]] void scene_fail(const SceneSpec& s, const std::string& what) { throw SceneError(s.file + ": " + what); }

// The log of what the detector's Input receives (tauguard-log-1), with what a replay needs
// to set the detector up the same way: its K_I and, if the scene chose one, its filter.
template <int N>
std::unique_ptr<calibration::LogWriter> open_log(const SceneSpec& s, const RunOptions& o, const det::Parameters<N>& p,
                                                 bool sensors) {
  calibration::LogHeader h;
  h.robot = s.robot;
  h.control_period_s = s.control_period_s;
  h.dof = N;
  h.has_tau_s = sensors;
  std::string gains;
  for (int j = 0; j < N; ++j) gains += (j ? "," : "") + format_number(p.observer_gain[j]);
  h.metadata = {{"source", "tauguard-sim " + s.file}, {"scene", s.name}, {"seed", std::to_string(s.seed)},
                {"observer_gain", gains}};
  if (!s.velocity_filter.empty()) h.metadata.emplace_back("velocity_filter", s.velocity_filter);
  if (p.payload.mass > 0) h.metadata.emplace_back("tool", robot::payload_text(p.payload));
  if (!s.collisions.empty()) h.metadata.emplace_back("collisions", std::to_string(s.collisions.size()) + " (not collision-free)");
  return std::make_unique<calibration::LogWriter>(o.log_file, h);
}

// ---- the controller ------------------------------------------------------------------------

PidGains controller_gains(const SceneSpec& s, int dof) {
  PidGains g;
  if (s.controller_preset == "lwr_table5_6") {
    g = lwr4_table5_6();
  } else if (s.controller_preset == "lwr_fri_table2_1") {
    g = lwr4_table2_1_fri();
  } else if (s.controller_preset == "puma_table5_2") {
    g = puma560_table5_2();
  } else if (!s.controller_preset.empty()) {
    scene_fail(s, "controller.preset: unknown preset '" + s.controller_preset +
                      "' (lwr_table5_6, lwr_fri_table2_1, puma_table5_2)");
  } else {
    g.kp = g.ki = g.kd = Vec::Zero(dof);
  }
  const auto take = [&](const std::vector<double>& v, Vec& out, const char* key) {
    if (v.empty()) return;
    if (static_cast<int>(v.size()) != dof) {
      scene_fail(s, std::string("controller.") + key + ": expected " + std::to_string(dof) + " gains, got " +
                        std::to_string(v.size()));
    }
    out = Eigen::Map<const Eigen::VectorXd>(v.data(), dof);
  };
  take(s.kp, g.kp, "P");
  take(s.ki, g.ki, "I");
  take(s.kd, g.kd, "D");
  if (g.dof() != dof) scene_fail(s, "controller.preset '" + s.controller_preset + "' is for another robot");
  if (s.controller_kind == "pd") g.ki = Vec::Zero(dof);
  return g;
}

// The nominal friction the controller compensates, at the reference velocity: the
// description's Coulomb levels (smoothed over 0.01 rad/s so that the command has no jump
// at a reversal) plus viscous; for LuGre joints its steady state s(v) + sigma2 v.
Vec nominal_friction(const robot::RobotDescription& r, const Vec& qd) {
  Vec tau(qd.size());
  for (int j = 0; j < qd.size(); ++j) {
    const auto& f = r.joints[static_cast<std::size_t>(j)].friction;
    const double v = qd[j];
    const double smooth = std::tanh(v / 0.01);
    if (f.lugre) {
      const auto& l = *f.lugre;
      const double vs = l.stribeck_velocity > 0 ? l.stribeck_velocity : 1.0;
      const double s = l.coulomb + (l.stiction - l.coulomb) * std::exp(-std::fabs(v) / vs);
      tau[j] = s * smooth + l.sigma2 * v;
    } else {
      tau[j] = (v >= 0 ? f.coulomb_pos : -f.coulomb_neg) * smooth + f.viscous * v;
    }
  }
  return tau;
}

// ---- contacts: the scene's collisions as contact models on the true plant -------------------

struct SceneContact {
  std::unique_ptr<ContactModel> model;
  bool link_frame_direction = false;  // force profiles: the direction turns with the link
  const CollisionSpec* spec = nullptr;
  int index = 0;                      // 1-based collision number
  double active_from = 0, active_to = 0;  // outside it the force is zero: skip the kinematics
  double peak_joint_torque = 0;
};

class ContactTorques final : public ExternalTorque {
 public:
  ContactTorques(const RigidBody& body, std::vector<SceneContact>& contacts) : body_(body), contacts_(contacts) {}

  Vec joint_torque(double t, const Vec& q, const Vec& qd) override {
    Vec tau = Vec::Zero(q.size());
    for (SceneContact& c : contacts_) {
      if (t < c.active_from || t > c.active_to) continue;
      const Eigen::Vector3d f = force(c, t, q, qd);
      if (f.squaredNorm() == 0) continue;
      const ContactSite& site = c.model->site();
      const Vec tj = body_.point_jacobian(q, site.link, site.point).transpose() * f;
      for (int i = 0; i < tj.size(); ++i) c.peak_joint_torque = std::max(c.peak_joint_torque, std::fabs(tj[i]));
      tau += tj;
    }
    return tau;
  }

  Eigen::Vector3d force(const SceneContact& c, double t, const Vec& q, const Vec& qd) const {
    const ContactSite& site = c.model->site();
    const Eigen::Vector3d p = body_.point_position(q, site.link, site.point);
    const Eigen::Vector3d v = body_.point_velocity(q, qd, site.link, site.point);
    Eigen::Vector3d f = c.model->force(t, p, v);
    if (c.link_frame_direction) f = body_.link_pose(q, site.link).linear() * f;
    return f;
  }

 private:
  const RigidBody& body_;
  std::vector<SceneContact>& contacts_;
};

std::vector<SceneContact> make_contacts(const SceneSpec& s, const RigidBody& body, const Trajectory& traj) {
  std::vector<SceneContact> out;
  int index = 0;
  for (const CollisionSpec& c : s.collisions) {
    ++index;
    const std::string where = "collisions[" + std::to_string(index - 1) + "]";
    if (c.link < 1 || c.link > body.dof()) {
      scene_fail(s, where + ".link: " + std::to_string(c.link) + " outside 1.." + std::to_string(body.dof()));
    }
    const ContactSite site{c.link - 1, Eigen::Vector3d(c.point_m[0], c.point_m[1], c.point_m[2])};
    const Eigen::Vector3d dir(c.direction[0], c.direction[1], c.direction[2]);
    const std::string name = "collision " + std::to_string(index);
    SceneContact sc;
    sc.spec = &c;
    sc.index = index;
    sc.active_from = c.start_s;
    if (c.kind == "impulse") {
      auto m = std::make_unique<ForceProfile>(ForceProfile::impulse(name, site, dir, c.peak_N, c.duration_s, c.start_s));
      sc.active_to = m->t_end();
      sc.model = std::move(m);
      sc.link_frame_direction = true;
    } else if (c.kind == "ramp") {
      auto m = std::make_unique<ForceProfile>(
          ForceProfile::ramp(name, site, dir, c.peak_N, c.rise_s, c.hold_s, c.fall_s, c.start_s));
      sc.active_to = m->t_end();
      sc.model = std::move(m);
      sc.link_frame_direction = true;
    } else if (c.kind == "clamp") {
      auto m = std::make_unique<ForceProfile>(ForceProfile::clamp(name, site, dir, c.peak_N, c.rise_s, c.start_s, c.release_s));
      sc.active_to = m->t_end();
      sc.model = std::move(m);
      sc.link_frame_direction = true;
    } else {  // obstacle or strike: the surface where the point is on the reference at start_s
      const Reference r = traj.at(c.start_s);
      const Eigen::Vector3d p0 = body.point_position(r.q, site.link, site.point);
      const Eigen::Vector3d v0 = body.point_velocity(r.q, r.qd, site.link, site.point);
      if (v0.norm() < 1e-3) {
        scene_fail(s, where + ": the contact point moves at " + format_number(v0.norm()) +
                          " m/s on the reference at start_s = " + format_number(c.start_s) +
                          " s; an obstacle is placed across the point's motion, so it needs motion there");
      }
      const BodyRegion* region = nullptr;
      try {
        region = &body_region(c.region);
      } catch (const std::invalid_argument& e) {
        scene_fail(s, where + ".region: " + e.what());
      }
      // Damping ratio 0.5 of the region's own mode (ISO/TS 15066 gives none; our choice).
      const PlaneObstacleSpec spec = body_region_plane(*region, p0, -v0.normalized(), 0.5, c.start_s, c.end_s);
      if (c.kind == "strike") {
        sc.model = std::make_unique<FreeBodyContact>(name, site, spec, region->effective_mass_kg);
      } else {
        sc.model = std::make_unique<PlaneObstacle>(name, site, spec);
      }
      sc.active_to = c.end_s;
    }
    out.push_back(std::move(sc));
  }
  return out;
}

// ---- progress ------------------------------------------------------------------------------

class Progress {
 public:
  Progress(bool on, std::string name, double total) : on_(on), tty_(isatty(2) != 0), name_(std::move(name)), total_(total) {}
  void update(double simulated, double wall) {
    if (!on_ || wall < 2.0) return;  // short runs print nothing
    const int decile = static_cast<int>(10 * simulated / total_);
    if (tty_) {
      if (wall - last_ < 0.5) return;
      last_ = wall;
      std::fprintf(stderr, "\r  simulate %s: %.1f / %.1f s (%3.0f %%), %.1fx real time ", name_.c_str(), simulated,
                   total_, 100 * simulated / total_, simulated / wall);
    } else if (decile > decile_) {  // logs: one line per tenth
      decile_ = decile;
      std::fprintf(stderr, "  simulate %s: %.0f %% (%.1f s simulated, %.1fx real time)\n", name_.c_str(), 10.0 * decile,
                   simulated, simulated / wall);
    }
    printed_ = true;
  }
  void finish() {
    if (printed_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_, tty_;
  std::string name_;
  double total_;
  double last_ = 0;
  int decile_ = 0;
  bool printed_ = false;
};

template <class Arith>
double to_double(typename Arith::Signal s) {
  if constexpr (Arith::kIsFixed) {
    return std::ldexp(static_cast<double>(s.raw), -Arith::kSignalFrac);
  } else {
    return s;
  }
}

template <class Arith>
float to_float(typename Arith::Signal s) {
  return static_cast<float>(to_double<Arith>(s));
}

template <class Arith>
double angle_to_double(typename Arith::Angle a) {
  if constexpr (Arith::kIsFixed) {
    return std::ldexp(static_cast<double>(a), -Arith::kAngleFrac);
  } else {
    return a;
  }
}

// The log row of what the Input carries (bus kCan: the transmitted values, not the plant's).
template <class Arith, int N>
void log_input(calibration::LogWriter& log, double t, const detector::Input<Arith, N>& in, bool sensors) {
  double q[N], tau_m[N], tau_s[N];
  for (int j = 0; j < N; ++j) {
    q[j] = angle_to_double<Arith>(in.q[j]);
    tau_m[j] = to_double<Arith>(in.tau_m[j]);
    tau_s[j] = to_double<Arith>(in.tau_s[j]);
  }
  log.row(t, q, tau_m, sensors ? tau_s : nullptr);
}

// ---- the tool --------------------------------------------------------------------------------

robot::RobotDescription with_tool(robot::RobotDescription r, const std::optional<robot::RigidBodyInertia>& tool) {
  if (tool) robot::attach(r.links.back(), *tool);
  return r;
}


// ---- the run -------------------------------------------------------------------------------

template <class Arith, class Model>
RunResult run_typed(const SceneSpec& s, const RunOptions& o, const det::Parameters<Model::kDof>& defaults) {
  constexpr int N = Model::kDof;
  using Det = det::Detector<Arith, Model>;
  const auto wall_start = std::chrono::steady_clock::now();

  // The scene's tool (a payload of this run) is in the plant, in the controller's model (a
  // robot controller is told its tool) and in the detector's parameters, not in a new robot.
  const robot::RobotDescription nominal = with_tool(robot::load(s.robot_file), s.tool);
  if (nominal.dof() != N) {
    scene_fail(s, "robot " + s.robot_file + " has " + std::to_string(nominal.dof()) + " joints; the detector for '" +
                      s.robot + "' has " + std::to_string(N));
  }
  robot::RobotDescription truth = with_model_error(nominal, s.inertial_error, s.friction_error, s.model_seed.value_or(s.seed));
  if (s.payload_kg) {
    truth = RigidBody::with_payload(truth, *s.payload_kg,
                                    Eigen::Vector3d(s.payload_point_m[0], s.payload_point_m[1], s.payload_point_m[2]));
  }

  if (!s.motor_inertia_kgm2.empty()) {
    if (static_cast<int>(s.motor_inertia_kgm2.size()) != N) {
      scene_fail(s, "plant.motor_inertia_kgm2: expected " + std::to_string(N) + " values, got " +
                        std::to_string(s.motor_inertia_kgm2.size()));
    }
    for (int j = 0; j < N; ++j) truth.links[static_cast<std::size_t>(j)].rotor_inertia += s.motor_inertia_kgm2[static_cast<std::size_t>(j)];
  }

  PlantOptions po;
  po.control_period_s = s.control_period_s;
  if (s.substeps > 0) po.substeps = s.substeps;
  po.sensors.encoder.counts_per_revolution = s.encoder_counts_per_rev;
  po.sensors.torque_sensor.bias = Vec::Constant(N, s.torque_sensor_bias_Nm);
  po.sensors.torque_sensor.noise_stddev = Vec::Constant(N, s.torque_sensor_noise_Nm);
  po.sensors.torque_sensor.hysteresis_width = Vec::Constant(N, s.torque_sensor_hysteresis_Nm);
  po.sensors.torque_sensor.seed = s.seed * 2 + 11;
  po.sensors.motor.seed = s.seed * 2 + 12;
  if (!s.link_coulomb_Nm.empty()) {
    if (static_cast<int>(s.link_coulomb_Nm.size()) != N) {
      scene_fail(s, "plant.link_coulomb_Nm: expected " + std::to_string(N) + " values, got " +
                        std::to_string(s.link_coulomb_Nm.size()));
    }
    po.link_coulomb = Eigen::Map<const Eigen::VectorXd>(s.link_coulomb_Nm.data(), N);
  }
  if (s.flexible) {
    const auto vec = [&](const std::vector<double>& v, const char* field) {
      if (static_cast<int>(v.size()) != N) {
        scene_fail(s, std::string("plant.flexible.") + field + ": expected " + std::to_string(N) + " values, got " +
                          std::to_string(v.size()));
      }
      return Vec(Eigen::Map<const Eigen::VectorXd>(v.data(), N));
    };
    po.flexible = FlexibleJoints{vec(s.flexible->stiffness, "stiffness_Nm_per_rad"),
                                 vec(s.flexible->damping, "damping_Nms_per_rad"),
                                 vec(s.flexible->motor_inertia, "motor_inertia_kgm2"),
                                 s.flexible->sensor_reads_spring_only ? FlexibleJoints::Sensor::kSpring
                                                                      : FlexibleJoints::Sensor::kSpringAndDamper};
  }
  std::optional<Plant> plant_storage;
  try {
    plant_storage.emplace(truth, po);
  } catch (const std::invalid_argument& e) {
    scene_fail(s, std::string("plant: ") + e.what());
  }
  Plant& plant = *plant_storage;

  std::unique_ptr<Trajectory> loaded;
  if (o.trajectory == nullptr) {
    try {
      loaded = load_trajectory(s.trajectory_file, nominal);
    } catch (const std::exception& e) {
      throw SceneError(s.file + ": trajectory: " + e.what());
    }
  }
  const Trajectory* traj = o.trajectory != nullptr ? o.trajectory : loaded.get();
  if (traj->dof() != N) scene_fail(s, "trajectory " + s.trajectory_file + " is for another joint count");

  // The controller compensates with the nominal model (what the robot's controller knows).
  const RigidBody nominal_body(nominal);
  ControllerConfig cc;
  cc.gains = controller_gains(s, N);
  cc.period = s.control_period_s;
  cc.torque_limit = Vec(N);
  for (int j = 0; j < N; ++j) cc.torque_limit[j] = nominal.joints[static_cast<std::size_t>(j)].limits.torque;
  if (s.gravity_compensation) cc.gravity = [&nominal_body](const Vec& q) { return nominal_body.gravity(q); };
  if (s.friction_compensation) cc.friction = [&nominal](const Vec& qd) { return nominal_friction(nominal, qd); };
  PidController controller(cc);

  // The detector: the robot's documented defaults, adjusted by the scene, quantised once.
  auto params = std::make_unique<det::Parameters<N>>(defaults);
  apply_detector_settings(s, *params);
  if (s.tool) params->payload = robot::detector_payload(*s.tool);
  auto config = std::make_unique<det::Config<Arith, N>>(det::quantize<Arith>(*params));
  auto detector = std::make_unique<Det>(*config);
  DetectorTap<Arith, N>* tap = nullptr;
  if (o.detector_tap != nullptr) {
    tap = dynamic_cast<DetectorTap<Arith, N>*>(o.detector_tap);
    if (tap == nullptr) {
      throw std::runtime_error(s.file + ": the detector tap is not one for the " +
                               std::string(Arith::kIsFixed ? "fixed-point" : "double") + " detector of " +
                               std::to_string(N) + " joints this run has");
    }
    tap->configured(*config);
  }
  std::uint8_t enabled_mask = 0;
  RunResult result;
  result.robot = s.robot;
  for (int f = 0; f < det::kNumFamilies; ++f) {
    for (int j = 0; j < N; ++j) {
      if (params->enabled[f][j]) {
        enabled_mask = static_cast<std::uint8_t>(enabled_mask | (1u << f));
        result.plot.joints_per_family[static_cast<std::size_t>(f)][static_cast<std::size_t>(j)] = true;
      }
    }
  }

  std::vector<SceneContact> contacts = make_contacts(s, plant.model(), *traj);
  ContactTorques contact_torques(plant.model(), contacts);
  ContactRecorder recorder(static_cast<int>(contacts.size()));

  const double T = s.control_period_s;
  const double duration = o.duration_s > 0 ? o.duration_s : (s.duration_s > 0 ? s.duration_s : traj->duration() + 1.0);
  const auto cycles = static_cast<std::uint64_t>(std::llround(duration / T));
  const std::string reaction = o.can_faults != nullptr ? "none" : (o.reaction.empty() ? s.reaction : o.reaction);
  if (o.can_faults != nullptr && o.bus != SensorBus::kCan) scene_fail(s, "fault injection needs the CAN bus");
  std::unique_ptr<CanSensorLink<Arith, N>> link;
  if (o.bus == SensorBus::kCan) {
    CanLinkConfig lc = can_link_config_for(T, s.seed);
    lc.reseal_corruption = o.can_faults != nullptr && o.can_faults->reseal_control();
    link = std::make_unique<CanSensorLink<Arith, N>>(lc);
  }
  const int stride = o.record_trace ? static_cast<int>(std::max<std::uint64_t>(1, cycles / std::max(1, o.trace_points))) : 0;
  result.trace = Trace(N, stride > 0 ? stride : 1);
  Scorer scorer(N, T, s.grace_s, enabled_mask);
  for (int f = 0; f < det::kNumFamilies; ++f) {
    std::uint32_t joints = 0;
    for (int j = 0; j < N; ++j) {
      if (params->enabled[f][j]) joints |= 1u << j;
    }
    if (joints != 0) scorer.watch(f, joints);
  }
  Progress progress(o.progress, s.name, static_cast<double>(cycles) * T);

  const Reference r0 = traj->at(0.0);
  plant.reset(r0.q, r0.qd);
  Vec q_previous = plant.measure().q_encoder;
  const std::unique_ptr<calibration::LogWriter> log =
      o.log_file.empty() ? nullptr : open_log(s, o, *params, plant.measure().tau_s.has_value());
  Vec hold_q = r0.q;
  typename Det::InputT in;
  if (o.can_faults != nullptr) o.can_faults->begin_run(T);
  for (std::uint64_t k = 0; k < cycles; ++k) {
    const double t = static_cast<double>(k) * T;
    const Measurement& m = plant.measure();
    std::uint32_t bus_code = 0;
    std::int64_t reaches = -1;
    if (link) {
      const hal::inprocess::CommError* inject = o.can_faults != nullptr ? o.can_faults->before_cycle(k) : nullptr;
      bus_code = link->exchange(k, m, in, inject, reaches);
      in.reset = o.can_faults != nullptr && o.can_faults->reset_now(k);
      if (bus_code != 0) ++result.can_fault_cycles;
    } else {
      in.sequence = static_cast<std::uint32_t>(k + 1);
      for (int j = 0; j < N; ++j) {
        in.q[j] = Arith::angle(m.q_encoder[j]);
        in.tau_m[j] = Arith::signal(m.tau_m[j]);
        in.tau_s[j] = Arith::signal(m.tau_s ? (*m.tau_s)[j] : 0.0);
      }
    }
    const auto& out = detector->step(in);
    if (tap != nullptr) tap->cycle(in, out);
    if (link) {
      link->publish(out);
      if (o.can_faults != nullptr) {
        CanCycleObservation ob;
        ob.code = bus_code;
        ob.reaches = reaches;
        ob.fresh = in.sequence == static_cast<std::uint32_t>(k + 1);
        ob.payload_ok = link->payload_matches(in);
        ob.safe_output = out.safe_output;
        ob.faults_latched_hal = (out.latched_faults & det::kFaultHalCheck) != 0;
        ob.latched_faults = out.latched_faults;
        ob.collision_now = out.collision_now;
        ob.stop_heard = link->stop_heard();
        o.can_faults->after_step(k, ob);
      }
    }
    if (log) {
      if (link) {
        log_input(*log, t, in, m.tau_s.has_value());
      } else {
        log->row(t, m.q_encoder.data(), m.tau_m.data(), m.tau_s ? m.tau_s->data() : nullptr);
      }
    }
    scorer.cycle(t, out.crossed, out.collision_now, out.candidate_joint);
    if (out.faults != 0) {
      result.faults_seen |= out.faults;
      ++result.fault_cycles;
    }
    if (stride > 0 && result.trace.wants(k)) {
      TraceSample ts;
      ts.t = t;
      for (int j = 0; j < N; ++j) {
        const auto u = static_cast<std::size_t>(j);
        ts.r[u] = to_float<Arith>(out.r[j]);
        ts.r_s[u] = to_float<Arith>(out.r_s[j]);
        ts.tau_c[u] = to_float<Arith>(out.tau_c[j]);
        ts.tau_ext[u] = static_cast<float>(plant.tau_ext_mean()[j]);
        for (int f = 0; f < det::kNumFamilies; ++f) {
          ts.lower[static_cast<std::size_t>(f)][u] = to_float<Arith>(out.lower[f][j]);
          ts.upper[static_cast<std::size_t>(f)][u] = to_float<Arith>(out.upper[f][j]);
        }
      }
      result.trace.add(ts);
    }
    // The reaction: on the detector's collision; over CAN, when the joint modules took the
    // stop broadcast (one cycle later, and for a fault as well: the drives brake on any stop).
    const bool stop_now = link ? link->stop_heard() : out.collision;
    if (!result.reacted && stop_now && reaction != "none") {
      result.reacted = true;
      result.reaction_time_s = t;
      hold_q = m.q_encoder;
    }

    // The controller: velocity by backward difference of the encoder.
    const Vec qd_est = k == 0 ? Vec(Vec::Zero(N)) : Vec((m.q_encoder - q_previous) / T);
    q_previous = m.q_encoder;
    Vec tau;
    if (result.reacted && reaction == "gravity") {
      tau = nominal_body.gravity(m.q_encoder);
    } else if (result.reacted) {  // stop: hold where the robot was when the collision was declared
      tau = controller.update(Reference{hold_q, Vec::Zero(N), Vec::Zero(N)}, m.q_encoder, qd_est);
    } else {
      tau = controller.update(traj->at(t), m.q_encoder, qd_est);
    }
    plant.step(tau, &contact_torques);

    // Ground truth at the end of the period, on the true state; contacts with a state of
    // their own (a struck free body) advance to it.
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const double tc = plant.time();
      double f = 0;
      if (tc >= contacts[c].active_from && tc <= contacts[c].active_to) {
        const ContactSite& site = contacts[c].model->site();
        contacts[c].model->advance(tc, plant.model().point_position(plant.q(), site.link, site.point),
                                   plant.model().point_velocity(plant.q(), plant.qd(), site.link, site.point));
        f = contact_torques.force(contacts[c], tc, plant.q(), plant.qd()).norm();
      }
      result.peak_contact_force_N = std::max(result.peak_contact_force_N, f);
      recorder.record(static_cast<int>(c), tc, f);
    }
    if ((k & 1023) == 0) {
      progress.update(t, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    }
  }
  progress.finish();
  if (log) log->close();
  if (o.can_faults != nullptr) o.can_faults->end_run();
  if (link) result.can_frames = link->frames_forwarded();

  // One event per collision of the scene, from its first to its last sample in contact.
  std::vector<CollisionEvent> events;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const auto evs = recorder.events(static_cast<int>(c));
    if (evs.empty()) {
      std::fprintf(stderr, "tauguard-sim: %s: collision %d (%s on link %d at %.3f s) never touched the robot; not scored\n",
                   s.name.c_str(), contacts[c].index, contacts[c].spec->kind.c_str(), contacts[c].spec->link,
                   contacts[c].spec->start_s);
      continue;
    }
    CollisionEvent e;
    e.index = contacts[c].index;
    e.link = contacts[c].spec->link;
    e.kind = contacts[c].spec->kind;
    e.start_s = evs.front().t_start;
    e.end_s = evs.back().t_end;
    for (const auto& ev : evs) e.peak_force_N = std::max(e.peak_force_N, ev.peak);
    e.peak_joint_torque_Nm = contacts[c].peak_joint_torque;
    events.push_back(e);
  }
  result.score = scorer.finish(std::move(events));
  result.cycles = cycles;
  result.simulated_s = static_cast<double>(cycles) * T;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

template <class Arith>
RunResult dispatch(const SceneSpec& s, const RunOptions& o) {
#define TAUGUARD_RUN(name) \
  if (s.robot == #name) return run_typed<Arith, det::models::name::Model<Arith>>(s, o, det::robots::name::kDefaults);
  TAUGUARD_ROBOTS(TAUGUARD_RUN)
#undef TAUGUARD_RUN
  scene_fail(s, "robot: no detector is built for robot '" + s.robot + "' (from " + s.robot_file + "); supported: " +
                    supported_robots());
}

}  // namespace

const char* supported_robots() { return det::kRobotNames; }

bool is_built_robot(const std::string& name) {
#define TAUGUARD_IS(robot) \
  if (name == #robot) return true;
  TAUGUARD_ROBOTS(TAUGUARD_IS)
#undef TAUGUARD_IS
  return false;
}

RunResult run_scene(const SceneSpec& scene, const RunOptions& options) {
  return options.fixed_point ? dispatch<det::FixedArith>(scene, options) : dispatch<det::DoubleArith>(scene, options);
}

}  // namespace tauguard::sim
