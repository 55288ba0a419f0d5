#include "support/test_files.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace tauguard::test {

std::string output_dir(const std::string& suite) {
  const std::filesystem::path dir = std::filesystem::path(TAUGUARD_TEST_OUTPUT_DIR) / suite;
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string output_path(const std::string& suite, const std::string& name) {
  return (std::filesystem::path(output_dir(suite)) / name).string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string scene_text_for_anywhere(const std::string& text, const std::string& scene_dir) {
  // `key: relative/path.yaml` for the keys that name files; the rest of the text as it is.
  static const std::regex kPathKey(R"(((?:^|\n)\s*(?:robot|trajectory|base|calibration|scene):\s*)([^\s#/][^\s#]*\.ya?ml))");
  std::string out;
  std::sregex_iterator it(text.begin(), text.end(), kPathKey), end;
  std::size_t at = 0;
  for (; it != end; ++it) {
    const std::smatch& m = *it;
    out += text.substr(at, static_cast<std::size_t>(m.position(0)) - at) + m[1].str() +
           (std::filesystem::path(scene_dir) / m[2].str()).lexically_normal().string();
    at = static_cast<std::size_t>(m.position(0) + m.length(0));
  }
  return out + text.substr(at);
}

}  // namespace tauguard::test
