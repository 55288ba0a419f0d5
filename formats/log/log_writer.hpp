// Writing a tauguard-log-1 file, one row per control cycle. Rows are formatted with
// std::to_chars (the shortest text that reads back to the same double, so a log round-trips
// exactly) into a private buffer that is written out in large blocks: the per-cycle cost
// is the formatting alone, and a writer that does not exist costs nothing.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "tauguard/formats/log/log_format.hpp"

namespace tauguard::calibration {

class LogWriter {
 public:
  // Creates (truncates) path and writes the header; throws std::runtime_error if it cannot.
  LogWriter(const std::string& path, const LogHeader& header);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // One cycle: dof values each; tau_s is read only when the header has_tau_s.
  void row(double t, const double* q, const double* tau_m, const double* tau_s);
  // Writes what is buffered and closes; throws std::runtime_error on a failed write.
  void close();

 private:
  void put(double v);
  void flush_buffer();

  std::string path_;
  std::FILE* file_ = nullptr;
  int dof_ = 0;
  bool has_tau_s_ = false;
  bool failed_ = false;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace tauguard::calibration
