#include "tauguard/apps/tauguard-mcu-stack/stack_worst_path.hpp"

#include <map>

namespace tauguard::replay::stack {

namespace {

struct Search {
  const Graph& graph;
  std::map<std::string, std::pair<std::uint32_t, std::string>> done;  // symbol -> (bytes, worst callee)
  std::vector<std::string> on_path;                                    // the chain being explored

  std::string chain(const std::string& last) const {
    std::string s;
    for (const std::string& f : on_path) s += f + " -> ";
    return s + last;
  }

  std::uint32_t visit(const std::string& symbol) {
    if (const auto d = done.find(symbol); d != done.end()) return d->second.first;
    for (const std::string& f : on_path) {
      if (f == symbol) throw StackRefusal("recursion: " + chain(symbol) + " (a cycle has no bound)");
    }
    const auto it = graph.find(symbol);
    if (it == graph.end()) {
      throw StackRefusal("no frame for " + symbol + " (path " + chain(symbol) +
                         "): not in the .ci files, not in the disassembly, not assumed (--assume " + symbol + "=BYTES)");
    }
    const Function& f = it->second;
    if (!f.unbounded.empty()) throw StackRefusal("unbounded frame in " + symbol + ": " + f.unbounded + " (path " + chain(symbol) + ")");
    if (!f.indirect_calls.empty()) {
      throw StackRefusal("indirect call in " + symbol + " at " + f.indirect_calls.front() + " (path " + chain(symbol) +
                         "; name its targets with --indirect " + symbol + "=T1,T2,...)");
    }
    on_path.push_back(symbol);
    std::uint32_t deepest = 0;
    std::string via;
    for (const std::string& c : f.callees) {
      const std::uint32_t b = visit(c);
      if (via.empty() || b > deepest) {
        deepest = b;
        via = c;
      }
    }
    on_path.pop_back();
    const std::uint32_t total = f.frame_bytes + deepest;
    done[symbol] = {total, via};
    return total;
  }
};

}  // namespace

WorstPath worst_path(const Graph& graph, const std::string& root) {
  Search s{graph, {}, {}};
  WorstPath w;
  w.bytes = s.visit(root);
  for (std::string at = root; !at.empty(); at = s.done.at(at).second) w.frames.push_back(&graph.at(at));
  return w;
}

}  // namespace tauguard::replay::stack
