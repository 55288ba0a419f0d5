// tauguard-filter: Butterworth low-pass design -> firmware constants (SosDesign, double and Q29).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/codegen/filters/butterworth.hpp"

namespace fs = std::filesystem;
using namespace tauguard;

namespace {

const char* kUsage = R"(usage: tauguard-filter --order N --cutoff-hz FC --rate-hz FS --name NAME [options]

Designs a digital Butterworth low-pass (bilinear transform, cutoff prewarped) as a cascade
of second-order sections with unit DC gain, and writes it as a constant of type
tauguard::detector::SosDesign (double and Q29 coefficients) for the detector firmware.

options:
  --order N          filter order, 1 to 8
  --cutoff-hz FC     -3 dB frequency in Hz, 0 < FC < FS/2
  --rate-hz FS       sample rate in Hz, > 0 (for example 333.3333333333333 for a 3 ms cycle)
  --name NAME        file and constant name: lower-case letters, digits and single '_',
                     starting with a letter; writes DIR/NAME.hpp with the constant k<Name>
                     (each '_'-separated part capitalised at its first letter; a '_' stays
                     between two digits: butterworth5_20hz_1khz -> kButterworth5_20Hz1Khz)
  --out DIR          output directory (default firmware/generated/filters)
  --check            write nothing; exit 1 if DIR/NAME.hpp differs from what would be
                     written (drift check)
  --source-root DIR  record --out relative to DIR in the file's banner (default: .)
  --quiet            print nothing on success
  --help             this text

exit status: 0 success, 1 file out of date (--check), 2 bad arguments, 3 internal error.
)";

constexpr const char* kDefaultOut = "firmware/generated/filters";

[[noreturn]] void bad(const std::string& message) {
  std::cerr << "tauguard-filter: " << message << "\n";
  std::exit(2);
}

// Shortest round-trip text: the regeneration command in the banner names exactly the
// double that was designed with, and is the same however the user spelled it.
std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// 17 significant digits: enough for every double to read back bit-exactly.
std::string g17(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  // A literal without '.', 'e', "inf" or "nan" would be an integer literal, and a double
  // constant should look like one.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int parse_order(const std::string& v) {
  int n = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size()) throw apps::UsageError("--order '" + v + "' is not an integer");
  if (n < codegen::filters::kMinOrder || n > codegen::filters::kMaxOrder)
    throw apps::UsageError("--order " + v + " is outside 1.." + std::to_string(codegen::filters::kMaxOrder));
  return n;
}

double parse_hz(const std::string& option, const std::string& v) {
  double x = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size() || v.empty())
    throw apps::UsageError(option + " '" + v + "' is not a number");
  if (!std::isfinite(x) || !(x > 0)) throw apps::UsageError(option + " " + v + " must be a finite frequency > 0");
  return x;
}

std::string checked_name(const std::string& name) {
  bool ok = !name.empty() && name[0] >= 'a' && name[0] <= 'z' && name.back() != '_';
  for (std::size_t i = 0; ok && i < name.size(); ++i) {
    const char c = name[i];
    ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || (c == '_' && name[i - 1] != '_');
  }
  if (!ok)
    throw apps::UsageError("--name '" + name +
                           "' must be lower-case letters, digits and single '_', start with a letter and not end with '_'");
  return name;
}

// --out and --source-root: a directory, so not empty.
std::string checked_directory(const std::string& option, const std::string& dir) {
  if (dir.empty()) throw apps::UsageError(option + " '' is not a directory");
  return dir;
}

std::string camel_name(const std::string& name) {
  std::string out = "k";
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('_', start), name.size());
    std::string part = name.substr(start, end - start);
    // Digits of two parts would run together (5 and 20 -> "520"); keep them apart.
    if (!part.empty() && std::isdigit(static_cast<unsigned char>(part[0])) &&
        std::isdigit(static_cast<unsigned char>(out.back())))
      out += '_';
    for (char& c : part) {
      if (c >= 'a' && c <= 'z') {
        c = static_cast<char>(c - 'a' + 'A');
        break;
      }
    }
    out += part;
    start = end + 1;
  }
  return out;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Request {
  int order = 0;
  double cutoff_hz = 0, rate_hz = 0;
  std::string name, out_label;
};

std::string emit_header(const Request& r, const detector::SosDesign& d) {
  namespace f = codegen::filters;
  const std::string command = "tauguard-filter --order " + std::to_string(r.order) + " --cutoff-hz " +
                              shortest(r.cutoff_hz) + " --rate-hz " + shortest(r.rate_hz) + " --name " + r.name +
                              " --out " + r.out_label;
  const double K = std::tan(std::numbers::pi * r.cutoff_hz / r.rate_hz);
  const double omega = 2 * r.rate_hz * K;
  const double h_fc = f::magnitude_at(d, r.cutoff_hz, r.rate_hz);
  const double dc = f::dc_gain(d), dc_q = f::dc_gain_q29(d);
  const double tau = f::group_delay_at_dc(d), tau_q = f::group_delay_at_dc_q29(d);
  int first_order = 0;
  for (int i = 0; i < d.sections; ++i) first_order += d.section[i].a2 == 0 && d.section[i].b2 == 0;

  std::ostringstream o;
  o << "// GENERATED FILE - DO NOT EDIT.\n"
    << "// Generator: tauguard-filter 1 (codegen/filters)\n"
    << "// Regenerate (from the source root): " << command << "\n"
    << "//   (all shipped filters: cmake --build --preset release --target regenerate_filters)\n"
    << "//\n"
    << "// Design: digital Butterworth low-pass, order " << r.order << ", cutoff " << shortest(r.cutoff_hz)
    << " Hz, sample rate " << shortest(r.rate_hz) << " Hz (period " << fixed(1000 / r.rate_hz, 6) << " ms),\n"
    << "//   bilinear transform with the cutoff prewarped: Omega = 2 fs tan(pi fc/fs) = " << g17(omega)
    << " rad/s;\n"
    << "//   " << d.sections << " section(s) (" << d.sections - first_order << " second-order, " << first_order
    << " first-order), each with unit DC gain, ordered by increasing pole radius.\n"
    << "// -3 dB check: |H(f_c)| = " << g17(h_fc) << " (1/sqrt(2) = " << g17(1 / std::sqrt(2.0)) << "), "
    << fixed(20 * std::log10(h_fc), 6) << " dB\n"
    << "// DC gain: double cascade " << g17(dc) << ", Q29 cascade " << g17(dc_q) << " (error "
    << g17(dc_q - 1) << ")\n"
    << "// Group delay at DC: " << g17(tau) << " samples = " << fixed(1000 * tau / r.rate_hz, 6)
    << " ms (Q29 cascade: " << g17(tau_q) << " samples)\n"
    << "//\n"
    << "// Section s: y[k] = b0 x[k] + b1 x[k-1] + b2 x[k-2] - a1 y[k-1] - a2 y[k-2]; section_q29 holds\n"
    << "// round(c * 2^29) of a1, a2, b0, b2, and b1 = 2^29 + a1 + a2 - b0 - b2 (raw), which keeps the\n"
    << "// quantised DC gain exactly 1 (docs/filters.md).\n"
    << "#pragma once\n\n"
    << "#include \"detector/sos_filter_design.hpp\"\n\n"
    << "namespace tauguard::generated::filters {\n\n"
    << "inline constexpr tauguard::detector::SosDesign " << camel_name(r.name) << " = "
    << f::sos_design_initializer(d, g17, "") << ";\n\n"
    << "}  // namespace tauguard::generated::filters\n";
  return o.str();
}

// The command line as given; the required options stay empty when missing.
struct FilterOptions {
  std::optional<int> order;
  std::optional<double> cutoff, rate;
  std::optional<std::string> name, out_dir, source_root;
  bool check = false, quiet = false;
};

// Fills o; false after --help. Throws apps::UsageError for a bad command line.
bool parse_command_line(int argc, char** argv, FilterOptions& o) {
  apps::CommandLine cli("tauguard-filter");
  CLI::App& app = cli.app();
  app.add_option_function<std::string>("--order", [&](const std::string& v) { o.order = parse_order(v); });
  app.add_option_function<std::string>("--cutoff-hz", [&](const std::string& v) { o.cutoff = parse_hz("--cutoff-hz", v); });
  app.add_option_function<std::string>("--rate-hz", [&](const std::string& v) { o.rate = parse_hz("--rate-hz", v); });
  app.add_option_function<std::string>("--name", [&](const std::string& v) { o.name = checked_name(v); });
  app.add_option_function<std::string>("--out", [&](const std::string& v) { o.out_dir = checked_directory("--out", v); });
  app.add_option_function<std::string>("--source-root", [&](const std::string& v) {
    o.source_root = checked_directory("--source-root", v);
  });
  app.add_flag("--check", o.check);
  app.add_flag("--quiet", o.quiet);
  return cli.parse(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  FilterOptions o;
  try {
    if (!parse_command_line(argc, argv, o)) {
      std::cout << kUsage;
      return 0;
    }
  } catch (const apps::UsageError& e) {
    return apps::usage_error("tauguard-filter", e.what());
  }
  for (const auto& [given, option] :
       {std::pair{o.order.has_value(), "--order"}, std::pair{o.cutoff.has_value(), "--cutoff-hz"},
        std::pair{o.rate.has_value(), "--rate-hz"}, std::pair{o.name.has_value(), "--name"}}) {
    if (!given) {
      std::cerr << "tauguard-filter: " << option << " is required\n" << kUsage;
      return 2;
    }
  }
  if (!(*o.cutoff < 0.5 * *o.rate))
    bad("--cutoff-hz " + shortest(*o.cutoff) + " must be below half of --rate-hz " + shortest(*o.rate) + " (" +
        shortest(0.5 * *o.rate) + " Hz)");

  try {
    Request r;
    r.order = *o.order;
    r.cutoff_hz = *o.cutoff;
    r.rate_hz = *o.rate;
    r.name = *o.name;
    const fs::path dir = o.out_dir.value_or(kDefaultOut);
    r.out_label =
        fs::absolute(dir).lexically_normal().lexically_relative(fs::absolute(o.source_root.value_or(".")).lexically_normal())
            .generic_string();
    if (r.out_label.empty()) r.out_label = dir.generic_string();

    detector::SosDesign d;
    try {
      d = codegen::filters::butterworth_design(r.order, r.cutoff_hz, r.rate_hz);
    } catch (const std::invalid_argument& e) {
      bad(std::string("design rejected: ") + e.what());
    }
    const std::string text = emit_header(r, d);
    const fs::path file = dir / (r.name + ".hpp");

    if (o.check) {
      if (!fs::exists(file) || read_file(file) != text) {
        std::cerr << "tauguard-filter: " << file.generic_string()
                  << (fs::exists(file) ? " differs from what this command would write" : " is missing")
                  << "; regenerate it with the same options without --check (shipped filters: cmake --build"
                  << " --preset release --target regenerate_filters)\n";
        return 1;
      }
      if (!o.quiet) std::cout << file.generic_string() << " is up to date\n";
      return 0;
    }
    fs::create_directories(dir);
    std::ofstream out(file, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::cerr << "tauguard-filter: cannot write " << file.generic_string() << "\n";
      return 3;
    }
    if (!o.quiet)
      std::cout << "wrote " << file.generic_string() << ": order " << r.order << ", " << d.sections
                << " sections, group delay at DC " << fixed(codegen::filters::group_delay_at_dc(d), 4)
                << " samples, Q29 DC gain error " << g17(codegen::filters::dc_gain_q29(d) - 1) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "tauguard-filter: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
