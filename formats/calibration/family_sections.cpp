#include "tauguard/formats/calibration/family_sections.hpp"

#include <cmath>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/firmware/detector/parameters.hpp"
#include "tauguard/formats/common/text.hpp"

namespace tauguard::calibration {
namespace {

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
    for (std::size_t b = 0; b < t.size(); ++b) out += (b ? ", " : "") + formats::round_trip(t[b]);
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
        y += "      " + std::string(p.name) + ": " + formats::round_trip(v->second) + "\n";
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
      value = formats::round_trip(v->second);
    }
    fields += (fields.empty() ? "" : ", ") + std::string(p.name) + ": " + value;
  }
  return "    " + std::string(fam.name) + ": {" + fields + "}\n";
}

}  // namespace

VelocityBins read_velocity_bins(const Field& vb) {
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
  return b;
}

std::string velocity_bins_yaml(const VelocityBins& b) {
  return "velocity_bins: {width_rad_s: " + formats::round_trip(b.width) + ", count: " + std::to_string(b.count) + "}\n";
}

std::vector<JointCalibration> read_family_sections(const Field& joints, const std::optional<VelocityBins>& bins) {
  if (!joints.is_sequence() || joints.size() == 0) joints.fail("expected a list with one entry per joint");
  std::vector<JointCalibration> out;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Field joint = joints.at(i);
    out.push_back(read_joint(joint, i));
    for (const auto& [family, values] : out.back().families) {
      if (!values.table) continue;
      const Field section = joint[family];
      if (!bins) section.fail("velocity tables need the file's velocity_bins");
      if (static_cast<int>(values.table->model_error.size()) != bins->count) {
        section.fail(std::to_string(values.table->model_error.size()) + " table entries for " +
                     std::to_string(bins->count) + " velocity bins");
      }
    }
  }
  return out;
}

std::string family_sections_yaml(const std::vector<JointCalibration>& joints) {
  std::string y = "joints:\n";
  for (std::size_t i = 0; i < joints.size(); ++i) {
    y += "  - joint: " + std::to_string(i + 1) + "\n";
    for (const det::FamilyInfo& fam : det::kFamilyInfo) {
      const auto f = joints[i].families.find(fam.name);
      if (f != joints[i].families.end() && !f->second.empty()) y += family_yaml(fam, f->second);
    }
  }
  return y;
}

FamilyAssignmentsCpp family_assignments_cpp(const std::vector<JointCalibration>& joints,
                                            const std::optional<VelocityBins>& bins, const std::string& prefix) {
  FamilyAssignmentsCpp out;
  const auto num = [](double v) { return formats::cpp_double(v); };
  // The velocity tables as arrays at namespace scope, copied by loops: one line per table
  // rather than one assignment per entry.
  const auto table_name = [&](std::size_t joint, const char* family, const char* table) {
    return prefix + std::to_string(joint + 1) + family + table;
  };
  const auto array = [&](const std::string& name, const std::vector<double>& t) {
    out.arrays += "inline constexpr double " + name + "[" + std::to_string(t.size()) + "] = {";
    for (std::size_t b = 0; b < t.size(); ++b) out.arrays += (b ? ", " : "") + num(t[b]);
    out.arrays += "};\n";
  };
  for (std::size_t i = 0; i < joints.size(); ++i) {
    for (const det::FamilyInfo& fam : det::kFamilyInfo) {
      const auto found = joints[i].families.find(fam.name);
      if (found == joints[i].families.end() || !found->second.table || found->second.table->model_error.empty()) continue;
      const FamilyCalibration::Table& t = *found->second.table;
      if (!bins) throw CalibrationError("velocity tables without velocity_bins");
      array(table_name(i, fam.cpp_name, "ModelError"), t.model_error);
      array(table_name(i, fam.cpp_name, "Lower"), t.lower);
      array(table_name(i, fam.cpp_name, "Upper"), t.upper);
    }
  }
  std::string& h = out.body;
  if (bins) {
    h += "  // The bins the velocity tables refer to.\n  p.velocity_bin_width = " + num(bins->width) +
         ";\n  p.velocity_bins = " + std::to_string(bins->count) + ";\n";
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "] = ";
    h += "  // joint " + std::to_string(i + 1) + "\n";
    // Family by family, parameter by parameter, as the families' descriptions list them.
    for (const det::FamilyInfo& fam : det::kFamilyInfo) {
      const auto found = joints[i].families.find(fam.name);
      if (found == joints[i].families.end()) continue;
      const FamilyCalibration& k = found->second;
      for (int q = 0; q < fam.param_count; ++q) {
        const det::ParamInfo& p = fam.params[q];
        const std::string member = "p." + std::string(p.member);
        if (p.kind == det::ParamKind::kChoice) {
          if (const auto v = k.choices.find(p.name); v != k.choices.end()) {
            h += "  " + member + at + (v->second ? "true" : "false") + ";\n";
          }
        } else if (p.kind == det::ParamKind::kTable) {
          if (!k.table || k.table->model_error.empty()) continue;
          const std::string t = member + "[" + std::to_string(i) + "].";
          h += "  for (int b = 0; b < " + std::to_string(k.table->model_error.size()) + "; ++b) {\n    " + t +
               "model_error[b] = " + table_name(i, fam.cpp_name, "ModelError") + "[b];\n    " + t + "lower[b] = " +
               table_name(i, fam.cpp_name, "Lower") + "[b];\n    " + t + "upper[b] = " + table_name(i, fam.cpp_name, "Upper") +
               "[b];\n  }\n";
        } else if (const auto v = k.numbers.find(p.name); v != k.numbers.end()) {
          h += "  " + member + at + num(v->second) + ";\n";
        }
      }
    }
  }
  return out;
}

}  // namespace tauguard::calibration
