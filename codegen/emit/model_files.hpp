// The generated double-precision model files of one robot: a header with the sizes, the
// base parameters and the declarations, and a source with the straight-line functions.
#pragma once

#include <string>

#include "tauguard/codegen/dynamics/derived_model.hpp"

namespace tauguard::emit {

struct Provenance {
  std::string input_label;    // the description's path as recorded in the banner
  std::string input_digest;   // FNV-1a 64 of its bytes, hex
  std::string command;        // the command line that regenerates the files
  std::string band_label;     // the model band file (empty: none), as recorded in the banner
  std::string band_digest;    // FNV-1a 64 of its bytes, hex
  std::string parameters_label;   // the identified parameter file (empty: none), as recorded
  std::string parameters_digest;  // FNV-1a 64 of its bytes, hex
};

struct ModelFiles {
  std::string header_name;  // e.g. "lwr4_model.hpp"
  std::string source_name;
  std::string header;
  std::string source;
};

ModelFiles emit_model_files(const dynamics::DerivedModel& model, const Provenance& provenance);

std::string fnv1a64_hex(const std::string& bytes);
// The command the banner records: tauguard-gen with these inputs and output directory.
// With an identified parameter file, also --parameters; with a name, the generated robot's --name.
std::string regenerate_command(const std::string& input_label, const std::string& band_label,
                               const std::string& out_label, const std::string& parameters_label = "",
                               const std::string& name = "");
// The banner's input lines: the description and, when there are, the model band file and
// the identified parameter file, each with its digest, so that a change to any is drift.
std::string input_lines(const Provenance& provenance);

}  // namespace tauguard::emit
