// The frame path shared by the SocketCAN backend and the in-process bus: conversion between
// CanFrame and the kernel's struct can_frame (including error frames), and the kernel's
// receive-filter rule. The in-process bus (hal/inprocess_can/) carries kernel frames and
// filters them with this same code, so everything above the socket is exercised in
// simulation exactly as on a real bus.
#pragma once

#include <linux/can.h>
#include <linux/can/error.h>

#include <cstdint>
#include <vector>

#include "tauguard/hal/can/can_frame.hpp"

namespace tauguard::hal::socketcan {

// A data frame in the kernel's layout (standard 11-bit identifier, DLC clamped to 8).
can_frame to_linux(const can::CanFrame& frame);
// An error frame (CAN_ERR_FLAG set) with the kernel's class bits for our error bits.
can_frame error_to_linux(std::uint32_t can_error_bits);

// The kernel frame as a CanFrame stamped with `timestamp_us`. Returns false for frames
// the protocol has no use for (extended identifiers, remote requests): the caller drops
// them (the receive filters normally keep them out).
bool from_linux(const can_frame& in, std::uint64_t timestamp_us, can::CanFrame& out);

// The kernel's CAN_RAW_FILTER rule for data frames: accepted if any filter matches,
// (id & mask) == (filter.can_id & mask), or does not match when CAN_INV_FILTER is set;
// no filter at all accepts nothing, as after setsockopt with an empty list.
bool filter_accepts(const std::vector<can_filter>& filters, canid_t id);
// Error frames pass by the error mask (CAN_RAW_ERR_FILTER) instead of the filters.
inline bool error_mask_accepts(can_err_mask_t mask, canid_t id) { return (id & mask & CAN_ERR_MASK) != 0; }

// Receive filters of the two node roles of the joint-module protocol (11-bit data frames only).
std::vector<can_filter> coprocessor_filters();  // every joint frame, 0x100-0x10F and 0x180-0x18F
std::vector<can_filter> module_filters();       // sync and stop

}  // namespace tauguard::hal::socketcan
