// The tauguard-calibration-1 YAML form of a Calibration. Numbers are written as the shortest
// text that reads back to the same double, so a file, the values it applies and the header
// emitted from it agree bit for bit.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/firmware/detector/parameters.hpp"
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

// ---- reading: every error names the file, the line and the field --------------------------

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& what) const {
    const int line = n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
    throw CalibrationError(file_ + ":" + std::to_string(line) + ": " + field + ": " + what);
  }

  YAML::Node need(const YAML::Node& parent, const char* key, const std::string& where) const {
    const YAML::Node n = parent[key];
    if (!n) fail(parent, where.empty() ? key : where + "." + key, "missing");
    return n;
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a number");
    double v = 0;
    const std::string s = n.Scalar();
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) {
      fail(n, field, "expected a finite number, got '" + s + "'");
    }
    return v;
  }

  void only_keys(const YAML::Node& map, const std::set<std::string>& keys, const std::string& field) const {
    if (!map.IsMap()) fail(map, field, "expected a mapping");
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (!keys.count(k)) fail(kv.first, field.empty() ? k : field + "." + k, "unknown field");
    }
  }

 private:
  std::string file_;
};

namespace det = ::tauguard::detector;

// A family's table: the three lists together, each a number per velocity bin (their length
// is checked against velocity_bins once the whole file is read).
FamilyCalibration::Table read_table(const Reader& rd, const YAML::Node& n, const std::string& f) {
  FamilyCalibration::Table t;
  const auto list = [&](const char* key, std::vector<double>& out) {
    const YAML::Node l = rd.need(n, key, f);
    if (!l.IsSequence()) rd.fail(l, f + "." + key, "expected a list, one value per velocity bin");
    for (std::size_t b = 0; b < l.size(); ++b) out.push_back(rd.number(l[b], f + "." + key + "[" + std::to_string(b) + "]"));
  };
  list("model_error", t.model_error);
  list("lower", t.lower);
  list("upper", t.upper);
  if (t.lower.size() != t.model_error.size() || t.upper.size() != t.model_error.size()) {
    rd.fail(n, f, "model_error, lower and upper must have the same length");
  }
  for (std::size_t b = 0; b < t.lower.size(); ++b) {
    if (!(t.lower[b] <= t.upper[b])) rd.fail(n["lower"], f + ".lower[" + std::to_string(b) + "]", "above upper");
  }
  return t;
}

// One family's section of a joint, by its description's parameters (a table's three lists
// sit at the section's level: model_error, lower, upper).
FamilyCalibration read_family(const Reader& rd, const YAML::Node& n, const det::FamilyInfo& fam, const std::string& f) {
  std::set<std::string> keys;
  std::string names;
  for (int i = 0; i < fam.param_count; ++i) {
    const det::ParamInfo& p = fam.params[i];
    if (p.kind == det::ParamKind::kTable) {
      keys.insert({"model_error", "lower", "upper"});
    } else {
      keys.insert(p.name);
    }
    names += std::string(names.empty() ? "" : ", ") + (p.kind == det::ParamKind::kTable ? "model_error, lower, upper" : p.name);
  }
  rd.only_keys(n, keys, f);
  FamilyCalibration c;
  for (int i = 0; i < fam.param_count; ++i) {
    const det::ParamInfo& p = fam.params[i];
    const std::string field = f + "." + p.name;
    switch (p.kind) {
      case det::ParamKind::kSignal:
      case det::ParamKind::kCoef:
        if (const YAML::Node v = n[p.name]) {
          const double x = rd.number(v, field);
          if (p.non_negative && !(x >= 0)) rd.fail(v, field, "must be >= 0");
          c.numbers[p.name] = x;
        }
        break;
      case det::ParamKind::kChoice:
        if (const YAML::Node v = n[p.name]) {
          const std::string x = v.as<std::string>();
          if (x != p.choice_false && x != p.choice_true) {
            rd.fail(v, field, std::string("expected ") + p.choice_false + " or " + p.choice_true + ", got '" + x + "'");
          }
          c.choices[p.name] = x == p.choice_true;
        }
        break;
      case det::ParamKind::kTable:
        if (n["model_error"] || n["lower"] || n["upper"]) c.table = read_table(rd, n, f);
        break;
    }
  }
  if (c.empty()) rd.fail(n, f, "missing (give at least one of " + names + ")");
  return c;
}

JointCalibration read_joint(const Reader& rd, const YAML::Node& n, std::size_t index) {
  const std::string where = "joints[" + std::to_string(index) + "]";
  std::set<std::string> keys = {"joint"};
  for (const det::FamilyInfo& fam : det::kFamilyInfo) keys.insert(fam.name);
  rd.only_keys(n, keys, where);
  const double joint = rd.number(rd.need(n, "joint", where), where + ".joint");
  if (joint != static_cast<double>(index + 1)) {
    rd.fail(n["joint"], where + ".joint", "expected " + std::to_string(index + 1) + " (joints in order), got " + num(joint));
  }
  JointCalibration j;
  for (const det::FamilyInfo& fam : det::kFamilyInfo) {
    if (const YAML::Node section = n[fam.name]) j.families[fam.name] = read_family(rd, section, fam, where + "." + fam.name);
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
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw CalibrationError(path + ": cannot read the calibration file");
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path + ": not valid YAML: " + e.what());
  }
  const Reader rd(path);
  try {
    rd.only_keys(doc, {"format", "robot", "control_period_s", "observer_gain", "margin", "velocity_bins", "sources",
                       "evaluation", "notes", "checks", "joints"},
                 "");
    const YAML::Node fmt = rd.need(doc, "format", "");
    if (fmt.as<std::string>() != kCalibrationFormat) {
      rd.fail(fmt, "format", "expected '" + std::string(kCalibrationFormat) + "', got '" + fmt.as<std::string>() + "'");
    }
    Calibration c;
    c.robot = rd.need(doc, "robot", "").as<std::string>();
    c.control_period_s = rd.number(rd.need(doc, "control_period_s", ""), "control_period_s");
    if (!(c.control_period_s > 0)) rd.fail(doc["control_period_s"], "control_period_s", "must be > 0");
    const YAML::Node gains = rd.need(doc, "observer_gain", "");
    if (!gains.IsSequence()) rd.fail(gains, "observer_gain", "expected a list of K_I per joint");
    for (std::size_t j = 0; j < gains.size(); ++j) c.observer_gain.push_back(rd.number(gains[j], "observer_gain"));
    if (doc["margin"]) c.margin = rd.number(doc["margin"], "margin");
    if (const YAML::Node vb = doc["velocity_bins"]) {
      rd.only_keys(vb, {"width_rad_s", "count"}, "velocity_bins");
      VelocityBins b;
      b.width = rd.number(rd.need(vb, "width_rad_s", "velocity_bins"), "velocity_bins.width_rad_s");
      const double count = rd.number(rd.need(vb, "count", "velocity_bins"), "velocity_bins.count");
      if (!(b.width > 0)) rd.fail(vb["width_rad_s"], "velocity_bins.width_rad_s", "must be > 0");
      if (count != std::floor(count) || count < 1 || count > detector::kMaxVelocityBins || std::fmod(count, 2) != 1) {
        rd.fail(vb["count"], "velocity_bins.count",
                "expected an odd whole number from 1 to " + std::to_string(detector::kMaxVelocityBins) + ", got " + num(count));
      }
      b.count = static_cast<int>(count);
      c.velocity_bins = b;
    }
    const auto logs = [&](const char* key, std::vector<SourceLog>& out) {
      const YAML::Node s = doc[key];
      if (!s) return;
      if (!s.IsSequence()) rd.fail(s, key, "expected a list of logs");
      for (std::size_t i = 0; i < s.size(); ++i) {
        const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
        rd.only_keys(s[i], {"file", "sha256", "rows"}, where);
        out.push_back({rd.need(s[i], "file", where).as<std::string>(), rd.need(s[i], "sha256", where).as<std::string>(),
                       static_cast<long>(rd.number(rd.need(s[i], "rows", where), where + ".rows"))});
      }
    };
    logs("sources", c.sources);
    logs("evaluation", c.evaluation);
    if (const YAML::Node k = doc["checks"]) {
      if (!k.IsSequence()) rd.fail(k, "checks", "expected a list of band checks");
      for (std::size_t i = 0; i < k.size(); ++i) {
        const std::string where = "checks[" + std::to_string(i) + "]";
        rd.only_keys(k[i], {"logs", "joint", "family", "peak_over_band", "cycles_outside", "cycles"}, where);
        BandCheckRecord r;
        r.logs = rd.need(k[i], "logs", where).as<std::string>();
        if (r.logs != "training" && r.logs != "evaluation") {
          rd.fail(k[i]["logs"], where + ".logs", "expected training or evaluation, got '" + r.logs + "'");
        }
        const auto whole = [&](const char* key) {
          const double v = rd.number(rd.need(k[i], key, where), where + "." + key);
          if (v < 0 || v != std::floor(v)) rd.fail(k[i][key], where + "." + key, "expected a whole number >= 0, got " + num(v));
          return static_cast<long>(v);
        };
        r.joint = static_cast<int>(whole("joint"));
        r.family = rd.need(k[i], "family", where).as<std::string>();
        if (det::family_index(r.family.c_str()) < 0) {
          rd.fail(k[i]["family"], where + ".family", "unknown family '" + r.family + "'");
        }
        // .inf: a band of zero width with the residual off its centre.
        const YAML::Node peak = rd.need(k[i], "peak_over_band", where);
        r.peak_over_band = peak.IsScalar() && peak.Scalar() == ".inf" ? INFINITY : rd.number(peak, where + ".peak_over_band");
        if (!(r.peak_over_band >= 0)) rd.fail(peak, where + ".peak_over_band", "must be >= 0");
        r.cycles_outside = whole("cycles_outside");
        r.cycles = whole("cycles");
        if (r.cycles_outside > r.cycles) rd.fail(k[i], where, "more cycles outside than cycles");
        c.checks.push_back(r);
      }
    }
    if (const YAML::Node n = doc["notes"]) {
      for (std::size_t i = 0; i < n.size(); ++i) c.notes.push_back(n[i].as<std::string>());
    }
    const YAML::Node joints = rd.need(doc, "joints", "");
    if (!joints.IsSequence() || joints.size() == 0) rd.fail(joints, "joints", "expected a list with one entry per joint");
    for (std::size_t i = 0; i < joints.size(); ++i) {
      c.joints.push_back(read_joint(rd, joints[i], i));
      for (const auto& [family, values] : c.joints.back().families) {
        if (!values.table) continue;
        const std::string f = "joints[" + std::to_string(i) + "]." + family;
        if (!c.velocity_bins) rd.fail(joints[i], f, "velocity tables need the file's velocity_bins");
        if (static_cast<int>(values.table->model_error.size()) != c.velocity_bins->count) {
          rd.fail(joints[i], f, std::to_string(values.table->model_error.size()) + " table entries for " +
                                    std::to_string(c.velocity_bins->count) + " velocity bins");
        }
      }
    }
    if (c.observer_gain.size() != c.joints.size()) {
      rd.fail(gains, "observer_gain", std::to_string(c.observer_gain.size()) + " gains for " + std::to_string(c.joints.size()) + " joints");
    }
    for (std::size_t i = 0; i < c.checks.size(); ++i) {
      if (c.checks[i].joint < 1 || c.checks[i].joint > static_cast<int>(c.joints.size())) {
        rd.fail(doc["checks"][i]["joint"], "checks[" + std::to_string(i) + "].joint",
                "outside 1.." + std::to_string(c.joints.size()) + ", got " + std::to_string(c.checks[i].joint));
      }
    }
    return c;
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path + ": " + e.what());
  }
}

}  // namespace tauguard::calibration
