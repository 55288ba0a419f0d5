// tauguard-mcu-stack: the worst-case stack of a Cortex-M image from its call graph
// (docs/results/mcu.md, "Image sizes"). Reads the compiler's -fcallgraph-info=su files of the
// image's objects (callgraph_ci.*), takes the frames of the functions compiled elsewhere
// (libgcc, newlib) from the linked image's disassembly (disassembly_frames.*) or from
// --assume, and prints for each root the largest sum of frames along a call chain with that
// chain, saying for every frame where its figure comes from. Refuses (exit 1, naming the
// function) where no bound exists: recursion, an indirect call not resolved by --indirect,
// a dynamic frame, a callee with no figure.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/apps/tauguard-mcu-stack/callgraph_ci.hpp"
#include "tauguard/apps/tauguard-mcu-stack/disassembly_frames.hpp"
#include "tauguard/apps/tauguard-mcu-stack/stack_worst_path.hpp"

namespace {

namespace st = tauguard::replay::stack;
namespace fs = std::filesystem;

constexpr const char* kUsage = R"(usage: tauguard-mcu-stack [options] CI_FILE_OR_DIRECTORY...

The worst-case stack of an image from its call graph: every *.ci file given, or found under
a directory given (GCC's -fcallgraph-info=su output, one per object of the image). Give
only the image's own objects: those of another image in the same directory would be merged
in (functions of one name take the largest frame and all callees: still a bound, a looser one).
For the replay image of build/release/mcu/m4f:
  tauguard-mcu-stack --elf build/release/mcu/m4f/tauguard-replay.elf \
    --indirect tauguard_reset_handler= build/release/mcu/m4f/CMakeFiles/{tauguard-replay,board_mps2,firmware_robot}.dir

options:
  --elf IMAGE             take the frames of functions without .ci data (libgcc, newlib) from
                          IMAGE's disassembly (runs OBJDUMP -d --no-show-raw-insn IMAGE)
  --objdump PROG          the disassembler for --elf (default arm-none-eabi-objdump)
  --disassembly FILE      the same from a saved `objdump -d --no-show-raw-insn` listing
  --assume NAME=BYTES     the whole stack of NAME (its frame and everything it calls) is
                          BYTES; only for a function without .ci data
  --indirect CALLER=T,... the calls through a pointer in CALLER go only to T,...; an empty
                          list says they never run (e.g. an empty .init_array)
  --root NAME             a root (repeatable): a symbol, or a unique part of a function's
                          demangled name; default: tauguard_reset_handler and step_out_of_line
  --exception NAME        an exception handler that may interrupt the deepest point of the
                          first root (default tauguard_unexpected_exception; "none" for none)
  --exception-frame BYTES what the core pushes on exception entry (default 108: the FP
                          extended frame of 104 bytes and 4 of alignment; 36 without an FPU)
  --help                  this text

Exit status: 0 bounds printed, 1 refused (recursion, an indirect call, an unbounded frame,
a callee without a figure: the message names the function), 2 bad command line or input.
)";

struct Options {
  std::vector<std::string> inputs;
  std::string elf, objdump = "arm-none-eabi-objdump", disassembly;
  std::map<std::string, std::uint32_t> assume;
  std::map<std::string, std::vector<std::string>> indirect;
  std::vector<std::string> roots;
  std::string exception = "tauguard_unexpected_exception";
  std::uint32_t exception_frame = 108;
};

using tauguard::apps::UsageError;

std::uint32_t parse_bytes(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  unsigned long v = 0;
  try {
    v = std::stoul(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v > 0xFFFFFFFFul) {
    throw UsageError(option + ": \"" + text + "\" is not a byte count");
  }
  return static_cast<std::uint32_t>(v);
}

std::pair<std::string, std::string> split_assignment(const std::string& option, const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw UsageError(option + ": expected NAME=VALUE, got \"" + text + "\"");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

// --assume NAME=BYTES, into assume.
void add_assumption(const std::string& text, std::map<std::string, std::uint32_t>& assume) {
  const auto [name, bytes] = split_assignment("--assume", text);
  assume[name] = parse_bytes("--assume " + name, bytes);
}

// --indirect CALLER=T,...: the targets join those already given for CALLER.
void add_indirect_targets(const std::string& text, std::map<std::string, std::vector<std::string>>& indirect) {
  const auto [caller, list] = split_assignment("--indirect", text);
  std::vector<std::string>& targets = indirect[caller];
  std::stringstream s(list);
  for (std::string t; std::getline(s, t, ',');) {
    if (!t.empty()) targets.push_back(t);
  }
}

// Fills o; false after --help. Throws UsageError for a bad command line.
bool parse(int argc, char** argv, Options& o) {
  tauguard::apps::CommandLine cli("tauguard-mcu-stack");
  CLI::App& app = cli.app();
  app.add_option("inputs", o.inputs);
  app.add_option("--elf", o.elf);
  app.add_option("--objdump", o.objdump);
  app.add_option("--disassembly", o.disassembly);
  tauguard::apps::repeatable(app.add_option_function<std::vector<std::string>>("--assume", [&](const std::vector<std::string>& texts) {
    for (const std::string& text : texts) add_assumption(text, o.assume);
  }));
  tauguard::apps::repeatable(app.add_option_function<std::vector<std::string>>("--indirect", [&](const std::vector<std::string>& texts) {
    for (const std::string& text : texts) add_indirect_targets(text, o.indirect);
  }));
  tauguard::apps::repeatable(app.add_option("--root", o.roots));
  app.add_option("--exception", o.exception);
  app.add_option_function<std::string>("--exception-frame", [&](const std::string& v) {
    o.exception_frame = parse_bytes("--exception-frame", v);
  });
  if (!cli.parse(argc, argv)) return false;
  if (o.inputs.empty()) throw UsageError("no .ci file or directory given");
  if (!o.elf.empty() && !o.disassembly.empty()) throw UsageError("--elf and --disassembly: give one");
  if (o.roots.empty()) o.roots = {"tauguard_reset_handler", "step_out_of_line"};
  if (o.exception == "none") o.exception.clear();
  return true;
}

std::vector<std::string> ci_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    if (fs::is_directory(in)) {
      std::vector<std::string> found;
      for (const auto& e : fs::recursive_directory_iterator(in)) {
        if (e.is_regular_file() && e.path().extension() == ".ci") found.push_back(e.path().string());
      }
      if (found.empty()) throw UsageError(in + ": no .ci file under this directory (built with -fcallgraph-info=su?)");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(in)) {
      files.push_back(in);
    } else {
      throw UsageError(in + ": no such file or directory");
    }
  }
  return files;
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

st::Graph disassemble(const Options& o) {
  if (!o.disassembly.empty()) {
    std::ifstream in(o.disassembly);
    if (!in) throw UsageError(o.disassembly + ": cannot open");
    return st::read_disassembly(in, o.disassembly);
  }
  const std::string command = shell_quoted(o.objdump) + " -d --no-show-raw-insn " + shell_quoted(o.elf);
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw UsageError("cannot run " + command);
  std::string text;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  if (pclose(pipe) != 0) throw UsageError(command + " failed (is " + o.elf + " an ARM ELF image?)");
  std::istringstream in(text);
  return st::read_disassembly(in, o.elf);
}

// The compiler's functions, then those only the disassembly or an assumption knows.
st::Graph build_graph(const Options& o, const std::vector<std::string>& files,
                      std::vector<std::string>& calls_only_in_disassembly, std::vector<std::string>& calls_not_in_image) {
  st::Graph graph;
  std::set<std::string> called;
  for (const std::string& f : files) st::read_callgraph_file(f, graph, called);
  for (const auto& [name, bytes] : o.assume) {
    if (graph.count(name) != 0) {
      throw UsageError("--assume " + name + ": the compiler gives its frame (" + graph.at(name).where + "); assume only what has no .ci data");
    }
    st::Function f;
    f.symbol = f.display = name;
    f.where = "--assume";
    f.frame_bytes = bytes;
    f.source = st::FrameSource::kAssumed;
    graph.emplace(name, std::move(f));
  }
  if (!o.elf.empty() || !o.disassembly.empty()) {
    const st::Graph code = disassemble(o);
    // A compiled function's calls as linked: any direct call or branch to another function
    // that its .ci does not list (a stale .ci, a veneer) is added, and a branch through a
    // register counts as an indirect call; the union bounds either.
    for (auto& [symbol, f] : graph) {
      const auto linked = code.find(symbol);
      if (linked == code.end() || f.source != st::FrameSource::kCompiler) continue;
      for (const std::string& c : linked->second.callees) {
        if (f.callees.insert(c).second) calls_only_in_disassembly.push_back(symbol + " -> " + c);
      }
      if (f.indirect_calls.empty() && !linked->second.indirect_calls.empty()) {
        f.indirect_calls.push_back(linked->second.indirect_calls.front() + " (in the disassembly)");
      }
    }
    // A call the .ci files list to a function that neither they nor the image define cannot
    // be made by the code as linked: the linker resolves every direct call to a defined
    // symbol. GCC's call graph keeps library calls it planned at expansion and removed later
    // (the detector's friction_step lists __aeabi_uldivmod beside the __aeabi_ldivmod its
    // code calls, and the image has no __aeabi_uldivmod). Such a call is dropped and listed.
    for (auto& [symbol, f] : graph) {
      for (auto c = f.callees.begin(); c != f.callees.end();) {
        if (graph.count(*c) == 0 && code.count(*c) == 0) {
          calls_not_in_image.push_back(symbol + " -> " + *c);
          c = f.callees.erase(c);
        } else {
          ++c;
        }
      }
    }
    // Only what the compiled functions reach: the rest of the image needs no figure.
    std::vector<std::string> todo;
    for (const auto& [symbol, f] : graph) todo.insert(todo.end(), f.callees.begin(), f.callees.end());
    while (!todo.empty()) {
      const std::string s = todo.back();
      todo.pop_back();
      if (graph.count(s) != 0) continue;
      const auto it = code.find(s);
      if (it == code.end()) continue;  // the search names it if a root reaches it
      graph.emplace(s, it->second);
      todo.insert(todo.end(), it->second.callees.begin(), it->second.callees.end());
    }
  }
  for (const auto& [caller, targets] : o.indirect) {
    const auto it = graph.find(caller);
    if (it == graph.end()) throw UsageError("--indirect " + caller + ": no such function in the call graph");
    if (it->second.indirect_calls.empty()) throw UsageError("--indirect " + caller + ": it makes no indirect call");
    it->second.indirect_calls.clear();
    it->second.callees.insert(targets.begin(), targets.end());
  }
  return graph;
}

std::string resolve_root(const st::Graph& graph, const std::string& name) {
  if (graph.count(name) != 0) return name;
  std::vector<std::string> matches;
  for (const auto& [symbol, f] : graph) {
    if (f.display.find(name) != std::string::npos) matches.push_back(symbol);
  }
  if (matches.size() == 1) return matches.front();
  if (matches.empty()) throw UsageError("root " + name + ": no function of that symbol or name");
  std::string list;
  for (const std::string& m : matches) list += "\n  " + m + " (" + graph.at(m).display + ")";
  throw UsageError("root " + name + ": several functions match, give the symbol:" + list);
}

void reach(const st::Graph& graph, const std::string& s, std::set<std::string>& seen) {
  if (!seen.insert(s).second) return;
  for (const std::string& c : graph.at(s).callees) reach(graph, c, seen);
}

void print_path(const std::string& title, const st::WorstPath& w) {
  std::printf("%s: %u bytes\n  %7s %7s  %-11s %s\n", title.c_str(), w.bytes, "frame", "depth", "figure", "function");
  std::uint32_t depth = 0;
  for (const st::Function* f : w.frames) {
    depth += f->frame_bytes;
    std::printf("  %7u %7u  %-11s %s  [%s%s]\n", f->frame_bytes, depth, st::to_string(f->source), f->display.c_str(),
                f->where.c_str(), f->bounded_dynamic ? ", dynamic,bounded" : "");
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    if (!parse(argc, argv, o)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  } catch (const UsageError& e) {
    return tauguard::apps::usage_error("tauguard-mcu-stack", e.what());
  }
  try {
    const std::vector<std::string> files = ci_files(o.inputs);
    std::vector<std::string> calls_only_in_disassembly, calls_not_in_image;
    const st::Graph graph = build_graph(o, files, calls_only_in_disassembly, calls_not_in_image);
    std::vector<std::string> roots;
    for (const std::string& r : o.roots) roots.push_back(resolve_root(graph, r));
    const std::string handler = o.exception.empty() ? "" : resolve_root(graph, o.exception);

    std::vector<st::WorstPath> paths;
    for (const std::string& r : roots) paths.push_back(st::worst_path(graph, r));
    std::printf("tauguard-mcu-stack: %zu .ci files, worst-case stack (bytes, sums of frames along the deepest call chain)\n",
                files.size());
    for (std::size_t k = 0; k < roots.size(); ++k) print_path("from " + graph.at(roots[k]).display, paths[k]);
    if (!handler.empty()) {
      const st::WorstPath h = st::worst_path(graph, handler);
      print_path("exception handler " + graph.at(handler).display, h);
      std::printf("with one exception at the deepest point of %s: %u + %u (exception entry) + %u = %u bytes\n",
                  roots.front().c_str(), paths.front().bytes, o.exception_frame, h.bytes,
                  paths.front().bytes + o.exception_frame + h.bytes);
      roots.push_back(handler);
    }
    // Where the figures come from, over everything the roots reach.
    std::set<std::string> seen;
    for (const std::string& r : roots) reach(graph, r, seen);
    std::map<st::FrameSource, std::vector<std::string>> by_source;
    for (const std::string& s : seen) {
      const st::Function& f = graph.at(s);
      by_source[f.source].push_back(f.source == st::FrameSource::kCompiler ? s : s + " " + std::to_string(f.frame_bytes));
    }
    std::printf("figures: %zu functions reached; from the compiler (.ci): %zu", seen.size(),
                by_source[st::FrameSource::kCompiler].size());
    for (const auto source : {st::FrameSource::kDisassembly, st::FrameSource::kAssumed}) {
      std::printf("; %s: %zu", source == st::FrameSource::kDisassembly ? "from the disassembly" : "assumed (--assume)",
                  by_source[source].size());
      const char* separator = " (";
      for (const std::string& s : by_source[source]) {
        std::printf("%s%s", separator, s.c_str());
        separator = ", ";
      }
      if (!by_source[source].empty()) std::printf(")");
    }
    std::printf("\n");
    if (!o.elf.empty() || !o.disassembly.empty()) {
      std::printf("calls in the disassembly that the .ci files do not list (added): %zu", calls_only_in_disassembly.size());
      for (const std::string& c : calls_only_in_disassembly) std::printf("; %s", c.c_str());
      std::printf("\n");
      std::printf("calls the .ci files list to functions the image does not contain (dropped): %zu", calls_not_in_image.size());
      for (const std::string& c : calls_not_in_image) std::printf("; %s", c.c_str());
      std::printf("\n");
    }
    for (const auto& [caller, targets] : o.indirect) {
      std::printf("assumed (--indirect): the indirect calls of %s go to", caller.c_str());
      if (targets.empty()) std::printf(" nothing (they never run)");
      for (const std::string& t : targets) std::printf(" %s", t.c_str());
      std::printf("\n");
    }
    return 0;
  } catch (const st::StackRefusal& e) {
    std::fprintf(stderr, "tauguard-mcu-stack: refused, no bound: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-mcu-stack: %s\n", e.what());
    return 2;
  }
}
