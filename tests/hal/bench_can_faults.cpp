// The fault-injection campaign of docs/can-protocol.md as a benchmark run: each of the
// eight IEC 61784-3 communication errors injected N times (default 1000) at random cycles
// into the simulated LWR's CAN traffic; prints the counts and exits non-zero if any error
// went undetected, was not stopped in the promised cycle, or let a corrupted payload through.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "can_fault_campaign.hpp"

namespace {

void usage() {
  std::printf(
      "usage: bench_can_faults [--per-kind N] [--seed S]\n"
      "  Injects each of the eight IEC 61784-3 communication errors (corruption, unintended\n"
      "  repetition, incorrect sequence, loss, unacceptable delay, insertion, masquerade,\n"
      "  addressing) N times (default 1000) at random cycles into the CAN joint-module\n"
      "  traffic of a simulated LWR feeding the fixed-point detector, and prints per error:\n"
      "  injected, detected in the promised cycle, safe output asserted in that cycle, stop\n"
      "  heard by the modules one cycle later, worst latency in cycles, and the receiver's\n"
      "  fault classes. Exit status 1 if any check failed.\n"
      "  --seed S   random seed (default 1)\n");
}

bool parse_count(const char* flag, const char* text, unsigned long long max, unsigned long long& out) {
  char* end = nullptr;
  out = std::strtoull(text, &end, 10);
  if (end == text || *end != '\0' || out == 0 || out > max) {
    std::fprintf(stderr, "bench_can_faults: %s: '%s' is not a number in 1..%llu\n", flag, text, max);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned long long per_kind = 1000, seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    }
    if ((a == "--per-kind" || a == "--seed") && i + 1 < argc) {
      if (!parse_count(a.c_str(), argv[++i], a == "--seed" ? ~0ull : 10000000ull, a == "--seed" ? seed : per_kind)) {
        return 2;
      }
      continue;
    }
    std::fprintf(stderr, "bench_can_faults: unknown or incomplete argument '%s' (see --help)\n", a.c_str());
    return 2;
  }
  const tauguard::test::CampaignResult r = tauguard::test::run_can_fault_campaign(static_cast<int>(per_kind), seed);
  std::printf("%s", tauguard::test::format_campaign(r).c_str());
  bool ok = r.payload_mismatches == 0 && r.faults_without_injection == 0 && r.collisions == 0 && r.not_released == 0;
  for (const auto& k : r.kind) {
    ok = ok && k.detected == k.injected && k.asserted_in_time == k.injected && k.modules_stopped == k.injected &&
         k.max_latency_cycles == 0;
  }
  std::printf("%s\n", ok ? "PASS: every injected error detected and stopped in the promised cycle"
                         : "FAIL: see the counts above");
  return ok ? 0 : 1;
}
