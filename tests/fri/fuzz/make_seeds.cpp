// Writes the fuzzer's seed corpus: a plausible measurement datagram and a command reply,
// so that libFuzzer starts past the framing checks (a random 916-byte string essentially
// never has the right datagramId and packetSize).
#include <cstdio>
#include <string>

#include "../fri_test_datagrams.hpp"
#include "tauguard/hal/fri/command_codec.hpp"

int main(int argc, char** argv) {
  using namespace tauguard::fri;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const Measurement m = test::plausible_measurement(100);
  const auto b = test::encoded(m);
  std::uint8_t c[kCommandSize];
  encode_command(mirrored_reply(m, 1), c);
  struct Seed {
    const char* name;
    const std::uint8_t* data;
    std::size_t size;
  };
  const Seed seeds[] = {{"measurement", b.data(), b.size()}, {"command", c, sizeof c}};
  for (const Seed& s : seeds) {
    const std::string path = dir + "/" + s.name;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    const bool ok = f != nullptr && std::fwrite(s.data, 1, s.size, f) == s.size;
    if (f != nullptr && std::fclose(f) != 0) return 1;
    if (!ok) {
      std::fprintf(stderr, "make_seeds: cannot write %s\n", path.c_str());
      return 1;
    }
  }
  return 0;
}
