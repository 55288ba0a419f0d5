#include "tauguard/formats/log/log_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace tauguard::calibration {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw LogError(file_ + ":" + std::to_string(line) + ": " + what);
  }

  // A number of the data or the header; the column is named in the error.
  double number(int line, const std::string& text, const std::string& where) const {
    double v = 0;
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, v);
    if (text.empty() || r.ec != std::errc() || r.ptr != end) fail(line, where + ": value '" + text + "' is not a number");
    if (!std::isfinite(v)) fail(line, where + ": value '" + text + "' is not finite");
    return v;
  }

 private:
  std::string file_;
};

// Checks the column line against t, q1..qN, tau_m1..N[, tau_s1..N]; sets dof and has_tau_s.
void parse_columns(const Reader& rd, int line, const std::vector<std::string>& cols, LogHeader& h) {
  int dof = 0;
  while (1 + dof < static_cast<int>(cols.size()) && cols[static_cast<std::size_t>(1 + dof)] == "q" + std::to_string(dof + 1)) ++dof;
  if (cols.empty() || cols[0] != "t") rd.fail(line, "column 1: expected 't', got '" + (cols.empty() ? "" : cols[0]) + "'");
  if (dof == 0) rd.fail(line, "column 2: expected 'q1', got '" + (cols.size() > 1 ? cols[1] : "") + "' (no joint angle columns)");
  const bool sensors = static_cast<int>(cols.size()) > 1 + 2 * dof;
  const auto expected = log_columns(dof, sensors);
  for (std::size_t i = 0; i < std::max(expected.size(), cols.size()); ++i) {
    const std::string col = "column " + std::to_string(i + 1);
    if (i >= cols.size()) rd.fail(line, col + ": missing column '" + expected[i] + "' (" + std::to_string(dof) + " joints)");
    if (i >= expected.size()) rd.fail(line, col + ": unexpected column '" + cols[i] + "' after the last of " + std::to_string(dof) + " joints");
    if (cols[i] != expected[i]) rd.fail(line, col + ": expected '" + expected[i] + "', got '" + cols[i] + "'");
  }
  h.dof = dof;
  h.has_tau_s = sensors;
}

}  // namespace

Log read_log(const std::string& path, const LogReadOptions& o) {
  std::ifstream in(path);
  if (!in) throw LogError(path + ": cannot read the log");
  const Reader rd(path);
  Log log;
  log.file = path;
  LogHeader& h = log.header;
  std::string raw;
  int line = 0;
  bool have_period = false, have_robot = false;
  int robot_line = 0;

  // Comment lines: the format first, then 'key: value' lines, up to the column line.
  if (!std::getline(in, raw)) rd.fail(1, "empty file; expected '# " + std::string(kLogFormat) + "'");
  line = 1;
  if (trim(raw) != std::string("# ") + kLogFormat) {
    rd.fail(1, "expected the format line '# " + std::string(kLogFormat) + "', got '" + trim(raw) + "'");
  }
  std::vector<std::string> cols;
  int column_line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trim(raw);
    if (s.empty()) continue;
    if (s[0] != '#') {
      cols = split(s);
      column_line = line;
      break;
    }
    const std::string body = trim(s.substr(1));
    const auto colon = body.find(':');
    if (colon == std::string::npos) continue;  // a free comment
    const std::string key = trim(body.substr(0, colon)), value = trim(body.substr(colon + 1));
    if (key == "robot") {
      h.robot = value;
      have_robot = true;
      robot_line = line;
    } else if (key == "control_period_s") {
      h.control_period_s = rd.number(line, value, "control_period_s");
      if (!(h.control_period_s > 0)) rd.fail(line, "control_period_s: value '" + value + "' must be > 0");
      have_period = true;
    } else {
      h.metadata.emplace_back(key, value);
    }
  }
  if (column_line == 0) rd.fail(line, "no column line (t,q1..,tau_m1..) after the header");
  if (!have_robot) rd.fail(column_line, "the header has no '# robot: NAME' line");
  if (!have_period) rd.fail(column_line, "the header has no '# control_period_s: T' line");
  if (!o.robot.empty() && h.robot != o.robot) {
    rd.fail(robot_line, "robot: value '" + h.robot + "' is not the robot asked for, '" + o.robot + "'");
  }
  parse_columns(rd, column_line, cols, h);

  const int n = h.dof;
  const double T = h.control_period_s;
  const std::size_t fields = cols.size();
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trim(raw);
    if (s.empty() || s[0] == '#') continue;
    const auto f = split(s);
    if (f.size() != fields) {
      rd.fail(line, std::to_string(f.size()) + " values, expected " + std::to_string(fields) + " (one per column)");
    }
    const double t = rd.number(line, f[0], "column 1 (t)");
    if (!log.t.empty()) {
      const double prev = log.t.back(), step = t - prev;
      if (!(step > 0)) {
        rd.fail(line, "column 1 (t): value '" + f[0] + "' is not after the previous time " + std::to_string(prev) +
                          " s (time must increase)");
      }
      if (std::fabs(step - T) > o.period_tolerance * T) {
        std::ostringstream m;
        m << "column 1 (t): value '" << f[0] << "': a step of " << step << " s from the previous row, "
          << "the control period is " << T << " s (tolerance " << o.period_tolerance * 100 << " %): a gap in the log";
        rd.fail(line, m.str());
      }
    }
    log.t.push_back(t);
    for (std::size_t i = 1; i < fields; ++i) {
      const double v = rd.number(line, f[i], "column " + std::to_string(i + 1) + " (" + cols[i] + ")");
      const int block = static_cast<int>(i - 1) / n;
      (block == 0 ? log.q : block == 1 ? log.tau_m : log.tau_s).push_back(v);
    }
  }
  if (log.rows() < o.min_rows) {
    rd.fail(line, std::to_string(log.rows()) + " data rows, at least " + std::to_string(o.min_rows) +
                      " are needed to calibrate (--min-rows)");
  }
  return log;
}

}  // namespace tauguard::calibration
