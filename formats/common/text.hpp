// Numbers as text: in error messages, and in files that must read back to the same value.
#pragma once

#include <charconv>
#include <sstream>
#include <string>

namespace tauguard::formats {

// The shortest decimal that reads back to the same double ("0.1", "2.5e-05"): what the YAML
// writers write, so that a file, the values read from it and a header emitted from it agree
// bit for bit.
inline std::string round_trip(double v) {
  char b[32];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}

// The same as a C++ double literal ("1.0", not "1", which would be an int).
inline std::string cpp_double(double v) {
  std::string s = round_trip(v);
  if (s.find_first_of(".e") == std::string::npos && s.find_first_of("in") == std::string::npos) s += ".0";
  return s;
}

}  // namespace tauguard::formats

namespace tauguard::sim {

// Numbers in error messages: ten significant digits ("2.5", "1e-09"), so a message quotes the
// value the user wrote rather than std::to_string's fixed six decimals.
inline std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace tauguard::sim
