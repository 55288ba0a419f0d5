// GCC's -fcallgraph-info=su output (one VCG file per object, OBJECT.ci): a node per
// function defined there, labelled "NAME\nFILE:LINE:COL\nN bytes (static|dynamic|
// dynamic,bounded)"; nodes without that third line for the functions it calls but does not
// define; "__indirect_call" for a call through a pointer; an edge per call (tail calls
// included). Titles of non-public or weak symbols are "FILE:symbol", and a symbol named by
// an asm label is "*symbol".
#pragma once

#include <string>

#include "tauguard/apps/tauguard-mcu-stack/stack_graph.hpp"

namespace tauguard::replay::stack {

// Adds every function the file defines to `graph` (merge_into) and records in `called`
// every symbol it calls. Throws std::runtime_error naming the file, line and what is wrong.
void read_callgraph_file(const std::string& path, Graph& graph, std::set<std::string>& called);

// The linker's symbol for a .ci title: without the "FILE:" qualifier and the "*" of an asm label.
std::string symbol_of_title(const std::string& title);

}  // namespace tauguard::replay::stack
