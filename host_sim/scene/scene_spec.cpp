#include "tauguard/host_sim/scene/scene_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/formats/common/text.hpp"
#include "tauguard/formats/robot/rigid_body_fields.hpp"
#include "tauguard/host_sim/scene/yaml_file.hpp"

namespace tauguard::sim {
namespace {

using formats::Field;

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

// The families' names, from their descriptions (firmware/detector/families/), for messages.
std::string family_names(const char* last_word = "or") {
  std::string out;
  int i = 0;
  for (const detector::FamilyInfo& f : detector::kFamilyInfo) {
    out += std::string(i == 0 ? "" : i + 1 == detector::kNumFamilies ? std::string(", ") + last_word + " " : ", ") + f.name;
    ++i;
  }
  return out;
}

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

unsigned long long whole_seed(const Field& f) {
  const double seed = f.number();
  if (seed < 0 || seed != static_cast<double>(static_cast<unsigned long long>(seed))) {
    f.fail("must be a whole number >= 0, got " + f.text());
  }
  return static_cast<unsigned long long>(seed);
}

void read_plant(const Field& p, SceneSpec& s) {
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
    s.flexible = flex;
  }
  // Checked on the merged scene, so that a base's rotor inertia and a derived scene's
  // flexible joints (or the other way round) are refused alike.
  if (s.flexible && !s.motor_inertia_kgm2.empty()) {
    p.fail("with flexible joints the motor inertia is flexible.motor_inertia_kgm2; remove plant.motor_inertia_kgm2"
           " (here or in the base scene)");
  }
  if (p.has("payload")) {
    const Field pl = p["payload"];
    pl.only_keys({"mass_kg", "point_m"});
    s.payload_kg = positive(pl["mass_kg"]);
    s.payload_point_m = vec3(pl["point_m"]);
  }
}

void read_controller(const Field& c, SceneSpec& s) {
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

void read_detector(const Field& d, const YAML::Node& node, const std::string& path, SceneSpec& s) {
  d.only_keys({"model", "velocity_filter", "families", "parameters", "combination", "calibration"});
  // The generated model the detector runs, when it is not the robot file's own (an
  // identified one, say: tauguard-gen --parameters); the plant is still made from `robot`.
  if (d.has("model")) s.robot = d["model"].text();
  if (d.has("velocity_filter")) s.velocity_filter = d["velocity_filter"].text();
  if (d.has("calibration")) {
    // `none`: the robot's defaults, also when a base scene names a calibration.
    const std::string v = d["calibration"].text();
    s.calibration_file = v == "none" ? std::string() : resolve(path, v);
  }
  if (d.has("families")) {
    const Field f = d["families"];
    if (!f.is_map()) f.fail("expected a mapping family -> list of joints");
    s.families.clear();  // a derived scene's families replace the base's
    for (const auto& kv : YAML::Node(node["families"])) {
      const std::string name = kv.first.as<std::string>();
      const Field joints = f[name];
      if (detector::family_index(name.c_str()) < 0) joints.fail("unknown family '" + name + "' (" + family_names() + ")");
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
    s.family_parameters.clear();  // likewise replaced as a whole
    for (const auto& kv : YAML::Node(node["parameters"])) {
      const std::string name = kv.first.as<std::string>();
      s.family_parameters[name] = number_list(p[name]);
    }
  }
  if (d.has("combination")) s.combination = d["combination"].text();
  if (s.combination != "any") d["combination"].fail("only 'any' is supported by scenes so far, got '" + s.combination + "'");
}

// reference: {source, note, families: {F: {detected_at_s: [...]} or {after: G, delay_s: [...]}},
// false_alarms: {F: n}}; entries are seconds or `missed`.
ReferenceResults read_reference(const Field& r, const YAML::Node& node) {
  r.only_keys({"source", "note", "families", "false_alarms"});
  ReferenceResults ref;
  ref.source = r["source"].text();
  if (r.has("note")) ref.note = r["note"].text();
  const auto scored = [](const std::string& name) {
    for (int c = 0; c < kScoredColumns; ++c) {
      if (name == column_name(c)) return true;
    }
    return false;
  };
  const std::string kNames = family_names(",") + " or decision";
  if (r.has("families")) {
    const Field fs = r["families"];
    if (!fs.is_map()) fs.fail("expected a mapping family -> its published results");
    for (const auto& kv : YAML::Node(node["families"])) {
      const std::string name = kv.first.as<std::string>();
      const Field f = fs[name];
      if (!scored(name)) f.fail("unknown family '" + name + "' (" + kNames + ")");
      ReferenceFamily fam;
      const std::string key = f.one_of("detected_at_s", "delay_s");
      if (key == "delay_s") {
        f.only_keys({"after", "delay_s"});
        fam.after = f["after"].text();
      } else {
        f.only_keys({"detected_at_s"});
      }
      const Field values = f[key];
      if (!values.is_sequence()) values.fail("expected a list, one entry per collision: seconds or missed");
      for (std::size_t i = 0; i < values.size(); ++i) {
        const Field v = values.at(i);
        if (v.text() == "missed") {
          fam.values.emplace_back();
        } else {
          fam.values.emplace_back(v.number());
          if (key == "detected_at_s" && !(*fam.values.back() >= 0)) v.fail("must be >= 0 (s from the start of the run), got " + v.text());
        }
      }
      ref.families[name] = fam;
    }
    for (const auto& [name, fam] : ref.families) {
      if (!fam.after.empty() && (fam.after == name || !ref.families.count(fam.after))) {
        fs[name]["after"].fail("must name another family of the reference, got '" + fam.after + "'");
      }
    }
  }
  if (r.has("false_alarms")) {
    const Field fa = r["false_alarms"];
    if (!fa.is_map()) fa.fail("expected a mapping family -> published false-alarm count");
    for (const auto& kv : YAML::Node(node["false_alarms"])) {
      const std::string name = kv.first.as<std::string>();
      const Field v = fa[name];
      if (!scored(name)) v.fail("unknown family '" + name + "' (" + kNames + ")");
      const double count = v.number();
      if (count < 0 || count != static_cast<int>(count)) v.fail("must be a whole number >= 0, got " + v.text());
      ref.false_alarms[name] = static_cast<int>(count);
    }
  }
  return ref;
}

constexpr int kMaxBaseDepth = 8;

SceneSpec load_scene_at_depth(const std::string& path, int depth);

// A scene file; with `base`, the base scene's spec with this file's fields laid over it
// (docs/host-sim.md, "Derived scenes").
SceneSpec parse(const YAML::Node& doc, const std::string& path, int depth) {
  const Field root(doc, "", &path, formats::raise_as<SceneError>);
  root.only_keys({"format", "base", "name", "description", "robot", "control_period_s", "duration_s", "seed",
                  "robot_seed", "model_error", "tool", "plant", "trajectory", "controller", "detector", "reaction",
                  "grace_s", "collisions", "reference"});
  if (root["format"].text() != "tauguard-scene-1") {
    root["format"].fail("expected 'tauguard-scene-1', got '" + root["format"].text() + "'");
  }
  SceneSpec s;
  const bool derived = root.has("base");
  if (derived) {
    if (depth >= kMaxBaseDepth) {
      root["base"].fail("bases nest more than " + std::to_string(kMaxBaseDepth) + " deep (a scene that is its own base?)");
    }
    const std::string base = resolve(path, root["base"].text());
    s = load_scene_at_depth(base, depth + 1);
    s.base_file = base;
  }
  s.file = path;
  s.name = root["name"].text();  // every scene names its own results
  if (root.has("description")) s.description = root["description"].text();
  if (root.has("robot") || !derived) {
    s.robot_file = resolve(path, root["robot"].text());
    s.robot = std::filesystem::path(s.robot_file).stem().string();
  }
  if (root.has("control_period_s") || !derived) s.control_period_s = positive(root["control_period_s"]);
  if (root.has("duration_s")) s.duration_s = positive(root["duration_s"]);
  if (root.has("seed")) s.seed = whole_seed(root["seed"]);
  if (root.has("robot_seed")) s.model_seed = whole_seed(root["robot_seed"]);
  if (root.has("model_error")) {
    const Field m = root["model_error"];
    m.only_keys({"inertial", "friction"});
    if (m.has("inertial")) s.inertial_error = non_negative(m["inertial"]);
    if (m.has("friction")) s.friction_error = non_negative(m["friction"]);
    if (s.inertial_error >= 1) m["inertial"].fail("must be below 1 (a fraction), got " + m["inertial"].text());
    if (s.friction_error >= 1) m["friction"].fail("must be below 1 (a fraction), got " + m["friction"].text());
  }
  if (root.has("tool")) s.tool = robot::read_rigid_body(root["tool"]);
  if (root.has("plant")) read_plant(root["plant"], s);
  if (root.has("trajectory") || !derived) s.trajectory_file = resolve(path, root["trajectory"].text());
  if (root.has("controller")) read_controller(root["controller"], s);
  if (root.has("detector")) read_detector(root["detector"], doc["detector"], path, s);
  if (root.has("reaction")) {
    s.reaction = root["reaction"].text();
    if (s.reaction != "none" && s.reaction != "stop" && s.reaction != "gravity") {
      root["reaction"].fail("must be none, stop or gravity, got '" + s.reaction + "'");
    }
  }
  if (root.has("grace_s")) s.grace_s = non_negative(root["grace_s"]);
  if (root.has("collisions")) {
    const Field cs = root["collisions"];
    if (!cs.is_sequence()) cs.fail("expected a list of collisions ([] for none)");
    s.collisions.clear();  // a derived scene's list replaces the base's
    for (std::size_t i = 0; i < cs.size(); ++i) s.collisions.push_back(collision(cs.at(i)));
    s.reference.reset();   // and the base's published results were for the base's collisions
  }
  if (root.has("reference")) {
    const Field r = root["reference"];
    s.reference = read_reference(r, doc["reference"]);
    for (const auto& [name, fam] : s.reference->families) {
      if (fam.values.size() != s.collisions.size()) {
        r["families"][name].fail(std::to_string(fam.values.size()) + " entries for the scene's " +
                                 std::to_string(s.collisions.size()) + " collisions (one per collision, in order)");
      }
    }
  }
  return s;
}

SceneSpec load_scene_at_depth(const std::string& path, int depth) {
  return yaml_file::parse(path, "scene file",
                          [depth](const YAML::Node& doc, const std::string& p) { return parse(doc, p, depth); });
}

}  // namespace

SceneSpec load_scene(const std::string& path) { return load_scene_at_depth(path, 0); }

}  // namespace tauguard::sim
