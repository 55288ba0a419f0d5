// The fault codes of the CAN receiver (cycle_receiver.hpp), passed to the detector as
// Input::hal_fault (docs/can-protocol.md, "Fault codes"). A code is a set of class bits
// (low 16 bits) plus the joints concerned (bit 16 + joint); 0 means every check passed.
#pragma once

#include <cstdint>

namespace tauguard::hal::can {

enum ReceiverFault : std::uint32_t {
  kCanFaultCrc = 1u << 0,           // CRC mismatch: corruption, masquerade, addressing
  kCanFaultSequence = 1u << 1,      // counter is not this cycle's: old or out-of-order frame
  kCanFaultDuplicate = 1u << 2,     // a second frame for one slot in a cycle: repetition, insertion
  kCanFaultTimeout = 1u << 3,       // a joint frame missing at the cycle's deadline: loss
  kCanFaultLate = 1u << 4,          // received after the deadline (time stamp): delay
  kCanFaultUnexpectedId = 1u << 5,  // an identifier this receiver does not expect: insertion, addressing
  kCanFaultLength = 1u << 6,        // DLC is not 8
  kCanFaultModuleStatus = 1u << 7,  // the module reports a fault (or a reserved status bit)
  kCanFaultBusError = 1u << 8,      // an error frame: bus error, error passive, bus-off, overflow
  kCanFaultNoCycle = 1u << 9,       // end_cycle() without begin_cycle(): the cycle schedule broke
};
inline constexpr int kNumReceiverFaults = 10;
inline constexpr std::uint32_t kFaultClassMask = 0xFFFFu;
inline constexpr int kFaultJointShift = 16;

constexpr std::uint32_t joint_fault_bit(int joint) { return 1u << (kFaultJointShift + joint); }

// A short name for each class bit (index = bit number), for logs and reports.
constexpr const char* receiver_fault_name(int bit) {
  constexpr const char* kNames[kNumReceiverFaults] = {"crc",           "sequence", "duplicate", "timeout",
                                                      "late",          "unexpected-id", "length", "module-status",
                                                      "bus-error",     "no-cycle"};
  return (bit >= 0 && bit < kNumReceiverFaults) ? kNames[bit] : "unknown";
}

}  // namespace tauguard::hal::can
