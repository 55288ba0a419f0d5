// Where tests write, and the small file helpers the suites share. Tests write under the build
// tree only (<build>/test-output/<suite>/), never into the source tree or /tmp, so that a
// test run leaves the checkout as it found it and two builds do not share files.
#pragma once

#include <string>

namespace tauguard::test {

// <build>/test-output/<suite>/, created.
std::string output_dir(const std::string& suite);
// A file in it.
std::string output_path(const std::string& suite, const std::string& name);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

// A shipped scene's text with its relative paths (robot, trajectory, base, calibration,
// a campaign's scene) made absolute, so that the text can be written anywhere.
std::string scene_text_for_anywhere(const std::string& text, const std::string& scene_dir);

}  // namespace tauguard::test
