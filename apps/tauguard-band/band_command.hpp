// tauguard-band as a function: parses the arguments, loads robot, filter, trajectories and
// B_Theta input, measures, prints, writes the band file and reads it back with codegen's
// loader. Exit status 0, 1 (run-time failure) or 2 (bad input).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace tauguard::calibration::band {

int run_band_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace tauguard::calibration::band
