#include "tauguard/hal/socketcan/linux_can_frame.hpp"

#include <cstring>

#include "tauguard/hal/can/protocol.hpp"

namespace tauguard::hal::socketcan {

can_frame to_linux(const can::CanFrame& frame) {
  can_frame k;
  std::memset(&k, 0, sizeof k);
  k.can_id = frame.id & CAN_SFF_MASK;
  k.can_dlc = frame.dlc > CAN_MAX_DLEN ? CAN_MAX_DLEN : frame.dlc;
  std::memcpy(k.data, frame.data, k.can_dlc);
  return k;
}

can_frame error_to_linux(std::uint32_t bits) {
  can_frame k;
  std::memset(&k, 0, sizeof k);
  k.can_id = CAN_ERR_FLAG;
  k.can_dlc = CAN_ERR_DLC;
  if (bits & can::kCanErrorBus) {
    k.can_id |= CAN_ERR_PROT | CAN_ERR_BUSERROR;
  }
  if (bits & can::kCanErrorPassive) {
    k.can_id |= CAN_ERR_CRTL;
    k.data[1] |= CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE;
  }
  if (bits & can::kCanErrorRxOverflow) {
    k.can_id |= CAN_ERR_CRTL;
    k.data[1] |= CAN_ERR_CRTL_RX_OVERFLOW;
  }
  if (bits & can::kCanErrorBusOff) k.can_id |= CAN_ERR_BUSOFF;
  if (bits & can::kCanErrorOther) k.can_id |= CAN_ERR_TRX;
  return k;
}

bool from_linux(const can_frame& in, std::uint64_t timestamp_us, can::CanFrame& out) {
  out = can::CanFrame{};
  out.timestamp_us = timestamp_us;
  if (in.can_id & CAN_ERR_FLAG) {
    const canid_t c = in.can_id;
    std::uint32_t bits = 0;
    if (c & (CAN_ERR_PROT | CAN_ERR_BUSERROR | CAN_ERR_ACK | CAN_ERR_TX_TIMEOUT | CAN_ERR_LOSTARB)) {
      bits |= can::kCanErrorBus;
    }
    if (c & CAN_ERR_CRTL) {
      if (in.data[1] & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) bits |= can::kCanErrorPassive;
      if (in.data[1] & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) bits |= can::kCanErrorRxOverflow;
    }
    if (c & CAN_ERR_BUSOFF) bits |= can::kCanErrorBusOff;
    if (bits == 0) bits = can::kCanErrorOther;
    out.error = bits;
    return true;
  }
  if (in.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) return false;
  out.id = static_cast<std::uint16_t>(in.can_id & CAN_SFF_MASK);
  out.dlc = in.can_dlc > CAN_MAX_DLEN ? CAN_MAX_DLEN : in.can_dlc;
  std::memcpy(out.data, in.data, out.dlc);
  return true;
}

bool filter_accepts(const std::vector<can_filter>& filters, canid_t id) {
  for (const can_filter& f : filters) {
    const bool match = ((id & f.can_mask) == (f.can_id & ~CAN_INV_FILTER & f.can_mask));
    if ((f.can_id & CAN_INV_FILTER) ? !match : match) return true;
  }
  return false;
}

// Masks include CAN_EFF_FLAG and CAN_RTR_FLAG so that extended and remote frames never match.
std::vector<can_filter> coprocessor_filters() {
  // 0x100 = 001 0000 0000 and 0x180 = 001 1000 0000: ignoring bit 7 and the low 4 bits
  // leaves exactly the two joint-frame ranges.
  return {can_filter{can::kIdPositionBase, CAN_EFF_FLAG | CAN_RTR_FLAG | (CAN_SFF_MASK & ~0x08Fu)}};
}

std::vector<can_filter> module_filters() {
  const canid_t mask = CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_SFF_MASK;
  return {can_filter{can::kIdSync, mask}, can_filter{can::kIdStop, mask}};
}

}  // namespace tauguard::hal::socketcan
