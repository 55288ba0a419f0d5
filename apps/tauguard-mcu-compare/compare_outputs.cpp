// tauguard-mcu-compare EXPECTED.tgout ACTUAL.tgout
// Compares two replay output files (replay_format.hpp) cycle by cycle and field by field:
// the host build's outputs against the image's. Exit 0 when every field of every cycle is
// equal; 1 with the first differing cycle and field printed; 2 on a bad file.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/formats/replay/output_fields.hpp"
#include "tauguard/formats/replay/replay_file.hpp"

namespace {

constexpr const char* kUsage =
    "Usage: tauguard-mcu-compare EXPECTED.tgout ACTUAL.tgout\n\n"
    "Compares two replay output files cycle by cycle and field by field: the host build's\noutputs against an image's (docs/mcu.md).\nExit status: 0 every field of every cycle equal; 1 the first difference printed; 2 a bad\ncommand line or file.\n";

// A missing argument: the usage line on stderr, exit status 2.
int usage() {
  std::fprintf(stderr, "usage: tauguard-mcu-compare EXPECTED.tgout ACTUAL.tgout\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tauguard::replay;
  std::string expected_path, actual_path;
  try {
    tauguard::apps::CommandLine cli("tauguard-mcu-compare");
    cli.app().add_option("expected", expected_path);
    cli.app().add_option("actual", actual_path);
    if (!cli.parse(argc, argv)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (actual_path.empty()) return usage();
  } catch (const tauguard::apps::UsageError& e) {
    return tauguard::apps::usage_error("tauguard-mcu-compare", e.what());
  }
  try {
    const OutputFile expected = read_outputs(expected_path);
    const OutputFile actual = read_outputs(actual_path);
    if (expected.joints != actual.joints) {
      std::printf("DIFFERENT: %d joints expected, %d actual (%s against %s)\n", expected.joints, actual.joints,
                  expected_path.c_str(), actual_path.c_str());
      return 1;
    }
    const std::size_t n = std::min(expected.records(), actual.records());
    std::size_t fields = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::vector<FieldValue> e = expected.fields(k);
      const std::vector<FieldValue> a = actual.fields(k);
      fields = e.size();
      for (std::size_t i = 0; i < e.size(); ++i) {
        if (e[i].value != a[i].value) {
          std::printf("DIFFERENT: first difference at cycle %zu (input sequence %zu), field %s: expected %lld, actual %lld "
                      "(%s against %s)\n",
                      k, k + 1, e[i].name.c_str(), static_cast<long long>(e[i].value), static_cast<long long>(a[i].value),
                      expected_path.c_str(), actual_path.c_str());
          return 1;
        }
      }
    }
    if (expected.records() != actual.records() || expected.header.cycles != actual.header.cycles) {
      std::printf("DIFFERENT: %zu cycles expected (header %u), %zu actual (header %u); equal up to cycle %zu\n",
                  expected.records(), expected.header.cycles, actual.records(), actual.header.cycles, n);
      return 1;
    }
    std::printf("bit-exact: %zu cycles, %zu fields each, %s equal to %s (%s)\n", n, fields, actual_path.c_str(), expected_path.c_str(),
                actual.header.board[0] != '\0' ? actual.header.board : "host");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-mcu-compare: %s\n", e.what());
    return 2;
  }
}
