#include "scene/scene_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "common/text.hpp"
#include "robot/yaml_fields.hpp"
#include "scene/yaml_file.hpp"

namespace tauguard::sim {
namespace {

using robot::Field;

std::string resolve(const std::string& scene_file, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return rel;
  return (std::filesystem::path(scene_file).parent_path() / p).lexically_normal().string();
}

using yaml_file::non_negative;
using yaml_file::positive;

std::vector<double> number_list(const Field& f) {
  if (!f.is_sequence()) f.fail("expected a list of numbers");
  return f.numbers(f.size());
}

std::array<double, 3> vec3(const Field& f) {
  const auto v = f.numbers(3);
  return {v[0], v[1], v[2]};
}

const std::set<std::string> kFamilies = {"constant",        "constant_sensor", "model_based",
                                         "velocity",        "velocity_sensor", "time_variant"};

CollisionSpec collision(const Field& c) {
  CollisionSpec s;
  s.kind = c["kind"].text();
  const int link = static_cast<int>(c["link"].number());
  if (link < 1 || link != c["link"].number()) c["link"].fail("must be a link number >= 1, got " + c["link"].text());
  s.link = link;
  s.point_m = vec3(c["point_m"]);
  s.start_s = non_negative(c["start_s"]);
  if (s.kind == "impulse" || s.kind == "ramp" || s.kind == "clamp") {
    s.direction = vec3(c["direction"]);
    const double n2 = s.direction[0] * s.direction[0] + s.direction[1] * s.direction[1] + s.direction[2] * s.direction[2];
    if (!(n2 > 0)) c["direction"].fail("must not be zero");
    s.peak_N = positive(c["peak_N"]);
    if (s.kind == "impulse") {
      c.only_keys({"kind", "link", "point_m", "start_s", "direction", "peak_N", "duration_s"});
      s.duration_s = positive(c["duration_s"]);
    } else if (s.kind == "ramp") {
      c.only_keys({"kind", "link", "point_m", "start_s", "direction", "peak_N", "rise_s", "hold_s", "fall_s"});
      s.rise_s = positive(c["rise_s"]);
      s.hold_s = non_negative(c["hold_s"]);
      s.fall_s = positive(c["fall_s"]);
    } else {
      c.only_keys({"kind", "link", "point_m", "start_s", "direction", "peak_N", "rise_s", "release_s"});
      s.rise_s = positive(c["rise_s"]);
      s.release_s = positive(c["release_s"]);
      if (s.release_s <= s.start_s + s.rise_s) {
        c["release_s"].fail("must come after start_s + rise_s = " + format_number(s.start_s + s.rise_s));
      }
    }
  } else if (s.kind == "obstacle" || s.kind == "strike") {
    c.only_keys({"kind", "link", "point_m", "start_s", "region", "end_s"});
    s.region = c["region"].text();
    s.end_s = positive(c["end_s"]);
    if (s.end_s <= s.start_s) c["end_s"].fail("must come after start_s = " + format_number(s.start_s));
  } else {
    c["kind"].fail("unknown collision kind '" + s.kind + "' (impulse, ramp, clamp, obstacle or strike)");
  }
  return s;
}

SceneSpec parse(const YAML::Node& doc, const std::string& path) {
  const Field root(doc, "", &path);
  root.only_keys({"format", "name", "description", "robot", "control_period_s", "duration_s", "seed", "model_error",
                  "plant", "trajectory", "controller", "detector", "reaction", "grace_s", "collisions"});
  if (root["format"].text() != "tauguard-scene-1") {
    root["format"].fail("expected 'tauguard-scene-1', got '" + root["format"].text() + "'");
  }
  SceneSpec s;
  s.file = path;
  s.name = root["name"].text();
  if (root.has("description")) s.description = root["description"].text();
  s.robot_file = resolve(path, root["robot"].text());
  s.robot = std::filesystem::path(s.robot_file).stem().string();
  s.control_period_s = positive(root["control_period_s"]);
  if (root.has("duration_s")) s.duration_s = positive(root["duration_s"]);
  if (root.has("seed")) {
    const double seed = root["seed"].number();
    if (seed < 0 || seed != static_cast<double>(static_cast<unsigned long long>(seed))) {
      root["seed"].fail("must be a whole number >= 0, got " + root["seed"].text());
    }
    s.seed = static_cast<unsigned long long>(seed);
  }
  if (root.has("model_error")) {
    const Field m = root["model_error"];
    m.only_keys({"inertial", "friction"});
    if (m.has("inertial")) s.inertial_error = non_negative(m["inertial"]);
    if (m.has("friction")) s.friction_error = non_negative(m["friction"]);
    if (s.inertial_error >= 1) m["inertial"].fail("must be below 1 (a fraction), got " + m["inertial"].text());
    if (s.friction_error >= 1) m["friction"].fail("must be below 1 (a fraction), got " + m["friction"].text());
  }
  if (root.has("plant")) {
    const Field p = root["plant"];
    p.only_keys({"substeps", "encoder_counts_per_rev", "torque_sensor", "link_coulomb_Nm", "motor_inertia_kgm2",
                 "flexible", "payload"});
    if (p.has("substeps")) {
      const double n = positive(p["substeps"]);
      if (n != static_cast<int>(n)) p["substeps"].fail("must be a whole number, got " + p["substeps"].text());
      s.substeps = static_cast<int>(n);
    }
    if (p.has("encoder_counts_per_rev")) s.encoder_counts_per_rev = positive(p["encoder_counts_per_rev"]);
    if (p.has("torque_sensor")) {
      const Field t = p["torque_sensor"];
      t.only_keys({"bias_Nm", "noise_Nm", "hysteresis_Nm"});
      if (t.has("bias_Nm")) s.torque_sensor_bias_Nm = t["bias_Nm"].number();
      if (t.has("noise_Nm")) s.torque_sensor_noise_Nm = non_negative(t["noise_Nm"]);
      if (t.has("hysteresis_Nm")) s.torque_sensor_hysteresis_Nm = non_negative(t["hysteresis_Nm"]);
    }
    if (p.has("link_coulomb_Nm")) s.link_coulomb_Nm = number_list(p["link_coulomb_Nm"]);
    if (p.has("motor_inertia_kgm2")) {
      s.motor_inertia_kgm2 = number_list(p["motor_inertia_kgm2"]);
      for (double v : s.motor_inertia_kgm2) {
        if (!(v >= 0)) p["motor_inertia_kgm2"].fail("inertias must be >= 0, got " + format_number(v));
      }
    }
    if (p.has("flexible")) {
      const Field f = p["flexible"];
      f.only_keys({"stiffness_Nm_per_rad", "damping_Nms_per_rad", "motor_inertia_kgm2", "sensor"});
      SceneSpec::Flexible flex;
      if (f.has("sensor")) {
        const std::string v = f["sensor"].text();
        if (v != "spring_and_damper" && v != "spring") f["sensor"].fail("must be spring_and_damper or spring, got '" + v + "'");
        flex.sensor_reads_spring_only = v == "spring";
      }
      flex.stiffness = number_list(f["stiffness_Nm_per_rad"]);
      flex.damping = number_list(f["damping_Nms_per_rad"]);
      flex.motor_inertia = number_list(f["motor_inertia_kgm2"]);
      if (flex.damping.size() != flex.stiffness.size() || flex.motor_inertia.size() != flex.stiffness.size()) {
        f.fail("stiffness, damping and motor inertia need one value per joint each");
      }
      if (p.has("motor_inertia_kgm2")) {
        f.fail("with flexible joints the motor inertia is flexible.motor_inertia_kgm2; remove plant.motor_inertia_kgm2");
      }
      s.flexible = flex;
    }
    if (p.has("payload")) {
      const Field pl = p["payload"];
      pl.only_keys({"mass_kg", "point_m"});
      s.payload_kg = positive(pl["mass_kg"]);
      s.payload_point_m = vec3(pl["point_m"]);
    }
  }
  s.trajectory_file = resolve(path, root["trajectory"].text());
  if (root.has("controller")) {
    const Field c = root["controller"];
    c.only_keys({"kind", "preset", "P", "I", "D", "gravity_compensation", "friction_compensation"});
    if (c.has("kind")) s.controller_kind = c["kind"].text();
    if (s.controller_kind != "pd" && s.controller_kind != "pid") {
      c["kind"].fail("must be 'pd' or 'pid', got '" + s.controller_kind + "'");
    }
    if (c.has("preset")) s.controller_preset = c["preset"].text();
    if (c.has("P")) s.kp = number_list(c["P"]);
    if (c.has("I")) s.ki = number_list(c["I"]);
    if (c.has("D")) s.kd = number_list(c["D"]);
    const auto flag = [&](const char* key, bool& out) {
      if (!c.has(key)) return;
      const std::string v = c[key].text();
      if (v != "true" && v != "false") c[key].fail("must be true or false, got '" + v + "'");
      out = v == "true";
    };
    flag("gravity_compensation", s.gravity_compensation);
    flag("friction_compensation", s.friction_compensation);
  }
  if (root.has("detector")) {
    const Field d = root["detector"];
    d.only_keys({"model", "velocity_filter", "families", "parameters", "combination", "calibration"});
    // The generated model the detector runs, when it is not the robot file's own (an
    // identified one, say: tauguard-gen --parameters); the plant is still made from `robot`.
    if (d.has("model")) s.robot = d["model"].text();
    if (d.has("velocity_filter")) s.velocity_filter = d["velocity_filter"].text();
    if (d.has("calibration")) s.calibration_file = resolve(path, d["calibration"].text());
    if (d.has("families")) {
      const Field f = d["families"];
      if (!f.is_map()) f.fail("expected a mapping family -> list of joints");
      for (const auto& kv : YAML::Node(doc["detector"]["families"])) {
        const std::string name = kv.first.as<std::string>();
        const Field joints = f[name];
        if (!kFamilies.count(name)) {
          joints.fail("unknown family '" + name +
                      "' (constant, constant_sensor, model_based, velocity, velocity_sensor, time_variant)");
        }
        std::vector<int> js;
        for (double v : number_list(joints)) {
          if (v < 1 || v != static_cast<int>(v)) joints.fail("joints are numbers >= 1, got " + format_number(v));
          js.push_back(static_cast<int>(v));
        }
        s.families[name] = js;
      }
    }
    if (d.has("parameters")) {
      const Field p = d["parameters"];
      if (!p.is_map()) p.fail("expected a mapping parameter -> list of per-joint values");
      for (const auto& kv : YAML::Node(doc["detector"]["parameters"])) {
        const std::string name = kv.first.as<std::string>();
        s.family_parameters[name] = number_list(p[name]);
      }
    }
    if (d.has("combination")) s.combination = d["combination"].text();
    if (s.combination != "any") d["combination"].fail("only 'any' is supported by scenes so far, got '" + s.combination + "'");
  }
  if (root.has("reaction")) {
    s.reaction = root["reaction"].text();
    if (s.reaction != "none" && s.reaction != "stop" && s.reaction != "gravity") {
      root["reaction"].fail("must be none, stop or gravity, got '" + s.reaction + "'");
    }
  }
  if (root.has("grace_s")) s.grace_s = non_negative(root["grace_s"]);
  if (root.has("collisions")) {
    const Field cs = root["collisions"];
    for (std::size_t i = 0; i < cs.size(); ++i) s.collisions.push_back(collision(cs.at(i)));
  }
  return s;
}

}  // namespace

SceneSpec load_scene(const std::string& path) { return yaml_file::parse(path, "scene file", parse); }

}  // namespace tauguard::sim
