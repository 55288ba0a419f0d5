// The tauguard-calibration-1 YAML form of a Calibration. Numbers are written as the shortest
// text that reads back to the same double, so a file, the values it applies and the header
// emitted from it agree bit for bit.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/firmware/detector/parameters.hpp"
#include "tauguard/formats/common/text.hpp"
#include "tauguard/formats/common/yaml_field.hpp"
#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/formats/calibration/family_sections.hpp"

namespace tauguard::calibration {
namespace {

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

}  // namespace

std::string calibration_yaml(const Calibration& c) {
  std::string y = "# tauguard-calibrate's fit of the detector's thresholds to collision-free logs;\n"
                  "# docs/calibration.md describes every field. Absent values were not fitted.\n";
  y += std::string("format: ") + kCalibrationFormat + "\nrobot: " + c.robot + "\ncontrol_period_s: " +
       formats::round_trip(c.control_period_s) + "\nobserver_gain: [";
  for (std::size_t j = 0; j < c.observer_gain.size(); ++j) y += (j ? ", " : "") + formats::round_trip(c.observer_gain[j]);
  y += "]\nmargin: " + formats::round_trip(c.margin) + "\n";
  if (c.velocity_bins) y += velocity_bins_yaml(*c.velocity_bins);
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
           ", peak_over_band: " + (std::isinf(k.peak_over_band) ? std::string(".inf") : formats::round_trip(k.peak_over_band)) + ", cycles_outside: " + std::to_string(k.cycles_outside) +
           ", cycles: " + std::to_string(k.cycles) + "}\n";
    }
  }
  return y + family_sections_yaml(c.joints);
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
  if (doc.has("velocity_bins")) c.velocity_bins = read_velocity_bins(doc["velocity_bins"]);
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
  c.joints = read_family_sections(doc["joints"], c.velocity_bins);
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
