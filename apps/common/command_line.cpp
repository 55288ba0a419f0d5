#include "tauguard/apps/common/command_line.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tauguard::apps {

CommandLine::CommandLine(std::string program) : program_(std::move(program)), app_(program_) {
  // The programs' own usage texts replace CLI11's generated help.
  app_.set_help_flag();
  app_.add_flag("-h,--help", help_);
  app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app_.allow_extras();  // reported below, in tauguard's words
}

bool CommandLine::parse(const std::vector<std::string>& args) {
  // --help anywhere wins, as it always has, whatever else is wrong.
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") return false;
  }
  // An option that takes a value, with none after it (the next argument is missing or is an
  // option itself): named as such, before CLI11 reads the line.
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 3 && a.rfind("--", 0) == 0 && a.back() == '=') {  // --out= with nothing after it
      const CLI::Option* o = app_.get_option_no_throw(a.substr(0, a.size() - 1));
      if (o != nullptr && o->get_expected_min() > 0) throw UsageError(a.substr(0, a.size() - 1) + " needs a value");
    }
    if (a.size() < 2 || a[0] != '-' || a.find('=') != std::string::npos) continue;
    const CLI::Option* o = app_.get_option_no_throw(a);
    if (o == nullptr || o->get_expected_min() == 0) continue;
    if (i + 1 >= args.size() || (args[i + 1].size() > 1 && args[i + 1][0] == '-' && args[i + 1][1] == '-')) {
      throw UsageError(a + " needs a value");
    }
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 reads them from the back
  try {
    app_.parse(reversed);
  } catch (const UsageError&) {
    throw;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  for (const std::string& extra : app_.remaining()) {
    if (!extra.empty() && extra[0] == '-') throw UsageError("unknown option '" + extra + "'");
    throw UsageError("unexpected argument '" + extra + "'");
  }
  return !help_;
}

bool CommandLine::parse(int argc, const char* const* argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parse(args);
}

CLI::Option* repeatable(CLI::Option* option) {
  return option->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

int usage_error(const std::string& program, const std::string& what) {
  std::fprintf(stderr, "%s: %s\nRun '%s --help' for usage.\n", program.c_str(), what.c_str(), program.c_str());
  return 2;
}

double number(const std::string& option, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    throw UsageError(option + ": not a number: '" + text + "'");
  }
  return v;
}

double positive_number(const std::string& option, const std::string& text) {
  const double v = number(option, text);
  if (!(v > 0)) throw UsageError(option + ": not a positive number: '" + text + "'");
  return v;
}

unsigned long long whole_number(const std::string& option, const std::string& text, unsigned long long min,
                                unsigned long long max) {
  std::size_t used = 0;
  unsigned long long n = 0;
  try {
    if (!text.empty() && text[0] != '-') n = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || n < min || n > max) {
    throw UsageError(option + ": not a whole number in " + std::to_string(min) + ".." + std::to_string(max) + ": '" + text + "'");
  }
  return n;
}

std::vector<double> number_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    out.push_back(number(option, text.substr(at, comma - at)));
    at = comma + 1;
  }
  return out;
}

}  // namespace tauguard::apps
