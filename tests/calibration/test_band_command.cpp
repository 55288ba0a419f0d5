// tauguard-band as a user runs it, in process: the written file is accepted by codegen's own
// loader (load_model_band) with the measured bounds in it, absolute B_Theta from a
// confidence-interval file, bad input with exit status 2 naming the option or file, and the
// filter catalogue equal to the shipped list (TAUGUARD_FILTERS).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "tauguard/apps/tauguard-band/band_command.hpp"
#include "tauguard/calibration/band/filter_catalogue.hpp"
#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/filters/butterworth.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/robot/model_band.hpp"
#include "support/test_files.hpp"

namespace band = tauguard::calibration::band;
namespace fs = std::filesystem;

namespace {

const std::string kRoot = TAUGUARD_SOURCE_DIR;

struct CommandRun {
  int status;
  std::string out, err;
};

CommandRun run(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int status = band::run_band_command(args, out, err);
  return {status, out.str(), err.str()};
}

std::string temp_path(const std::string& name) { return tauguard::test::output_path("band_command", name); }

TEST(BandCommand, WrittenFileLoadsWithTheMeasuredBounds) {
  const std::string out = temp_path("lwr4_band.yaml");
  const CommandRun r = run({"--robot", kRoot + "/robots/lwr4.yaml", "--trajectory",
                     kRoot + "/host_sim/trajectories/ch3_lwr_trajectory1.yaml", "--encoder-counts", "1048576",
                     "--noise-sigma", "1e-6", "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("B_Q, the largest"), std::string::npos) << r.out;
  const auto robot = tauguard::robot::load_yaml(kRoot + "/robots/lwr4.yaml");
  const auto b = tauguard::robot::load_model_band(out, robot, 0);
  ASSERT_EQ(b.qdd.size(), 7u);
  ASSERT_EQ(b.qd_products.size(), 21u);
  EXPECT_TRUE(b.theta_is_relative);
  EXPECT_DOUBLE_EQ(b.theta_relative, 0.02);
  // Joints 1, 2, 4 move: their bounds are the filter's lag plus noise; the held joints see
  // the noise only, far less.
  EXPECT_GT(b.qdd[0], 0.05);
  EXPECT_GT(b.qdd[0], 3 * b.qdd[2]);
  EXPECT_GT(b.qd_squares[0], 10 * b.qd_squares[2]);
  EXPECT_GT(b.qd_products[0], 10 * b.qd_products[21 - 1]);  // (1,2) moving, (6,7) held
}

TEST(BandCommand, AbsoluteThetaFromConfidenceIntervals) {
  const auto robot = tauguard::robot::load_yaml(kRoot + "/robots/puma560.yaml");
  const std::size_t np = tauguard::dynamics::derive(robot).base.independent.size();
  const std::string ci = temp_path("puma_ci.yaml");
  {
    std::ofstream f(ci);
    f << "format: tauguard-theta-bounds-1\nrobot: puma560\nconfidence: 0.95\nhalf_width: [";
    for (std::size_t p = 0; p < np; ++p) f << (p ? ", " : "") << 0.001 * static_cast<double>(p + 1);
    f << "]\nsource: \"a test\"\n";
  }
  const std::string out = temp_path("puma_band.yaml");
  // A short piece of motion: the puma's Table 5.1 trajectory.
  const CommandRun r = run({"--robot", kRoot + "/robots/puma560.yaml", "--trajectory",
                     kRoot + "/host_sim/trajectories/ch5_puma_table5_1.yaml", "--filter", "butterworth5_20hz_333hz",
                     "--theta-bounds", ci, "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto b = tauguard::robot::load_model_band(out, robot, np);
  ASSERT_FALSE(b.theta_is_relative);
  ASSERT_EQ(b.theta_absolute.size(), np);
  for (std::size_t p = 0; p < np; ++p) EXPECT_NEAR(b.theta_absolute[p], 0.001 * static_cast<double>(p + 1), 1e-9);

  // One too few: exit 2, the file and the field named.
  {
    std::ofstream f(ci);
    f << "format: tauguard-theta-bounds-1\nrobot: puma560\nhalf_width: [1, 2]\nsource: x\n";
  }
  const CommandRun bad = run({"--robot", kRoot + "/robots/puma560.yaml", "--trajectory",
                       kRoot + "/host_sim/trajectories/ch5_puma_table5_1.yaml", "--theta-bounds", ci});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(ci + ":3: half_width: expected a list of " + std::to_string(np)), std::string::npos) << bad.err;
}

// tauguard-identify's parameter file as --theta-bounds: B_Theta is every base parameter's
// `bound`, the names checked against the model's.
TEST(BandCommand, AbsoluteThetaFromAnIdentifiedParameterFile) {
  const auto robot = tauguard::robot::load_yaml(kRoot + "/robots/puma560.yaml");
  const auto names = tauguard::dynamics::derive(robot).base.names;
  const std::string params = temp_path("puma_identified.yaml");
  auto write = [&](std::size_t swap_at) {
    std::ofstream f(params);
    f << "format: tauguard-identification-1\nrobot: puma560\nsources: [a.csv]\ntorque: commanded\n"
         "fit: {method: relative_weight_elimination}\nbase_parameters:\n";
    for (std::size_t p = 0; p < names.size(); ++p) {
      const std::string& name = p == swap_at ? names[p + 1] : names[p];
      f << "  - {name: " << name << ", value: 1, standard_error: 0.001, bound: " << 0.002 * static_cast<double>(p + 1)
        << ", significant: true}\n";
    }
  };
  write(names.size());
  const std::string out = temp_path("puma_band_identified.yaml");
  const std::vector<std::string> args = {"--robot", kRoot + "/robots/puma560.yaml", "--trajectory",
                                         kRoot + "/host_sim/trajectories/ch5_puma_table5_1.yaml", "--filter",
                                         "butterworth5_20hz_333hz", "--theta-bounds", params, "--out", out};
  const CommandRun r = run(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto b = tauguard::robot::load_model_band(out, robot, names.size());
  ASSERT_FALSE(b.theta_is_relative);
  for (std::size_t p = 0; p < names.size(); ++p) EXPECT_NEAR(b.theta_absolute[p], 0.002 * static_cast<double>(p + 1), 1e-9);
  std::ifstream written(out);
  const std::string text((std::istreambuf_iterator<char>(written)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("the bounds of tauguard-identify's relative_weight_elimination fit (commanded torque)"),
            std::string::npos)
      << text;
  // Parameters out of the model's order: exit 2, the entry named.
  write(2);
  const CommandRun bad = run(args);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(params + ": base_parameters[2].name: '" + names[3] + "', expected '" + names[2] + "'"),
            std::string::npos)
      << bad.err;
}

TEST(BandCommand, BadInputExits2NamingIt) {
  const std::string robot = kRoot + "/robots/lwr4.yaml";
  const std::string tr = kRoot + "/host_sim/trajectories/ch3_lwr_trajectory1.yaml";
  struct Bad {
    std::vector<std::string> args;
    std::string text;
  };
  const std::vector<Bad> cases = {
      {{"--robot", robot, "--trajectory", "no/such.yaml"}, "--trajectory: no/such.yaml: no such file"},
      {{"--robot", robot, "--trajectory", tr, "--filter", "chebyshev3"}, "--filter: unknown filter 'chebyshev3'"},
      {{"--robot", robot, "--trajectory", tr, "--noise-sigma", "-1e-5"}, "--noise-sigma: must be >= 0, got -1e-5"},
      {{"--robot", robot, "--trajectory", tr, "--encoder-counts", "x"}, "--encoder-counts: 'x' is not a finite number"},
      {{"--robot", robot, "--trajectory", tr, "--b-d", "1,2"}, "--b-d: 2 values given; expected 1 or 7"},
      {{"--robot", "no/robot.yaml", "--trajectory", tr}, "--robot: no/robot.yaml: no such file"},
      {{"--robot", robot}, "--trajectory: at least one is required"},
      {{"--robot", robot, "--trajectory", tr, "--theta-relative", "0.1", "--theta-bounds", "x.yaml"},
       "give one of them"},
  };
  for (const Bad& c : cases) {
    const CommandRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.text;
    EXPECT_NE(r.err.find(c.text), std::string::npos) << r.err;
  }
}

TEST(BandFilters, CatalogueIsTheShippedList) {
  // TAUGUARD_FILTERS_SPEC: codegen/CMakeLists.txt's list, "name order cutoff rate|...".
  std::vector<std::string> specs;
  std::stringstream ss(TAUGUARD_FILTERS_SPEC);
  for (std::string item; std::getline(ss, item, '|');) specs.push_back(item);
  const auto& filters = band::shipped_filters();
  ASSERT_EQ(filters.size(), specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    std::istringstream in(specs[i]);
    std::string name;
    int order = 0;
    double cutoff = 0, rate = 0;
    in >> name >> order >> cutoff >> rate;
    EXPECT_EQ(filters[i].name, name);
    EXPECT_EQ(filters[i].order, order);
    EXPECT_EQ(filters[i].cutoff_hz, cutoff);
    EXPECT_EQ(filters[i].rate_hz, rate);
    const auto fresh = tauguard::codegen::filters::butterworth_design(order, cutoff, rate);
    ASSERT_EQ(filters[i].design->sections, fresh.sections) << name;
    for (int s = 0; s < fresh.sections; ++s) {
      EXPECT_EQ(filters[i].design->section[s].a1, fresh.section[s].a1) << name;
      EXPECT_EQ(filters[i].design->section[s].b0, fresh.section[s].b0) << name;
    }
  }
}

TEST(BandCommand, Help) {
  const CommandRun r = run({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: tauguard-band --robot FILE --trajectory FILE"), std::string::npos);
}

}  // namespace
