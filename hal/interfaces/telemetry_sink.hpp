// Where the cycle loop sends its records (the detector's Output, the bus counters): a
// UART stream on a board, a CSV log or a ring buffer on a host. publish() never blocks the
// cycle: a sink that cannot take a record now drops it and returns false, and the caller
// counts the drop, so telemetry can never delay the safe output.
#pragma once

#include <concepts>

namespace tauguard::hal {

template <class T, class Record>
concept TelemetrySink = requires(T& sink, const Record& record) {
  { sink.publish(record) } -> std::same_as<bool>;  // false: dropped
};

}  // namespace tauguard::hal
