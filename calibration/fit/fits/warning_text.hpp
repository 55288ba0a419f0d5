// Numbers in the fits' warnings: four significant digits ("0.02", "5.992e-05"), enough to
// recognise a value without std::to_string's fixed six decimals.
#pragma once

#include <sstream>
#include <string>

namespace tauguard::calibration {

inline std::string warning_number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace tauguard::calibration
