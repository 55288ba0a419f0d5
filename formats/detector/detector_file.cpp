#include "tauguard/formats/detector/detector_file.hpp"

#include <cmath>
#include <filesystem>
#include <list>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/formats/calibration/family_sections.hpp"
#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/firmware/detector/sos_filter_design.hpp"
#include "tauguard/formats/robot/load.hpp"

namespace tauguard::detector_file {
namespace {

using formats::Field;
namespace det = ::tauguard::detector;

constexpr int kMaxBaseDepth = 8;

// The strings the Fields point to, alive until the whole file and its bases are read.
struct Reading {
  std::list<std::string> files;
  std::optional<Field> enabled, joints, robot;  // where they were last set, for later checks
};

std::string resolve(const std::string& file, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return rel;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

double positive(const Field& f) {
  const double v = f.number();
  if (!(v > 0)) f.fail("must be > 0, got " + f.text());
  return v;
}

double non_negative(const Field& f) {
  const double v = f.number();
  if (!(v >= 0)) f.fail("must be >= 0, got " + f.text());
  return v;
}

bool flag(const Field& f) {
  const std::string v = f.text();
  if (v != "true" && v != "false") f.fail("expected true or false, got '" + v + "'");
  return v == "true";
}

// A list with one number per joint of the description.
std::vector<double> per_joint(const Field& f, int dof) {
  if (dof == 0) f.fail("needs the robot description first (give 'description' in this file or its base)");
  if (!f.is_sequence()) f.fail("expected a list of " + std::to_string(dof) + " numbers, one per joint");
  if (static_cast<int>(f.size()) != dof) {
    f.fail("has " + std::to_string(f.size()) + " values, the robot description has " + std::to_string(dof) + " joints");
  }
  return f.numbers();
}

FilterSpec filter(const Field& f) {
  f.only_keys({"butterworth_order", "cutoff_hz"});
  FilterSpec s;
  const long order = f["butterworth_order"].integer();
  if (order < 1 || order > 2 * det::kMaxSosSections) {
    f["butterworth_order"].fail("expected 1 to " + std::to_string(2 * det::kMaxSosSections) + ", got " +
                                f["butterworth_order"].text());
  }
  s.order = static_cast<int>(order);
  s.cutoff_hz = positive(f["cutoff_hz"]);
  return s;
}

std::string family_names() {
  std::string out;
  for (const det::FamilyInfo& fam : det::kFamilyInfo) out += (out.empty() ? "" : ", ") + std::string(fam.name);
  return out;
}

void require_family(const Field& f, const std::string& name) {
  if (det::family_index(name.c_str()) < 0) f.fail("unknown family '" + name + "' (families: " + family_names() + ")");
}

void read_description(const Field& root, DetectorFile& d) {
  const std::string& file = root.file();
  d.description = resolve(file, root["description"].text());
  d.urdf_overrides = root.has("urdf_overrides") ? resolve(file, root["urdf_overrides"].text()) : std::string();
  const bool urdf = std::filesystem::path(d.description).extension() == ".urdf";
  if (!urdf && !d.urdf_overrides.empty()) root["urdf_overrides"].fail("only for a URDF description");
  try {
    const robot::RobotDescription r =
        urdf ? robot::load_urdf(d.description, d.urdf_overrides) : robot::load_yaml(d.description);
    d.dof = r.dof();
  } catch (const robot::DescriptionError& e) {
    root["description"].fail(std::string("the robot description does not load: ") + e.what());
  }
  d.inputs.push_back(d.description);
  if (!d.urdf_overrides.empty()) d.inputs.push_back(d.urdf_overrides);
}

void read_state_estimate(const Field& f, DetectorFile& d) {
  f.only_keys({"velocity_filter", "acceleration_filter", "module_velocity", "module_acceleration"});
  if (f.has("velocity_filter")) d.velocity_filter = filter(f["velocity_filter"]);
  if (f.has("acceleration_filter")) d.acceleration_filter = filter(f["acceleration_filter"]);
  if (f.has("module_velocity")) d.module_velocity = flag(f["module_velocity"]);
  if (f.has("module_acceleration")) d.module_acceleration = flag(f["module_acceleration"]);
}

void read_motor_friction(const Field& f, DetectorFile& d) {
  f.only_keys({"from", "coulomb_deadband_rad_s"});
  const std::string from = f["from"].text();
  if (from != "description" && from != "none") f["from"].fail("expected description or none, got '" + from + "'");
  d.motor_friction_from_description = from == "description";
  if (f.has("coulomb_deadband_rad_s")) d.motor_coulomb_deadband_rad_s = non_negative(f["coulomb_deadband_rad_s"]);
}

void read_link_friction(const Field& f, DetectorFile& d) {
  f.only_keys({"from", "coulomb", "coulomb_plus", "coulomb_minus", "viscous", "coulomb_deadband_rad_s"});
  LinkFriction l;
  if (f.has("from")) {
    if (f["from"].text() != "description") f["from"].fail("expected description, got '" + f["from"].text() + "'");
    if (f.has("coulomb") || f.has("coulomb_plus") || f.has("coulomb_minus") || f.has("viscous")) {
      f.fail("give 'from: description' or the Coulomb levels, not both");
    }
    l.from_description = true;
    if (f.has("coulomb_deadband_rad_s")) l.deadband_rad_s = non_negative(f["coulomb_deadband_rad_s"]);
    d.link_friction = l;
    return;
  }
  if (f.has("coulomb")) {
    if (f.has("coulomb_plus") || f.has("coulomb_minus")) f.fail("give 'coulomb' or 'coulomb_plus' and 'coulomb_minus', not both");
    l.coulomb_plus = per_joint(f["coulomb"], d.dof);
    for (std::size_t j = 0; j < l.coulomb_plus.size(); ++j) {
      if (l.coulomb_plus[j] < 0) f["coulomb"].at(j).fail("a Coulomb level must be >= 0, got " + f["coulomb"].at(j).text());
      l.coulomb_minus.push_back(-l.coulomb_plus[j]);
    }
  } else {
    l.coulomb_plus = per_joint(f["coulomb_plus"], d.dof);
    l.coulomb_minus = per_joint(f["coulomb_minus"], d.dof);
    for (std::size_t j = 0; j < l.coulomb_plus.size(); ++j) {
      if (l.coulomb_plus[j] < 0) f["coulomb_plus"].at(j).fail("must be >= 0, got " + f["coulomb_plus"].at(j).text());
      if (l.coulomb_minus[j] > 0) f["coulomb_minus"].at(j).fail("must be <= 0, got " + f["coulomb_minus"].at(j).text());
    }
  }
  l.viscous = f.has("viscous") ? per_joint(f["viscous"], d.dof) : std::vector<double>(static_cast<std::size_t>(d.dof), 0.0);
  if (f.has("coulomb_deadband_rad_s")) l.deadband_rad_s = non_negative(f["coulomb_deadband_rad_s"]);
  d.link_friction = l;
}

void read_decision(const Field& f, DetectorFile& d) {
  const std::string c = f["combination"].text();
  if (c == "any") {
    f.only_keys({"combination"});
  } else if (c == "named") {
    f.only_keys({"combination", "family"});
    d.named_family = f["family"].text();
    require_family(f["family"], d.named_family);
  } else if (c == "k_of_n") {
    f.only_keys({"combination", "k"});
    const long k = f["k"].integer();
    if (k < 1 || k > det::kNumFamilies) f["k"].fail("expected 1 to " + std::to_string(det::kNumFamilies) + ", got " + f["k"].text());
    d.k_of_n = static_cast<int>(k);
  } else {
    f["combination"].fail("expected any, named or k_of_n, got '" + c + "'");
  }
  d.combination = c;
}

void read_monitors(const Field& f, DetectorFile& d) {
  f.only_keys({"position_margin_rad", "torque_factor", "stale_cycles"});
  if (f.has("position_margin_rad")) d.position_margin_rad = non_negative(f["position_margin_rad"]);
  if (f.has("torque_factor")) d.torque_factor = positive(f["torque_factor"]);
  if (f.has("stale_cycles")) {
    const long n = f["stale_cycles"].integer();
    if (n < 0 || n > 1000) f["stale_cycles"].fail("expected 0 to 1000, got " + f["stale_cycles"].text());
    d.stale_cycles = static_cast<int>(n);
  }
}

void read_enabled(const Field& f, DetectorFile& d) {
  if (d.dof == 0) f.fail("needs the robot description first (give 'description' in this file or its base)");
  d.enabled.clear();
  for (const std::string& family : f.keys()) {
    const Field list = f[family];
    require_family(list.with_path(f.path() + "." + family), family);
    std::vector<bool> on(static_cast<std::size_t>(d.dof), false);
    if (!list.is_sequence()) list.fail("expected a list of joint numbers (1 to " + std::to_string(d.dof) + ")");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const long j = list.at(i).integer();
      if (j < 1 || j > d.dof) list.at(i).fail("joint " + list.at(i).text() + " does not exist (1 to " + std::to_string(d.dof) + ")");
      if (on[static_cast<std::size_t>(j - 1)]) list.at(i).fail("joint " + list.at(i).text() + " given twice");
      on[static_cast<std::size_t>(j - 1)] = true;
    }
    d.enabled[family] = on;
  }
}

void read_contact_ratio(const Field& f, DetectorFile& d) {
  d.contact_ratio.clear();
  for (const std::string& family : f.keys()) {
    const Field v = f[family];
    require_family(v, family);
    const double r = v.number();
    if (!(r >= 0 && r < 1)) v.fail("must be in [0, 1), got " + v.text());
    d.contact_ratio[family] = r;
  }
}

void parse(const std::string& path, int depth, Reading& reading, DetectorFile& d) {
  reading.files.push_back(path);
  const std::string& file = reading.files.back();
  const Field root = Field::document(formats::load_yaml_file(file, "detector file", formats::raise_as<DetectorFileError>),
                                     &file, formats::raise_as<DetectorFileError>);
  if (!root.is_map()) root.fail(std::string("expected a mapping with 'format: ") + kFormat + "'");
  root.only_keys({"format", "base", "robot", "description", "urdf_overrides", "model_band", "identified_parameters",
                  "sources", "sample_time_s", "state_estimate", "torque_sensors", "observer_gain", "motor_friction",
                  "link_friction", "model_based_torque", "decision", "monitors", "velocity_bins", "enabled",
                  "contact_ratio", "joints"});
  if (root["format"].text() != kFormat) {
    root["format"].fail("expected '" + std::string(kFormat) + "', got '" + root["format"].text() + "'");
  }
  if (root.has("base")) {
    if (depth >= kMaxBaseDepth) root["base"].fail("bases nest more than " + std::to_string(kMaxBaseDepth) + " deep (a file that is its own base?)");
    parse(resolve(file, root["base"].text()), depth + 1, reading, d);
  }
  d.file = file;
  d.inputs.push_back(file);
  if (root.has("robot")) {
    d.robot = root["robot"].text();
    if (!is_identifier(d.robot)) root["robot"].fail("'" + d.robot + "' is not a C++ identifier (it names the generated namespace and files)");
    reading.robot = root["robot"];
  }
  if (root.has("description")) read_description(root, d);
  if (root.has("model_band")) d.model_band = resolve(file, root["model_band"].text());
  if (root.has("identified_parameters")) d.identified_parameters = resolve(file, root["identified_parameters"].text());
  if (root.has("sources")) {
    d.sources.clear();
    const Field s = root["sources"];
    for (std::size_t i = 0; i < s.size(); ++i) d.sources.push_back(s.at(i).text());
  }
  if (root.has("sample_time_s")) d.sample_time_s = positive(root["sample_time_s"]);
  if (root.has("state_estimate")) read_state_estimate(root["state_estimate"], d);
  if (root.has("torque_sensors")) d.torque_sensors = flag(root["torque_sensors"]);
  if (root.has("observer_gain")) {
    d.observer_gain = per_joint(root["observer_gain"], d.dof);
    for (std::size_t j = 0; j < d.observer_gain.size(); ++j) {
      if (!(d.observer_gain[j] > 0)) root["observer_gain"].at(j).fail("K_I must be > 0, got " + root["observer_gain"].at(j).text());
    }
  }
  if (root.has("motor_friction")) read_motor_friction(root["motor_friction"], d);
  if (root.has("link_friction")) read_link_friction(root["link_friction"], d);
  if (root.has("model_based_torque")) {
    const std::string t = root["model_based_torque"].text();
    if (t != "motor" && t != "sensor") root["model_based_torque"].fail("expected motor or sensor, got '" + t + "'");
    d.model_based_uses_sensor = t == "sensor";
  }
  if (root.has("decision")) read_decision(root["decision"], d);
  if (root.has("monitors")) read_monitors(root["monitors"], d);
  if (root.has("velocity_bins")) d.velocity_bins = calibration::read_velocity_bins(root["velocity_bins"]);
  if (root.has("enabled")) {
    read_enabled(root["enabled"], d);
    reading.enabled = root["enabled"];
  }
  if (root.has("contact_ratio")) read_contact_ratio(root["contact_ratio"], d);
  if (root.has("joints")) {
    try {
      d.joints = calibration::read_family_sections(root["joints"], d.velocity_bins);
    } catch (const calibration::CalibrationError& e) {
      throw DetectorFileError(e.what());
    }
    if (static_cast<int>(d.joints.size()) != d.dof) {
      root["joints"].fail("has " + std::to_string(d.joints.size()) + " entries, the robot description has " +
                          std::to_string(d.dof) + " joints");
    }
    reading.joints = root["joints"];
  }
}

// What the whole file (with its bases) must give, and what the enabled families need.
void check_complete(const DetectorFile& d, const Reading& reading) {
  const auto missing = [&](const char* field) {
    throw DetectorFileError(d.file + ": " + field + ": missing (in this file and its bases)");
  };
  if (d.robot.empty()) missing("robot");
  if (d.description.empty()) missing("description");
  if (d.model_band.empty()) missing("model_band");  // the binding's model_band() (model_binding.hpp)
  if (d.sample_time_s == 0) missing("sample_time_s");
  if (d.velocity_filter.order == 0) missing("state_estimate.velocity_filter");
  if (d.acceleration_filter.order == 0) missing("state_estimate.acceleration_filter");
  if (d.observer_gain.empty()) missing("observer_gain");
  if (d.joints.empty()) missing("joints");
  const double nyquist = 0.5 / d.sample_time_s;
  for (const auto* f : {&d.velocity_filter, &d.acceleration_filter}) {
    if (!(f->cutoff_hz < nyquist)) {
      throw DetectorFileError(d.file + ": state_estimate: a cutoff of " + std::to_string(f->cutoff_hz) + " Hz is not below half the sample rate (" +
                              std::to_string(nyquist) + " Hz)");
    }
  }
  if (d.combination == "named" && !d.enabled.count(d.named_family)) {
    throw DetectorFileError(d.file + ": decision.family: '" + d.named_family + "' is not enabled on any joint");
  }
  // Every enabled family needs its values on the joints it is enabled on; the sensor
  // families need the torque sensors.
  for (const auto& [family, on] : d.enabled) {
    const det::FamilyInfo& fam = det::kFamilyInfo.of(static_cast<det::Family>(det::family_index(family.c_str())));
    for (int j = 0; j < d.dof; ++j) {
      if (!on[static_cast<std::size_t>(j)]) continue;
      const std::string where = "enabled." + family + ": joint " + std::to_string(j + 1);
      if (fam.residual == det::Residual::kSensor && !d.torque_sensors) {
        reading.enabled->fail(where + ": the family watches r_s, which needs torque_sensors: true");
      }
      const auto& values = d.joints[static_cast<std::size_t>(j)].families;
      const auto found = values.find(family);
      // The band's widths (N m) and tables: without them the band is zero wide, an alarm on
      // every cycle. Coefficients and choices have meaningful defaults (0, the first variant).
      for (int p = 0; p < fam.param_count; ++p) {
        const det::ParamInfo& info = fam.params[p];
        if (info.kind == det::ParamKind::kTable) {
          if (found == values.end() || !found->second.table) {
            reading.enabled->fail(where + ": joints[" + std::to_string(j) + "]." + family +
                                  " does not give its tables (model_error, lower, upper)");
          }
        } else if (info.kind == det::ParamKind::kSignal) {
          if (found == values.end() || !found->second.numbers.count(info.name)) {
            reading.enabled->fail(where + ": joints[" + std::to_string(j) + "]." + family + " does not give '" +
                                  info.name + "'");
          }
        }
      }
    }
  }
}

}  // namespace

DetectorFile load_detector_file(const std::string& path) {
  Reading reading;
  DetectorFile d;
  parse(path, 0, reading, d);
  d.file = path;
  check_complete(d, reading);
  if (!d.model_band.empty()) d.inputs.push_back(d.model_band);
  if (!d.identified_parameters.empty()) d.inputs.push_back(d.identified_parameters);
  return d;
}

}  // namespace tauguard::detector_file
