// A byte-wide serial port (a UART, a USB CDC endpoint, a host pipe in simulation), as the
// firmware's telemetry and console see it. A backend satisfies the concept; code that needs
// a port takes it as a template parameter, so there is no virtual call and no backend header
// in firmware/. Polled: write() waits until the byte is accepted, try_read() does not wait.
#pragma once

#include <concepts>
#include <cstdint>

namespace tauguard::hal {

template <class P>
concept SerialPort = requires(P& port, std::uint8_t byte) {
  { port.write(byte) } -> std::same_as<void>;
  { port.try_read(byte) } -> std::same_as<bool>;  // true: a byte was received into `byte`
};

// Writes a NUL-terminated string.
template <SerialPort P>
void write_text(P& port, const char* text) {
  for (; *text != '\0'; ++text) port.write(static_cast<std::uint8_t>(*text));
}

}  // namespace tauguard::hal
