// One classic CAN frame as every layer above the controller sees it: an 11-bit identifier,
// up to 8 data bytes, and the reception time stamp the backend attaches. Error frames
// (reported by the controller or the kernel, never sent by a node) carry no data: their
// `error` bits say what the controller saw.
#pragma once

#include <cstdint>

namespace tauguard::hal::can {

inline constexpr std::uint16_t kMaxStandardId = 0x7FF;  // 11-bit identifiers only
inline constexpr int kMaxDataBytes = 8;                 // classic CAN

// What an error frame reports (a backend maps its controller's or kernel's bits to these).
enum CanErrorBits : std::uint32_t {
  kCanErrorBus = 1u << 0,         // bit, stuff, form or ACK error seen on the bus
  kCanErrorPassive = 1u << 1,     // the controller went error-passive
  kCanErrorBusOff = 1u << 2,      // the controller went bus-off
  kCanErrorRxOverflow = 1u << 3,  // frames were lost in a receive queue
  kCanErrorOther = 1u << 4,       // anything else the backend cannot name
};

struct CanFrame {
  std::uint16_t id = 0;   // 11-bit identifier
  std::uint8_t dlc = 0;   // data length, 0..8
  std::uint8_t data[kMaxDataBytes] = {};
  std::uint32_t error = 0;         // non-zero: an error frame (CanErrorBits), not data
  std::uint64_t timestamp_us = 0;  // reception time, microseconds of the receiver's clock
};

}  // namespace tauguard::hal::can
