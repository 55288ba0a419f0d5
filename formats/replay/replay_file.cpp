#include "tauguard/formats/replay/replay_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace tauguard::replay {
namespace {

std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void dump(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

OutputFile read_outputs(const std::string& path) {
  const std::vector<std::uint8_t> bytes = slurp(path);
  OutputFile file;
  file.path = path;
  if (bytes.size() < kOutputHeaderBytes || !decode_header(kOutputMagic, bytes.data(), true, file.header)) {
    throw std::runtime_error(path + ": not a replay output file of this build (magic, version or layout differ)");
  }
  const std::size_t records = (bytes.size() - kOutputHeaderBytes) / kOutputRecordBytes;
  if ((bytes.size() - kOutputHeaderBytes) % kOutputRecordBytes != 0) {
    throw std::runtime_error(path + ": ends inside a record (" + std::to_string(records) + " whole records)");
  }
  file.outputs.resize(records);
  file.ticks.resize(records);
  for (std::size_t k = 0; k < records; ++k) {
    decode(bytes.data() + kOutputHeaderBytes + k * kOutputRecordBytes, file.outputs[k], file.ticks[k]);
  }
  return file;
}

void write_outputs(const std::string& path, const Header& header, const std::vector<OutputT>& outputs,
                   const std::vector<StepTicks>& ticks) {
  std::vector<std::uint8_t> bytes(kOutputHeaderBytes + outputs.size() * kOutputRecordBytes);
  encode_header(kOutputMagic, header, true, bytes.data());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    encode(outputs[k], k < ticks.size() ? ticks[k] : StepTicks{}, bytes.data() + kOutputHeaderBytes + k * kOutputRecordBytes);
  }
  dump(path, bytes);
}

void write_inputs(const std::string& path, const ConfigT& config, const std::vector<InputT>& inputs) {
  std::vector<std::uint8_t> bytes(kInputHeaderBytes + sizeof(ConfigT) + inputs.size() * kInputBytes);
  encode_header(kInputMagic, make_header(static_cast<std::uint32_t>(inputs.size())), false, bytes.data());
  // The Config's object bytes, as the image reads them (replay_format.hpp).
  std::memcpy(bytes.data() + kInputHeaderBytes, &config, sizeof(ConfigT));
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    encode(inputs[k], bytes.data() + kInputHeaderBytes + sizeof(ConfigT) + k * kInputBytes);
  }
  dump(path, bytes);
}

}  // namespace tauguard::replay
