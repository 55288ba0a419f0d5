#include "tauguard/formats/log/log_writer.hpp"

#include <charconv>
#include <stdexcept>

namespace tauguard::calibration {
namespace {

constexpr std::size_t kBufferBytes = 1 << 16;
constexpr std::size_t kMaxNumberChars = 32;  // the longest shortest-round-trip double is 24

}  // namespace

LogWriter::LogWriter(const std::string& path, const LogHeader& header)
    : path_(path), dof_(header.dof), has_tau_s_(header.has_tau_s), buffer_(kBufferBytes) {
  if (header.dof < 1) throw std::invalid_argument("log " + path + ": a log needs at least one joint");
  if (!(header.control_period_s > 0)) throw std::invalid_argument("log " + path + ": the control period must be > 0");
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw std::runtime_error("cannot create the log " + path);
  std::string head = std::string("# ") + kLogFormat + "\n# robot: " + header.robot + "\n# control_period_s: ";
  char num[kMaxNumberChars];
  head.append(num, std::to_chars(num, num + sizeof num, header.control_period_s).ptr);
  head += "\n";
  for (const auto& [k, v] : header.metadata) head += "# " + k + ": " + v + "\n";
  const auto columns = log_columns(header.dof, header.has_tau_s);
  for (std::size_t i = 0; i < columns.size(); ++i) head += (i ? "," : "") + columns[i];
  head += "\n";
  if (std::fwrite(head.data(), 1, head.size(), file_) != head.size()) failed_ = true;
}

LogWriter::~LogWriter() {
  if (file_ != nullptr) {
    flush_buffer();
    std::fclose(file_);
  }
}

void LogWriter::put(double v) {
  const auto r = std::to_chars(buffer_.data() + used_, buffer_.data() + used_ + kMaxNumberChars, v);
  used_ = static_cast<std::size_t>(r.ptr - buffer_.data());
}

void LogWriter::row(double t, const double* q, const double* tau_m, const double* tau_s) {
  // Room for the whole row, so the number formatting never checks the end of the buffer.
  const std::size_t need = static_cast<std::size_t>(1 + dof_ * (has_tau_s_ ? 3 : 2)) * (kMaxNumberChars + 1);
  if (buffer_.size() - used_ < need) {
    flush_buffer();
    if (buffer_.size() < need) buffer_.resize(need);
  }
  put(t);
  const auto series = [&](const double* x) {
    for (int j = 0; j < dof_; ++j) {
      buffer_[used_++] = ',';
      put(x[j]);
    }
  };
  series(q);
  series(tau_m);
  if (has_tau_s_) series(tau_s);
  buffer_[used_++] = '\n';
}

void LogWriter::flush_buffer() {
  if (used_ > 0 && std::fwrite(buffer_.data(), 1, used_, file_) != used_) failed_ = true;
  used_ = 0;
}

void LogWriter::close() {
  if (file_ == nullptr) return;
  flush_buffer();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !closed) throw std::runtime_error("writing the log " + path_ + " failed");
}

}  // namespace tauguard::calibration
