// ARM semihosting: the target asks the debugger (here QEMU, with
// -semihosting-config enable=on,target=native) to do file I/O on the host. The replay image
// reads its inputs and writes its outputs this way (docs/mcu.md says why not the UART).
// Operation numbers and parameter blocks: Arm "Semihosting for AArch32 and AArch64",
// version 2 (SYS_OPEN 0x01, SYS_CLOSE 0x02, SYS_WRITE0 0x04, SYS_WRITE 0x05, SYS_READ 0x06,
// SYS_GET_CMDLINE 0x15, SYS_EXIT_EXTENDED 0x20). On M-profile the call is BKPT 0xAB.
// Not firmware: a debug channel of the test bench, so it lives in hal/, never in firmware/.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tauguard::hal::semihosting {

enum class OpenMode : std::uint32_t { kReadBinary = 1, kWriteBinary = 5 };  // "rb", "wb"

// A host file handle, or -1.
int open(const char* path, OpenMode mode);
void close(int handle);
// Bytes transferred (less than `size` only at the end of the file or on an error).
std::size_t read(int handle, void* buffer, std::size_t size);
std::size_t write(int handle, const void* buffer, std::size_t size);
// Writes a NUL-terminated string to the debugger's console (QEMU: its stderr/stdout).
void write_console(const char* text);
// The command line QEMU was given (-semihosting-config arg=...), NUL-terminated into
// buffer; false if it does not fit or there is none.
bool command_line(char* buffer, std::size_t size);
// Ends the emulation; QEMU exits with `code`.
[[noreturn]] void exit(int code);

}  // namespace tauguard::hal::semihosting
