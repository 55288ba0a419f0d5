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
  OutputFile file;
  file.path = path;
  file.bytes = slurp(path);
  const std::uint32_t joints = peek_joints(kOutputMagic, file.bytes.data(), file.bytes.size());
  if (joints == 0 || joints > static_cast<std::uint32_t>(kMaxJoints)) {
    throw std::runtime_error(path + ": not a replay output file of this build (magic or version differ)");
  }
  file.joints = static_cast<int>(joints);
  with_joints(file.joints, [&]<int N>() {
    using L = Layout<N>;
    const std::vector<std::uint8_t>& bytes = file.bytes;
    if (bytes.size() < kOutputHeaderBytes || !decode_header<N>(kOutputMagic, bytes.data(), true, file.header)) {
      throw std::runtime_error(path + ": not a replay output file of this build (magic, version or layout differ)");
    }
    file.header_bytes = kOutputHeaderBytes;
    file.record_bytes = L::kOutputRecordBytes;
    const std::size_t records = (bytes.size() - kOutputHeaderBytes) / L::kOutputRecordBytes;
    if ((bytes.size() - kOutputHeaderBytes) % L::kOutputRecordBytes != 0) {
      throw std::runtime_error(path + ": ends inside a record (" + std::to_string(records) + " whole records)");
    }
    file.ticks.resize(records);
    typename L::OutputT out{};
    for (std::size_t k = 0; k < records; ++k) {
      decode(bytes.data() + kOutputHeaderBytes + k * L::kOutputRecordBytes, out, file.ticks[k]);
    }
  });
  return file;
}

std::vector<FieldValue> OutputFile::fields(std::size_t k) const {
  if (k >= records()) throw std::runtime_error(path + ": no record " + std::to_string(k));
  return with_joints(joints, [&]<int N>() {
    typename Layout<N>::OutputT out{};
    StepTicks t;
    decode(bytes.data() + header_bytes + k * record_bytes, out, t);
    return flatten(out);
  });
}

void write_output_bytes(const std::string& path, const OutputFile& f) { dump(path, f.bytes); }

template <int N>
void write_outputs(const std::string& path, const Header& header, const std::vector<detector::Output<Arith, N>>& outputs,
                   const std::vector<StepTicks>& ticks) {
  using L = Layout<N>;
  std::vector<std::uint8_t> bytes(kOutputHeaderBytes + outputs.size() * L::kOutputRecordBytes);
  encode_header(kOutputMagic, header, true, bytes.data());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    encode(outputs[k], k < ticks.size() ? ticks[k] : StepTicks{}, bytes.data() + kOutputHeaderBytes + k * L::kOutputRecordBytes);
  }
  dump(path, bytes);
}

template <int N>
void write_inputs(const std::string& path, const detector::Config<Arith, N>& config,
                  const std::vector<detector::Input<Arith, N>>& inputs) {
  using L = Layout<N>;
  using ConfigT = typename L::ConfigT;
  std::vector<std::uint8_t> bytes(kInputHeaderBytes + sizeof(ConfigT) + inputs.size() * L::kInputBytes);
  encode_header(kInputMagic, make_header<N>(static_cast<std::uint32_t>(inputs.size())), false, bytes.data());
  // The Config's object bytes, as the image reads them (replay_format.hpp).
  std::memcpy(bytes.data() + kInputHeaderBytes, &config, sizeof(ConfigT));
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    encode(inputs[k], bytes.data() + kInputHeaderBytes + sizeof(ConfigT) + k * L::kInputBytes);
  }
  dump(path, bytes);
}

#define TAUGUARD_REPLAY_FILES(n)                                                                                   \
  template void write_outputs<n>(const std::string&, const Header&, const std::vector<detector::Output<Arith, n>>&, \
                                 const std::vector<StepTicks>&);                                                  \
  template void write_inputs<n>(const std::string&, const detector::Config<Arith, n>&,                            \
                                const std::vector<detector::Input<Arith, n>>&);
TAUGUARD_JOINT_COUNTS(TAUGUARD_REPLAY_FILES)
#undef TAUGUARD_REPLAY_FILES

}  // namespace tauguard::replay
