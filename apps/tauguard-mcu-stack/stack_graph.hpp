// The call graph that tauguard-mcu-stack sums (stack_bound.cpp): one entry per linked
// symbol, with its frame, where that figure comes from, and its callees. Filled from the
// compiler's -fcallgraph-info=su files (callgraph_ci.*), the image's disassembly
// (disassembly_frames.*) and the user's --assume; searched by stack_worst_path.*.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace tauguard::replay::stack {

enum class FrameSource { kCompiler, kDisassembly, kAssumed };

const char* to_string(FrameSource s);

struct Function {
  std::string symbol;    // the linker's name (mangled)
  std::string display;   // demangled where the compiler gave it, for the reader
  std::string where;     // source position (compiler) or address (disassembly)
  std::uint32_t frame_bytes = 0;
  FrameSource source = FrameSource::kCompiler;
  bool bounded_dynamic = false;  // GCC's "dynamic,bounded": the figure includes the bound
  // Non-empty: this function's frame has no bound (GCC's "dynamic", or an instruction that
  // moves sp by an amount the disassembly cannot tell); the search refuses it.
  std::string unbounded;
  std::set<std::string> callees;
  std::vector<std::string> indirect_calls;  // the call sites (or instructions) through a pointer
};

// symbol -> function. Several definitions of one symbol (a weak default and the strong
// override, an inline function in several objects, two static functions of one name) are
// merged to the largest frame and the union of the callees: whichever the linker kept, the
// merged entry bounds it.
using Graph = std::map<std::string, Function>;

void merge_into(Graph& graph, Function f);

}  // namespace tauguard::replay::stack
