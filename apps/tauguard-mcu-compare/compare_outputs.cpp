// tauguard-mcu-compare EXPECTED.tgout ACTUAL.tgout
// Compares two replay output files (replay_format.hpp) cycle by cycle and field by field:
// the host build's outputs against the image's. Exit 0 when every field of every cycle is
// equal; 1 with the first differing cycle and field printed; 2 on a bad file.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <vector>

#include "tauguard/formats/replay/output_fields.hpp"
#include "tauguard/formats/replay/replay_file.hpp"

int main(int argc, char** argv) {
  using namespace tauguard::replay;
  if (argc != 3) {
    std::fprintf(stderr, "usage: tauguard-mcu-compare EXPECTED.tgout ACTUAL.tgout\n");
    return 2;
  }
  try {
    const OutputFile expected = read_outputs(argv[1]);
    const OutputFile actual = read_outputs(argv[2]);
    const std::size_t n = std::min(expected.outputs.size(), actual.outputs.size());
    std::size_t fields = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::vector<FieldValue> e = flatten(expected.outputs[k]);
      const std::vector<FieldValue> a = flatten(actual.outputs[k]);
      fields = e.size();
      for (std::size_t i = 0; i < e.size(); ++i) {
        if (e[i].value != a[i].value) {
          std::printf("DIFFERENT: first difference at cycle %zu (input sequence %zu), field %s: expected %lld, actual %lld "
                      "(%s against %s)\n",
                      k, k + 1, e[i].name.c_str(), static_cast<long long>(e[i].value), static_cast<long long>(a[i].value),
                      argv[1], argv[2]);
          return 1;
        }
      }
    }
    if (expected.outputs.size() != actual.outputs.size() || expected.header.cycles != actual.header.cycles) {
      std::printf("DIFFERENT: %zu cycles expected (header %u), %zu actual (header %u); equal up to cycle %zu\n",
                  expected.outputs.size(), expected.header.cycles, actual.outputs.size(), actual.header.cycles, n);
      return 1;
    }
    std::printf("bit-exact: %zu cycles, %zu fields each, %s equal to %s (%s)\n", n, fields, argv[2], argv[1],
                actual.header.board[0] != '\0' ? actual.header.board : "host");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-mcu-compare: %s\n", e.what());
    return 2;
  }
}
