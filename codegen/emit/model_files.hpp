// The generated double-precision model files of one robot: a header with the sizes, the
// base parameters and the declarations, and a source with the straight-line functions.
#pragma once

#include <string>

#include "dynamics/derived_model.hpp"

namespace tauguard::emit {

struct Provenance {
  std::string input_label;    // the description's path as recorded in the banner
  std::string input_digest;   // FNV-1a 64 of its bytes, hex
  std::string command;        // the command line that regenerates the files
};

struct ModelFiles {
  std::string header_name;  // e.g. "lwr4_model.hpp"
  std::string source_name;
  std::string header;
  std::string source;
};

ModelFiles emit_model_files(const dynamics::DerivedModel& model, const Provenance& provenance);

std::string fnv1a64_hex(const std::string& bytes);

}  // namespace tauguard::emit
