// tauguard-band: the model-based band (B_Q, B_Theta, the per-joint constant) of a robot on
// its trajectories. docs/calibration.md, "The model-based band".
#include <iostream>
#include <string>
#include <vector>

#include "tauguard/apps/tauguard-band/band_command.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return tauguard::calibration::band::run_band_command(args, std::cout, std::cerr);
}
