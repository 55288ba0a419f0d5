// Host side of the replay files (replay_format.hpp): whole files in memory, checked.
// Throws std::runtime_error naming the file and what is wrong.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tauguard/formats/replay/replay_format.hpp"

namespace tauguard::replay {

struct OutputFile {
  std::string path;
  Header header;
  std::vector<OutputT> outputs;
  std::vector<StepTicks> ticks;  // timer ticks of each step (0 in the host's file)
};

OutputFile read_outputs(const std::string& path);
void write_outputs(const std::string& path, const Header& header, const std::vector<OutputT>& outputs,
                   const std::vector<StepTicks>& ticks);
void write_inputs(const std::string& path, const ConfigT& config, const std::vector<InputT>& inputs);

}  // namespace tauguard::replay
