// Every program's command line through CLI11 (Debian's libcli11-dev), with the conventions
// tauguard's programs share (apps/README.md):
// - --help (or -h) prints the program's own usage text, then the program exits 0;
// - options take their value as the next argument or after '=' (--out DIR, --out=DIR);
//   a repeated single-value option takes the last one;
// - a bad command line is a UsageError whose message names the option and the value; the
//   program prints "<program>: <message>" and "Run '<program> --help' for usage." and exits 2.
// Options are declared on app() with the conversions below (or the program's own), which
// throw UsageError with the program's messages; CLI11 finds them, their values and the
// positional arguments.
#pragma once

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace tauguard::apps {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CommandLine {
 public:
  explicit CommandLine(std::string program);
  CLI::App& app() { return app_; }

  // Parses the arguments (without the program name). Returns false after --help (the caller
  // prints its usage); throws UsageError for an unknown option ("unknown option '--x'"), an
  // option without its value ("--out needs a value"), an unexpected positional argument or
  // any conversion's own message.
  bool parse(const std::vector<std::string>& args);
  bool parse(int argc, const char* const* argv);

  const std::string& program() const { return program_; }

 private:
  std::string program_;
  CLI::App app_;
  bool help_ = false;
};

// A repeatable option (a vector or a callback over one): one value after each occurrence,
// the values of all occurrences kept in their order (--trajectory a --trajectory b). CLI11
// would otherwise let one occurrence take every following argument that is not an option.
CLI::Option* repeatable(CLI::Option* option);

// "<program>: <what>\nRun '<program> --help' for usage.\n" on stderr; returns 2.
int usage_error(const std::string& program, const std::string& what);

// Conversions with the messages tauguard's programs give (the option named, the value quoted).
double number(const std::string& option, const std::string& text);                 // any finite number
double positive_number(const std::string& option, const std::string& text);        // > 0
unsigned long long whole_number(const std::string& option, const std::string& text, unsigned long long min,
                                unsigned long long max);                          // in [min, max]
std::vector<double> number_list(const std::string& option, const std::string& text);  // "a,b,c"

}  // namespace tauguard::apps
