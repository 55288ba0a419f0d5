// The shim's own cost per datagram, without sockets: ShimProcessor::process (parse,
// validate, sequence, the fixed-point LWR detector, the reply) on a stream of a resting
// LWR's datagrams. A benchmark command, not a test: it prints figures.
//
//   bench_fri_shim [DATAGRAMS]      (default 200000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fri_resting_arm.hpp"
#include "tauguard/hal/fri_shim/shim_processor.hpp"

int main(int argc, char** argv) {
  using namespace tauguard::fri;
  const long n = argc > 1 ? std::atol(argv[1]) : 200000;
  if (n <= 0) {
    std::fprintf(stderr, "bench_fri_shim: DATAGRAMS must be a positive count, got '%s'\n", argv[1]);
    return 2;
  }
  ShimConfig c;
  c.parameters = shim_parameters(CommandedTorque::kSensor, "");
  ShimProcessor p(c);
  test::RestingArm arm;
  std::vector<double> ns;
  ns.reserve(static_cast<std::size_t>(n));
  std::uint8_t reply[kCommandSize];
  for (long k = 0; k < n; ++k) {
    const auto bytes = arm.bytes(static_cast<std::uint16_t>(k));
    const auto t0 = std::chrono::steady_clock::now();
    const ProcessOutcome o = p.process(bytes.data(), bytes.size(), reply);
    const auto t1 = std::chrono::steady_clock::now();
    if (!o.stepped) {
      std::fprintf(stderr, "bench_fri_shim: datagram %ld rejected (%s)\n", k, rejection_name(o.parse.reason));
      return 1;
    }
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) { return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))]; };
  std::printf("ShimProcessor::process, %ld datagrams: median %.2f us, 99th percentile %.2f us, max %.2f us\n", n,
              at(0.5) / 1e3, at(0.99) / 1e3, ns.back() / 1e3);
  return 0;
}
