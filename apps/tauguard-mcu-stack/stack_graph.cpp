#include "tauguard/apps/tauguard-mcu-stack/stack_graph.hpp"

#include <algorithm>

namespace tauguard::replay::stack {

const char* to_string(FrameSource s) {
  switch (s) {
    case FrameSource::kCompiler: return "compiler";
    case FrameSource::kDisassembly: return "disassembly";
    case FrameSource::kAssumed: return "assumed";
  }
  return "?";
}

void merge_into(Graph& graph, Function f) {
  auto it = graph.find(f.symbol);
  if (it == graph.end()) {
    graph.emplace(f.symbol, std::move(f));
    return;
  }
  Function& g = it->second;
  if (f.frame_bytes > g.frame_bytes) {
    g.frame_bytes = f.frame_bytes;
    g.where = f.where;
    g.bounded_dynamic = f.bounded_dynamic;
  }
  if (g.unbounded.empty()) g.unbounded = f.unbounded;
  g.callees.insert(f.callees.begin(), f.callees.end());
  g.indirect_calls.insert(g.indirect_calls.end(), f.indirect_calls.begin(), f.indirect_calls.end());
}

}  // namespace tauguard::replay::stack
