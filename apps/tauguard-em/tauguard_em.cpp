// tauguard-em: the trajectory estimation metric EM[q] of a trajectory file (thesis eq. 3.28,
// 3.32). Everything is in em_command.cpp; `tauguard-em --help` describes the options.
#include <iostream>
#include <string>
#include <vector>

#include "tauguard/apps/tauguard-em/em_command.hpp"

int main(int argc, char** argv) {
  return tauguard::calibration::run_em_command(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
