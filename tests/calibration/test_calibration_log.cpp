// The tauguard-log-1 format: a written log reads back exactly, and every kind of bad log is
// rejected with a message naming the file, the line and, where it applies, the column and
// the value.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/formats/log/log_writer.hpp"
#include "support/test_files.hpp"

namespace tauguard::calibration {
namespace {

LogReadOptions options(int min_rows, const std::string& robot = "", double tolerance = 0.1) {
  LogReadOptions o;
  o.robot = robot;
  o.period_tolerance = tolerance;
  o.min_rows = min_rows;
  return o;
}

std::string temp_path(const std::string& name) { return tauguard::test::output_path("calibration_log", name); }

std::string write_text(const std::string& name, const std::string& text) {
  const std::string p = temp_path(name);
  std::ofstream(p) << text;
  return p;
}

TEST(CalibrationLog, WrittenLogReadsBackExactly) {
  for (const bool sensors : {true, false}) {
    LogHeader h;
    h.robot = "lwr4";
    h.control_period_s = 0.003;
    h.dof = 3;
    h.has_tau_s = sensors;
    h.metadata = {{"source", "a test"}, {"observer_gain", "20,20,20"}};
    const std::string path = temp_path(sensors ? "roundtrip_s.csv" : "roundtrip.csv");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-3, 3);
    std::vector<double> q, tm, ts;
    {
      LogWriter w(path, h);
      for (int k = 0; k < 150; ++k) {
        double a[3], b[3], c[3];
        for (int j = 0; j < 3; ++j) {
          // Values of every magnitude, to exercise the shortest round-trip formatting.
          a[j] = u(rng) * std::pow(10.0, (k % 7) - 3);
          b[j] = u(rng) * 1e3;
          c[j] = k == 5 ? std::numeric_limits<double>::denorm_min() : u(rng) / 3;
          q.push_back(a[j]);
          tm.push_back(b[j]);
          ts.push_back(c[j]);
        }
        w.row(k * h.control_period_s, a, b, c);
      }
      w.close();
    }
    const Log log = read_log(path, options(150, "lwr4", 1e-6));
    EXPECT_EQ(log.header.robot, "lwr4");
    EXPECT_EQ(log.header.control_period_s, 0.003);
    EXPECT_EQ(log.header.dof, 3);
    EXPECT_EQ(log.header.has_tau_s, sensors);
    EXPECT_EQ(log.header.meta("source"), "a test");
    EXPECT_EQ(log.header.meta("observer_gain"), "20,20,20");
    ASSERT_EQ(log.rows(), 150);
    for (int k = 0; k < 150; ++k) EXPECT_EQ(log.t[static_cast<std::size_t>(k)], k * 0.003);
    EXPECT_EQ(log.q, q);
    EXPECT_EQ(log.tau_m, tm);
    if (sensors) EXPECT_EQ(log.tau_s, ts);
    else EXPECT_TRUE(log.tau_s.empty());
  }
}

// A good two-joint log with a sensor-free header, rows from the given text.
std::string log_text(const std::string& columns, const std::string& rows, const std::string& robot = "puma560") {
  return "# tauguard-log-1\n# robot: " + robot + "\n# control_period_s: 0.001\n" + columns + "\n" + rows;
}

std::string good_rows(int n) {
  std::string s;
  for (int k = 0; k < n; ++k) s += std::to_string(k * 0.001) + ",0.1,0.2,1,2\n";
  return s;
}

// The error read_log gives for the text, which must fail.
std::string error_of(const std::string& name, const std::string& text, LogReadOptions o = options(3)) {
  const std::string p = write_text(name, text);
  try {
    read_log(p, o);
  } catch (const LogError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(p + ":", 0), 0u) << m;  // starts with the file's name
    return m;
  }
  ADD_FAILURE() << name << ": read_log accepted a bad log";
  return {};
}

TEST(CalibrationLog, BadLogsNameFileLineColumnAndValue) {
  const std::string cols = "t,q1,q2,tau_m1,tau_m2";
  EXPECT_NE(error_of("fmt.csv", "# tauguard-log-0\n" + cols + "\n").find(":1: expected the format line"), std::string::npos);
  // Columns: a missing one, a wrong one, an extra one.
  {
    const std::string m = error_of("missing.csv", log_text("t,q1,q2,q3,tau_m1,tau_m2", good_rows(3)));
    EXPECT_NE(m.find(":4: column 7: missing column 'tau_m3'"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("wrong.csv", log_text("t,q1,q2,tau_m1,torque2", good_rows(3)));
    EXPECT_NE(m.find(":4: column 5: expected 'tau_m2', got 'torque2'"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("extra.csv", log_text("t,q1,q2,tau_m1,tau_m2,tau_s1,tau_s2,x", good_rows(3)));
    EXPECT_NE(m.find("column 8: unexpected column 'x'"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("not_t.csv", log_text("time,q1,q2,tau_m1,tau_m2", good_rows(3)));
    EXPECT_NE(m.find(":4: column 1: expected 't', got 'time'"), std::string::npos) << m;
  }
  // Values: NaN, infinity, not a number, a short row. The data start on line 5.
  {
    const std::string m = error_of("nan.csv", log_text(cols, good_rows(2) + "0.002,0.1,nan,1,2\n"));
    EXPECT_NE(m.find(":7: column 3 (q2): value 'nan' is not finite"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("inf.csv", log_text(cols, good_rows(1) + "0.001,0.1,0.2,-inf,2\n" + good_rows(3)));
    EXPECT_NE(m.find(":6: column 4 (tau_m1): value '-inf' is not finite"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("text.csv", log_text(cols, good_rows(1) + "0.001,0.1,0.2,1,2x\n"));
    EXPECT_NE(m.find(":6: column 5 (tau_m2): value '2x' is not a number"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("short.csv", log_text(cols, good_rows(1) + "0.001,0.1,0.2,1\n"));
    EXPECT_NE(m.find(":6: 4 values, expected 5"), std::string::npos) << m;
  }
  // Time: going back, and a gap (a step of 3 periods).
  {
    const std::string m = error_of("back.csv", log_text(cols, good_rows(3) + "0.001,0.1,0.2,1,2\n"));
    EXPECT_NE(m.find(":8: column 1 (t): value '0.001' is not after the previous time"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("gap.csv", log_text(cols, good_rows(3) + "0.005,0.1,0.2,1,2\n"));
    EXPECT_NE(m.find(":8: column 1 (t): value '0.005': a step of 0.003 s"), std::string::npos) << m;
    EXPECT_NE(m.find("a gap in the log"), std::string::npos) << m;
  }
  // Too few rows; another robot than the one asked for; a header without the period.
  {
    const std::string m = error_of("few.csv", log_text(cols, good_rows(3)), options(100));
    EXPECT_NE(m.find(":7: 3 data rows, at least 100 are needed"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("robot.csv", log_text(cols, good_rows(3), "lwr4"), options(3, "puma560"));
    EXPECT_NE(m.find(":2: robot: value 'lwr4' is not the robot asked for, 'puma560'"), std::string::npos) << m;
  }
  {
    const std::string m = error_of("noperiod.csv", "# tauguard-log-1\n# robot: puma560\n" + cols + "\n" + good_rows(3));
    EXPECT_NE(m.find(":3: the header has no '# control_period_s: T' line"), std::string::npos) << m;
  }
}

TEST(CalibrationLog, ToleranceAdmitsJitterWithinIt) {
  const std::string p = write_text("jitter.csv", log_text("t,q1,q2,tau_m1,tau_m2", "0,0,0,0,0\n0.00105,0,0,0,0\n0.002,0,0,0,0\n"));
  EXPECT_EQ(read_log(p, options(3, "", 0.1)).rows(), 3);
  EXPECT_THROW(read_log(p, options(3, "", 0.01)), LogError);
}

}  // namespace
}  // namespace tauguard::calibration
