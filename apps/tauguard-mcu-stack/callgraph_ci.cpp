#include "tauguard/apps/tauguard-mcu-stack/callgraph_ci.hpp"

#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>

namespace tauguard::replay::stack {

namespace {

// The quoted value after `key: ` on a VCG line, with \n and \" unescaped; nullopt if absent.
std::optional<std::string> field(const std::string& line, const std::string& key) {
  const std::string start = key + ": \"";
  std::size_t p = line.find(start);
  if (p == std::string::npos) return std::nullopt;
  std::string value;
  for (p += start.size(); p < line.size(); ++p) {
    const char c = line[p];
    if (c == '"') return value;
    if (c == '\\' && p + 1 < line.size()) {
      const char e = line[++p];
      value += e == 'n' ? '\n' : e;
    } else {
      value += c;
    }
  }
  return std::nullopt;  // unterminated
}

// "N bytes (static|dynamic|dynamic,bounded)": the frame and its kind; false for any other line.
bool parse_frame_line(const std::string& line, std::uint32_t& bytes, std::string& kind) {
  const std::string middle = " bytes (";
  const std::size_t m = line.find(middle);
  if (m == std::string::npos || m == 0 || line.back() != ')') return false;
  for (std::size_t i = 0; i < m; ++i) {
    if (line[i] < '0' || line[i] > '9') return false;
  }
  kind = line.substr(m + middle.size(), line.size() - 1 - (m + middle.size()));
  if (kind != "static" && kind != "dynamic" && kind != "dynamic,bounded") return false;
  bytes = static_cast<std::uint32_t>(std::stoul(line.substr(0, m)));
  return true;
}

}  // namespace

std::string symbol_of_title(const std::string& title) {
  const std::size_t colon = title.rfind(':');
  std::string s = colon == std::string::npos ? title : title.substr(colon + 1);
  if (!s.empty() && s.front() == '*') s.erase(0, 1);
  return s;
}

void read_callgraph_file(const std::string& path, Graph& graph, std::set<std::string>& called) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::map<std::string, Function> defined;  // by title, this file only
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  const auto bad = [&](const std::string& what) {
    return std::runtime_error(path + ":" + std::to_string(line_number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (line.rfind("graph: {", 0) == 0) {
      header_seen = true;
    } else if (line.rfind("node: {", 0) == 0) {
      const auto title = field(line, "title");
      const auto label = field(line, "label");
      if (!title || !label) throw bad("node without a title or label");
      if (*title == "__indirect_call") continue;
      // "NAME\nFILE:LINE:COL\nN bytes (KIND)" for a definition; fewer lines otherwise.
      const std::size_t last_break = label->rfind('\n');
      const std::string last = last_break == std::string::npos ? "" : label->substr(last_break + 1);
      std::uint32_t bytes = 0;
      std::string kind;
      if (!parse_frame_line(last, bytes, kind)) continue;  // called here, defined elsewhere
      Function f;
      f.symbol = symbol_of_title(*title);
      f.display = label->substr(0, label->find('\n'));
      const std::size_t first_break = label->find('\n');
      f.where = label->substr(first_break + 1, last_break - first_break - 1);
      f.frame_bytes = bytes;
      f.source = FrameSource::kCompiler;
      f.bounded_dynamic = kind == "dynamic,bounded";
      if (kind == "dynamic") {
        f.unbounded = "a dynamic stack allocation without a bound (GCC: \"" + last + "\", " + f.where + ")";
      }
      defined[*title] = std::move(f);
    } else if (line.rfind("edge: {", 0) == 0) {
      const auto source = field(line, "sourcename");
      const auto target = field(line, "targetname");
      if (!source || !target) throw bad("edge without a sourcename or targetname");
      auto it = defined.find(*source);
      if (it == defined.end()) throw bad("edge from \"" + *source + "\", which this file does not define above");
      if (*target == "__indirect_call") {
        it->second.indirect_calls.push_back(field(line, "label").value_or(it->second.where));
      } else {
        const std::string callee = symbol_of_title(*target);
        it->second.callees.insert(callee);
        called.insert(callee);
      }
    } else if (!line.empty() && line != "}") {
      throw bad("not a line of GCC's -fcallgraph-info output: \"" + line.substr(0, 60) + "\"");
    }
  }
  if (!header_seen) throw std::runtime_error(path + ": no \"graph: {\" line (not a -fcallgraph-info file)");
  for (auto& [title, f] : defined) merge_into(graph, std::move(f));
}

}  // namespace tauguard::replay::stack
