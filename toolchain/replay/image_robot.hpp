// The robot an image is built for: toolchain/mcu's TAUGUARD_MCU_ROBOT (default lwr4) names
// it, and TAUGUARD_MCU_ROBOT_HEADER its generated "<robot>/<robot>_detector.hpp"
// (toolchain/cmake/TauguardRobots.cmake). Everything in the image that depends on the robot
// comes from here: its model binding, its joint count and the replay records' sizes.
#pragma once

#ifndef TAUGUARD_MCU_ROBOT
#define TAUGUARD_MCU_ROBOT lwr4
#define TAUGUARD_MCU_ROBOT_HEADER "lwr4/lwr4_detector.hpp"
#endif
#include TAUGUARD_MCU_ROBOT_HEADER

#include "tauguard/formats/replay/replay_format.hpp"

namespace tauguard::replay {

namespace image_robot = ::tauguard::detector::robots::TAUGUARD_MCU_ROBOT;
template <class A>
using ImageModel = ::tauguard::detector::models::TAUGUARD_MCU_ROBOT::Model<A>;

inline constexpr int kJoints = image_robot::kDof;
using ImageLayout = Layout<kJoints>;
using ConfigT = ImageLayout::ConfigT;
using InputT = ImageLayout::InputT;
using OutputT = ImageLayout::OutputT;
inline constexpr std::size_t kInputBytes = ImageLayout::kInputBytes;
inline constexpr std::size_t kOutputRecordBytes = ImageLayout::kOutputRecordBytes;

}  // namespace tauguard::replay
