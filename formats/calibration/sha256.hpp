// SHA-256 (FIPS 180-4) of a file's bytes, hex: the calibration file names the logs it was
// fitted on by their hashes, so a calibration can be traced to (and checked against) its
// data. Computed by OpenSSL's libcrypto (Debian's libssl-dev).
#pragma once

#include <string>
#include <string_view>

namespace tauguard::calibration {

std::string sha256_hex(std::string_view bytes);
std::string sha256_file(const std::string& path);  // throws std::runtime_error if unreadable

}  // namespace tauguard::calibration
