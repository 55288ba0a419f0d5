// Numbers in error messages: shortest round-trip-ish form ("2.5", "1e-09"), so a message
// quotes the value the user wrote rather than std::to_string's fixed six decimals.
#pragma once

#include <sstream>
#include <string>

namespace tauguard::sim {

inline std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace tauguard::sim
