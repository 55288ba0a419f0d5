// The tauguard-calibration-1 YAML form of a Calibration. Numbers are written as the shortest
// text that reads back to the same double, so a file, the values it applies and the header
// emitted from it agree bit for bit.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/firmware/detector/parameters.hpp"
#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/formats/calibration/calibration.hpp"

namespace tauguard::calibration {
namespace {

std::string num(double v) {
  char b[32];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// ---- reading: every error names the file, the line, the field and the value -------------

using formats::Field;

namespace det = ::tauguard::detector;

// A family's table: the three lists together, each a number per velocity bin (their length
// is checked against velocity_bins once the whole file is read).
FamilyCalibration::Table read_table(const Field& n) {
  FamilyCalibration::Table t;
  const auto list = [&](const char* key, std::vector<double>& out) {
    const Field l = n[key];
    if (!l.is_sequence()) l.fail("expected a list, one value per velocity bin");
    out = l.numbers();
  };
  list("model_error", t.model_error);
  list("lower", t.lower);
  list("upper", t.upper);
  if (t.lower.size() != t.model_error.size() || t.upper.size() != t.model_error.size()) {
    n.fail("model_error, lower and upper must have the same length");
  }
  for (std::size_t b = 0; b < t.lower.size(); ++b) {
    if (!(t.lower[b] <= t.upper[b])) n["lower"].at(b).fail("above upper");
  }
  return t;
}

// One family's section of a joint, by its description's parameters (a table's three lists
// sit at the section's level: model_error, lower, upper).
FamilyCalibration read_family(const Field& n, const det::FamilyInfo& fam) {
  std::vector<std::string> keys;
  std::string names;
  for (int i = 0; i < fam.param_count; ++i) {
    const det::ParamInfo& p = fam.params[i];
    if (p.kind == det::ParamKind::kTable) {
      keys.insert(keys.end(), {"model_error", "lower", "upper"});
    } else {
      keys.push_back(p.name);
    }
    names += std::string(names.empty() ? "" : ", ") + (p.kind == det::ParamKind::kTable ? "model_error, lower, upper" : p.name);
  }
  n.only_keys(keys);
  FamilyCalibration c;
  for (int i = 0; i < fam.param_count; ++i) {
    const det::ParamInfo& p = fam.params[i];
    switch (p.kind) {
      case det::ParamKind::kSignal:
      case det::ParamKind::kCoef:
        if (n.has(p.name)) {
          const Field v = n[p.name];
          const double x = v.number();
          if (p.non_negative && !(x >= 0)) v.fail("must be >= 0, got " + v.text());
          c.numbers[p.name] = x;
        }
        break;
      case det::ParamKind::kChoice:
        if (n.has(p.name)) {
          const Field v = n[p.name];
          const std::string x = v.text();
          if (x != p.choice_false && x != p.choice_true) {
            v.fail(std::string("expected ") + p.choice_false + " or " + p.choice_true + ", got '" + x + "'");
          }
          c.choices[p.name] = x == p.choice_true;
        }
        break;
      case det::ParamKind::kTable:
        if (n.has("model_error") || n.has("lower") || n.has("upper")) c.table = read_table(n);
        break;
    }
  }
  if (c.empty()) n.fail("missing (give at least one of " + names + ")");
  return c;
}

JointCalibration read_joint(const Field& n, std::size_t index) {
  std::vector<std::string> keys = {"joint"};
  for (const det::FamilyInfo& fam : det::kFamilyInfo) keys.push_back(fam.name);
  n.only_keys(keys);
  const Field joint = n["joint"];
  if (joint.number() != static_cast<double>(index + 1)) {
    joint.fail("expected " + std::to_string(index + 1) + " (joints in order), got " + joint.text());
  }
  JointCalibration j;
  for (const det::FamilyInfo& fam : det::kFamilyInfo) {
    if (n.has(fam.name)) j.families[fam.name] = read_family(n[fam.name], fam);
  }
  return j;
}

bool has_table(const det::FamilyInfo& fam) {
  for (int i = 0; i < fam.param_count; ++i) {
    if (fam.params[i].kind == det::ParamKind::kTable) return true;
  }
  return false;
}

// A family's section: on one line ({beta: ...}), or, for a family with a table, one line per
// parameter and list.
std::string family_yaml(const det::FamilyInfo& fam, const FamilyCalibration& c) {
  const auto list = [](const std::vector<double>& t) {
    std::string out = "[";
    for (std::size_t b = 0; b < t.size(); ++b) out += (b ? ", " : "") + num(t[b]);
    return out + "]";
  };
  if (has_table(fam)) {
    std::string y = "    " + std::string(fam.name) + ":\n";
    for (int i = 0; i < fam.param_count; ++i) {
      const det::ParamInfo& p = fam.params[i];
      if (p.kind == det::ParamKind::kTable) {
        if (!c.table) continue;
        y += "      model_error: " + list(c.table->model_error) + "\n      lower: " + list(c.table->lower) +
             "\n      upper: " + list(c.table->upper) + "\n";
      } else if (p.kind == det::ParamKind::kChoice) {
        if (const auto v = c.choices.find(p.name); v != c.choices.end()) {
          y += "      " + std::string(p.name) + ": " + (v->second ? p.choice_true : p.choice_false) + "\n";
        }
      } else if (const auto v = c.numbers.find(p.name); v != c.numbers.end()) {
        y += "      " + std::string(p.name) + ": " + num(v->second) + "\n";
      }
    }
    return y;
  }
  std::string fields;
  for (int i = 0; i < fam.param_count; ++i) {
    const det::ParamInfo& p = fam.params[i];
    std::string value;
    if (p.kind == det::ParamKind::kChoice) {
      const auto v = c.choices.find(p.name);
      if (v == c.choices.end()) continue;
      value = v->second ? p.choice_true : p.choice_false;
    } else {
      const auto v = c.numbers.find(p.name);
      if (v == c.numbers.end()) continue;
      value = num(v->second);
    }
    fields += (fields.empty() ? "" : ", ") + std::string(p.name) + ": " + value;
  }
  return "    " + std::string(fam.name) + ": {" + fields + "}\n";
}

}  // namespace

std::string calibration_yaml(const Calibration& c) {
  std::string y = "# tauguard-calibrate's fit of the detector's thresholds to collision-free logs;\n"
                  "# docs/calibration.md describes every field. Absent values were not fitted.\n";
  y += std::string("format: ") + kCalibrationFormat + "\nrobot: " + c.robot + "\ncontrol_period_s: " +
       num(c.control_period_s) + "\nobserver_gain: [";
  for (std::size_t j = 0; j < c.observer_gain.size(); ++j) y += (j ? ", " : "") + num(c.observer_gain[j]);
  y += "]\nmargin: " + num(c.margin) + "\n";
  if (c.velocity_bins) {
    y += "velocity_bins: {width_rad_s: " + num(c.velocity_bins->width) + ", count: " + std::to_string(c.velocity_bins->count) + "}\n";
  }
  const auto logs = [&](const char* key, const std::vector<SourceLog>& list) {
    y += std::string(key) + ":" + (list.empty() ? " []" : "") + "\n";
    for (const auto& s : list) {
      y += "  - {file: " + quoted(s.file) + ", sha256: " + s.sha256 + ", rows: " + std::to_string(s.rows) + "}\n";
    }
  };
  logs("sources", c.sources);
  if (!c.evaluation.empty()) logs("evaluation", c.evaluation);
  y += "notes:";
  y += c.notes.empty() ? " []\n" : "\n";
  for (const auto& n : c.notes) y += "  - " + quoted(n) + "\n";
  if (!c.checks.empty()) {
    y += "checks:\n";
    for (const BandCheckRecord& k : c.checks) {
      y += "  - {logs: " + k.logs + ", joint: " + std::to_string(k.joint) + ", family: " + k.family +
           ", peak_over_band: " + (std::isinf(k.peak_over_band) ? std::string(".inf") : num(k.peak_over_band)) + ", cycles_outside: " + std::to_string(k.cycles_outside) +
           ", cycles: " + std::to_string(k.cycles) + "}\n";
    }
  }
  y += "joints:\n";
  for (std::size_t i = 0; i < c.joints.size(); ++i) {
    y += "  - joint: " + std::to_string(i + 1) + "\n";
    for (const det::FamilyInfo& fam : det::kFamilyInfo) {
      const auto f = c.joints[i].families.find(fam.name);
      if (f != c.joints[i].families.end() && !f->second.empty()) y += family_yaml(fam, f->second);
    }
  }
  return y;
}

void save_calibration(const std::string& path, const Calibration& c) {
  std::ofstream f(path);
  f << calibration_yaml(c);
  f.close();
  if (!f) throw std::runtime_error("cannot write the calibration " + path);
}

Calibration load_calibration(const std::string& path) {
  const Field doc = Field::document(formats::load_yaml_file(path, "calibration file", formats::raise_as<CalibrationError>),
                                    &path, formats::raise_as<CalibrationError>);
  doc.only_keys({"format", "robot", "control_period_s", "observer_gain", "margin", "velocity_bins", "sources",
                 "evaluation", "notes", "checks", "joints"});
  const Field fmt = doc["format"];
  if (fmt.text() != kCalibrationFormat) fmt.fail("expected '" + std::string(kCalibrationFormat) + "', got '" + fmt.text() + "'");
  Calibration c;
  c.robot = doc["robot"].text();
  c.control_period_s = doc["control_period_s"].number();
  if (!(c.control_period_s > 0)) doc["control_period_s"].fail("must be > 0, got " + doc["control_period_s"].text());
  const Field gains = doc["observer_gain"];
  if (!gains.is_sequence()) gains.fail("expected a list of K_I per joint");
  c.observer_gain = gains.numbers();
  if (doc.has("margin")) c.margin = doc["margin"].number();
  if (doc.has("velocity_bins")) {
    const Field vb = doc["velocity_bins"];
    vb.only_keys({"width_rad_s", "count"});
    VelocityBins b;
    b.width = vb["width_rad_s"].number();
    const double count = vb["count"].number();
    if (!(b.width > 0)) vb["width_rad_s"].fail("must be > 0, got " + vb["width_rad_s"].text());
    if (count != std::floor(count) || count < 1 || count > detector::kMaxVelocityBins || std::fmod(count, 2) != 1) {
      vb["count"].fail("expected an odd whole number from 1 to " + std::to_string(detector::kMaxVelocityBins) + ", got " +
                       vb["count"].text());
    }
    b.count = static_cast<int>(count);
    c.velocity_bins = b;
  }
  const auto whole = [](const Field& f) {
    const double v = f.number();
    if (v < 0 || v != std::floor(v)) f.fail("expected a whole number >= 0, got " + f.text());
    return static_cast<long>(v);
  };
  const auto logs = [&](const char* key, std::vector<SourceLog>& out) {
    if (!doc.has(key)) return;
    const Field s = doc[key];
    if (!s.is_sequence()) s.fail("expected a list of logs");
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Field log = s.at(i);
      log.only_keys({"file", "sha256", "rows"});
      out.push_back({log["file"].text(), log["sha256"].text(), whole(log["rows"])});
    }
  };
  logs("sources", c.sources);
  logs("evaluation", c.evaluation);
  if (doc.has("checks")) {
    const Field k = doc["checks"];
    if (!k.is_sequence()) k.fail("expected a list of band checks");
    for (std::size_t i = 0; i < k.size(); ++i) {
      const Field check = k.at(i);
      check.only_keys({"logs", "joint", "family", "peak_over_band", "cycles_outside", "cycles"});
      BandCheckRecord r;
      r.logs = check["logs"].text();
      if (r.logs != "training" && r.logs != "evaluation") {
        check["logs"].fail("expected training or evaluation, got '" + r.logs + "'");
      }
      r.joint = static_cast<int>(whole(check["joint"]));
      r.family = check["family"].text();
      if (det::family_index(r.family.c_str()) < 0) check["family"].fail("unknown family '" + r.family + "'");
      // .inf: a band of zero width with the residual off its centre.
      const Field peak = check["peak_over_band"];
      r.peak_over_band = peak.is_scalar() && peak.text() == ".inf" ? INFINITY : peak.number();
      if (!(r.peak_over_band >= 0)) peak.fail("must be >= 0, got " + peak.text());
      r.cycles_outside = whole(check["cycles_outside"]);
      r.cycles = whole(check["cycles"]);
      if (r.cycles_outside > r.cycles) check.fail("more cycles outside than cycles");
      c.checks.push_back(r);
    }
  }
  if (doc.has("notes")) {
    const Field n = doc["notes"];
    for (std::size_t i = 0; i < n.size(); ++i) c.notes.push_back(n.at(i).text());
  }
  const Field joints = doc["joints"];
  if (!joints.is_sequence() || joints.size() == 0) joints.fail("expected a list with one entry per joint");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Field joint = joints.at(i);
    c.joints.push_back(read_joint(joint, i));
    for (const auto& [family, values] : c.joints.back().families) {
      if (!values.table) continue;
      const Field section = joint[family];
      if (!c.velocity_bins) section.fail("velocity tables need the file's velocity_bins");
      if (static_cast<int>(values.table->model_error.size()) != c.velocity_bins->count) {
        section.fail(std::to_string(values.table->model_error.size()) + " table entries for " +
                     std::to_string(c.velocity_bins->count) + " velocity bins");
      }
    }
  }
  if (c.observer_gain.size() != c.joints.size()) {
    gains.fail(std::to_string(c.observer_gain.size()) + " gains for " + std::to_string(c.joints.size()) + " joints");
  }
  for (std::size_t i = 0; i < c.checks.size(); ++i) {
    if (c.checks[i].joint < 1 || c.checks[i].joint > static_cast<int>(c.joints.size())) {
      doc["checks"].at(i)["joint"].fail("outside 1.." + std::to_string(c.joints.size()) + ", got " +
                                        std::to_string(c.checks[i].joint));
    }
  }
  return c;
}

}  // namespace tauguard::calibration
