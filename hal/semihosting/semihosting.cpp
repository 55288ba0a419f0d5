// The semihosting calls of semihosting.hpp. Each operation passes r0 = operation number and
// r1 = address of its parameter block (or the parameter itself) and returns in r0.
#include "tauguard/hal/semihosting/semihosting.hpp"

namespace tauguard::hal::semihosting {
namespace {

enum Op : std::uint32_t {
  kSysOpen = 0x01,
  kSysClose = 0x02,
  kSysWrite0 = 0x04,
  kSysWrite = 0x05,
  kSysRead = 0x06,
  kSysGetCmdline = 0x15,
  kSysExitExtended = 0x20,
};
// SYS_EXIT's reason for a normal application exit (ADP_Stopped_ApplicationExit).
constexpr std::uint32_t kApplicationExit = 0x20026;

std::uint32_t call(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  // "memory": the host reads and writes the parameter block and the buffers it names.
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

std::uint32_t word(const void* p) { return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(p)); }

std::size_t length(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

}  // namespace

int open(const char* path, OpenMode mode) {
  const std::uint32_t block[3] = {word(path), static_cast<std::uint32_t>(mode), static_cast<std::uint32_t>(length(path))};
  return static_cast<int>(call(kSysOpen, block));
}

void close(int handle) {
  const std::uint32_t block[1] = {static_cast<std::uint32_t>(handle)};
  call(kSysClose, block);
}

// SYS_READ and SYS_WRITE return the number of bytes *not* transferred.
std::size_t read(int handle, void* buffer, std::size_t size) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle), word(buffer), static_cast<std::uint32_t>(size)};
  const std::uint32_t left = call(kSysRead, block);
  return left > size ? 0 : size - left;
}

std::size_t write(int handle, const void* buffer, std::size_t size) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle), word(buffer), static_cast<std::uint32_t>(size)};
  const std::uint32_t left = call(kSysWrite, block);
  return left > size ? 0 : size - left;
}

void write_console(const char* text) { call(kSysWrite0, text); }

bool command_line(char* buffer, std::size_t size) {
  if (size == 0) return false;
  // In: buffer and its size; out: the same block with the length written.
  std::uint32_t block[2] = {word(buffer), static_cast<std::uint32_t>(size)};
  if (call(kSysGetCmdline, block) != 0) return false;
  buffer[block[1] < size ? block[1] : size - 1] = '\0';
  return true;
}

void exit(int code) {
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(code)};
  call(kSysExitExtended, block);
  for (;;) {
  }
}

}  // namespace tauguard::hal::semihosting
