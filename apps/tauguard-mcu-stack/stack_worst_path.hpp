// The worst-case stack from a root of the call graph: the largest sum of frames along any
// call chain, and that chain. Refuses (throws StackRefusal naming the function) rather than
// return a figure that is not a bound: recursion (a cycle), a call through a pointer, a frame
// without a bound, a callee with no frame at all.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/tauguard-mcu-stack/stack_graph.hpp"

namespace tauguard::replay::stack {

struct StackRefusal : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct WorstPath {
  std::uint32_t bytes = 0;
  std::vector<const Function*> frames;  // root first
};

WorstPath worst_path(const Graph& graph, const std::string& root);

}  // namespace tauguard::replay::stack
