// tauguard-mcu-corrupt IN.tgout OUT.tgout CYCLE FIELD_INDEX
// Test support: copies a replay output file with the lowest bit of one field element of one
// cycle flipped (FIELD_INDEX counts the elements as tauguard-mcu-compare names them), and
// prints that element's name. The ctest mcu_compare_names_first_difference runs the compare
// on the result: it must fail and name this cycle and field, or it could not be trusted.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/formats/replay/output_fields.hpp"
#include "tauguard/formats/replay/replay_file.hpp"

namespace {

constexpr const char* kUsage =
    "Usage: tauguard-mcu-corrupt IN.tgout OUT.tgout CYCLE FIELD_INDEX\n\n"
    "Test support: copies a replay output file with the lowest bit of one field element of one\ncycle flipped, and prints that element's name (ctest mcu_compare_names_first_difference).\nExit status: 0 written; 1 a run-time failure; 2 a bad command line.\n";

// A missing argument: the usage line on stderr, exit status 2.
int usage() {
  std::fprintf(stderr, "usage: tauguard-mcu-corrupt IN.tgout OUT.tgout CYCLE FIELD_INDEX\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tauguard::replay;
  std::string in_path, out_path, cycle_text, index_text;
  try {
    tauguard::apps::CommandLine cli("tauguard-mcu-corrupt");
    cli.app().add_option("in", in_path);
    cli.app().add_option("out", out_path);
    cli.app().add_option("cycle", cycle_text);
    cli.app().add_option("field_index", index_text);
    if (!cli.parse(argc, argv)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (index_text.empty()) return usage();
  } catch (const tauguard::apps::UsageError& e) {
    return tauguard::apps::usage_error("tauguard-mcu-corrupt", e.what());
  }
  try {
    OutputFile f = read_outputs(in_path);
    const auto cycle = static_cast<std::size_t>(std::strtoul(cycle_text.c_str(), nullptr, 10));
    const auto index = static_cast<std::size_t>(std::strtoul(index_text.c_str(), nullptr, 10));
    if (cycle >= f.records()) throw std::runtime_error("cycle beyond the file");
    const std::vector<FieldValue> names = f.fields(cycle);
    if (index >= names.size()) throw std::runtime_error("field index beyond the record");
    // Little-endian on the wire: the element's lowest bit is bit 0 of its first byte.
    f.bytes[f.header_bytes + cycle * f.record_bytes + names[index].offset] ^= 1u;
    write_output_bytes(out_path, f);
    std::printf("flipped cycle %zu field %s\n", cycle, names[index].name.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-mcu-corrupt: %s\n", e.what());
    return 2;
  }
}
