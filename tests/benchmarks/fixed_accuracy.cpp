// Prints, for every generated fixed-point function of the shipped robots, the proven bound
// on |error| and the largest error measured over random in-range states (10^6 by default)
// against the double code. A figure-printing command, not a test:
//   build/release/tests/fixed_accuracy [--states N] [--robot NAME]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "lwr4/lwr4_model.hpp"
#include "lwr4/lwr4_model_fx.hpp"
#include "lwr4/lwr4_model_fx_bounds.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model_fx.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model_fx_bounds.hpp"
#include "puma560/puma560_model.hpp"
#include "puma560/puma560_model_fx.hpp"
#include "puma560/puma560_model_fx_bounds.hpp"
#include "support/fixed_models.hpp"
#include "support/robots.hpp"

TAUGUARD_FIXED_API(lwr4)
TAUGUARD_FIXED_API(lwr4_zero_pattern)
TAUGUARD_FIXED_API(puma560)

using namespace tauguard;

namespace {

template <class Api>
int report(int states) {
  std::vector<std::string> names = test::kObserverFunctions;
  names.insert(names.end(), test::kRegressorFunctions.begin(), test::kRegressorFunctions.end());
  const auto robot = test::shipped_robot(Api::name);
  const auto r = test::check_fixed<Api>(robot, states, 7, names);
  const auto corners = test::check_fixed_corners<Api>(robot);
  std::printf("%s, %d random states and %d range corners:\n", Api::name, states, 3 * 2 * (1 << Api::n));
  std::printf("  %-30s %14s %14s %10s %s\n", "function", "proven bound", "max measured", "max ratio", "saturated");
  int bad = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double ratio = std::max(r[k].worst_ratio, corners[k].worst_ratio);
    const bool sat = r[k].saturated || corners[k].saturated;
    std::printf("  %-30s %14.3e %14.3e %10.3f %s\n", (r[k].name + "_fx").c_str(), r[k].max_bound,
                std::max(r[k].worst_error, corners[k].worst_error), ratio, sat ? "YES" : "no");
    bad += ratio > 1.0 || sat;
  }
  return bad;
}

}  // namespace

int main(int argc, char** argv) {
  int states = 1000000;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help")) {
      std::printf("usage: fixed_accuracy [--states N] [--robot lwr4|lwr4_zero_pattern|puma560]\n"
                  "Largest measured error of every fixed-point function against its proven bound.\n"
                  "Exit status 1 if any error exceeds its bound or any state saturates.\n");
      return 0;
    } else if (!std::strcmp(argv[i], "--states") && i + 1 < argc) {
      states = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--robot") && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::fprintf(stderr, "fixed_accuracy: unknown argument '%s' (see --help)\n", argv[i]);
      return 2;
    }
  }
  int bad = 0;
  if (only.empty() || only == "lwr4") bad += report<test::lwr4_fx_api>(states);
  if (only.empty() || only == "lwr4_zero_pattern") bad += report<test::lwr4_zero_pattern_fx_api>(states);
  if (only.empty() || only == "puma560") bad += report<test::puma560_fx_api>(states);
  return bad == 0 ? 0 : 1;
}
