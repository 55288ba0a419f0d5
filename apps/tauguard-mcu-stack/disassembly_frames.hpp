// Frames of the functions that have no -fcallgraph-info data (libgcc, newlib, assembly),
// read from the linked image's disassembly (`arm-none-eabi-objdump -d --no-show-raw-insn`,
// Thumb-2). A function's frame is the sum of every instruction in it that lowers sp
// (push, stmdb sp!, vpush, sub sp #N, str/strd [sp, #-N]!): more than the deepest point of
// any one path whenever a path pushes again after popping, never less, since the increments
// (pop, add sp) are not subtracted. Its callees are the targets of bl, and of branches to
// other functions (tail calls), and the next function when the last instruction can fall
// through. An sp change by a register or a move (unbounded) and a branch or call through a
// register (indirect) are recorded for the search to refuse.
#pragma once

#include <istream>
#include <string>

#include "tauguard/apps/tauguard-mcu-stack/stack_graph.hpp"

namespace tauguard::replay::stack {

// Every function of the disassembly, with FrameSource::kDisassembly. `origin` names the
// input in messages. Throws std::runtime_error if the text has no function at all.
Graph read_disassembly(std::istream& text, const std::string& origin);

}  // namespace tauguard::replay::stack
