// The replay image: a robot's fixed-point detector (the LWR's unless toolchain/mcu is told
// another, image_robot.hpp; the same firmware/detector sources and generated model as
// host_sim's) stepped over a recorded input stream that it reads from the host by
// semihosting, writing every cycle's Output and the timer ticks of that step back.
// Run by toolchain/mcu/run-qemu.sh (and replay-compare.sh, which checks it bit-exact):
//   qemu-system-arm -M <board> -kernel tauguard-replay.elf
//     -semihosting-config enable=on,target=native,arg=replay,arg=IN.tgin,arg=OUT.tgout
// Exit codes (QEMU's own, through SYS_EXIT_EXTENDED): 0 done, 2 bad command line, 3 a file
// would not open, 4 not this build's format or layout, 5 short input, 6 short write,
// 7 an unexpected exception, 8 (calibrated image) the recording's Config is not the one in
// flash.
//
// Built with TAUGUARD_REPLAY_CALIBRATED (tauguard-replay-calibrated), the configuration is
// not received but compiled in (replay/calibrated_config.hpp, in flash); the recording's is
// only compared with it, byte for byte.
#include <cstdint>

#include "tauguard/firmware/detector/detector.hpp"
#include "tauguard/hal/mps2/board.hpp"
#include "tauguard/hal/mps2/cmsdk_timer.hpp"
#include "tauguard/hal/mps2/cmsdk_uart.hpp"
#include "tauguard/toolchain/replay/image_robot.hpp"
#include "tauguard/toolchain/replay/step_timed.hpp"
#if TAUGUARD_REPLAY_CALIBRATED
#include "tauguard/toolchain/replay/calibrated_config.hpp"
#endif
#include "tauguard/hal/semihosting/semihosting.hpp"
#include "tauguard/toolchain/mcu/startup/startup.hpp"

namespace {

namespace sh = tauguard::hal::semihosting;
namespace mps2 = tauguard::hal::mps2;
namespace rp = tauguard::replay;

enum Exit : int {
  kDone = 0,
  kBadCommandLine = 2,
  kOpenFailed = 3,
  kBadFormat = 4,
  kShortRead = 5,
  kShortWrite = 6,
  kFault = 7,
  kOtherConfig = 8
};

// All state is static: the configuration as received, the detector referring to it
// (constant-initialised: constinit fails the build if a constructor would have to run), and
// the I/O batches (a semihosting call per batch, not per cycle, keeps QEMU's trap cost low).
#if TAUGUARD_REPLAY_CALIBRATED
constinit tauguard::replay::ImageDetector g_detector(rp::kCalibratedConfig);
#else
rp::ConfigT g_config;
constinit tauguard::replay::ImageDetector g_detector(g_config);
#endif
constexpr int kBatch = 64;
std::uint8_t g_header[rp::kOutputHeaderBytes];
std::uint8_t g_inputs[kBatch * rp::kInputBytes];
std::uint8_t g_outputs[kBatch * rp::kOutputRecordBytes];
char g_command_line[512];

mps2::CmsdkUart g_uart(mps2::kUart0Base);
mps2::CmsdkTimer g_timer(mps2::kTimer0Base);

// The UART carries the human-readable log; semihosting carries the data.
void say(const char* text) { tauguard::hal::write_text(g_uart, text); }

void say_number(std::uint32_t n) {
  char digits[11];
  int i = 0;
  do {
    digits[i++] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n != 0);
  while (i > 0) g_uart.write(static_cast<std::uint8_t>(digits[--i]));
}

[[noreturn]] void fail(Exit code, const char* why) {
  say("tauguard-replay: ");
  say(why);
  say("\n");
  sh::exit(code);
}

// "replay IN OUT": splits the command line in place; false unless it has three words.
bool split_arguments(char* line, const char* (&words)[3]) {
  int n = 0;
  for (char* p = line; *p != '\0';) {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    if (n == 3) return false;
    words[n++] = p;
    while (*p != '\0' && *p != ' ') ++p;
  }
  return n == 3;
}

// The stack's high-water mark, measured: main paints the unused stack below its own frame
// with a pattern, and what is no longer the pattern at the end has been used. A measurement
// over the replayed inputs, not a bound (docs/mcu.md).
constexpr std::uint32_t kStackPaint = 0x5AC3A55Au;

void paint_stack() {
  auto* p = reinterpret_cast<volatile std::uint32_t*>(&__stack_limit__);
  // 256 bytes below this frame: room for the calls this function makes.
  auto* const end = reinterpret_cast<volatile std::uint32_t*>(__builtin_frame_address(0)) - 64;
  for (; p < end; ++p) *p = kStackPaint;
}

std::uint32_t stack_used() {
  auto* p = reinterpret_cast<const volatile std::uint32_t*>(&__stack_limit__);
  auto* const top = reinterpret_cast<const volatile std::uint32_t*>(&__stack_top__);
  while (p < top && *p == kStackPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(top) - reinterpret_cast<std::uintptr_t>(p));
}

bool read_exact(int fd, void* buffer, std::size_t size) { return sh::read(fd, buffer, size) == size; }

}  // namespace

extern "C" [[noreturn]] void tauguard_on_exit(int code) { sh::exit(code); }

extern "C" [[noreturn]] void tauguard_on_fault(unsigned exception_number) {
  say("tauguard-replay: unexpected exception ");
  say_number(exception_number);
  say("\n");
  sh::exit(kFault);
}

int main() {
  paint_stack();
  g_uart.init(115200);
  g_timer.start();

  const char* args[3] = {};
  if (!sh::command_line(g_command_line, sizeof g_command_line) || !split_arguments(g_command_line, args)) {
    fail(kBadCommandLine, "expected the semihosting arguments: replay IN.tgin OUT.tgout");
  }
  const int in = sh::open(args[1], sh::OpenMode::kReadBinary);
  if (in < 0) fail(kOpenFailed, "cannot open the input file");
  const int out = sh::open(args[2], sh::OpenMode::kWriteBinary);
  if (out < 0) fail(kOpenFailed, "cannot open the output file");

  rp::Header header;
  if (!read_exact(in, g_header, rp::kInputHeaderBytes) || !rp::decode_header<rp::kJoints>(rp::kInputMagic, g_header, false, header)) {
    fail(kBadFormat, "the input file is not a replay input of this build (magic, version, joint count or Config layout differ)");
  }
  // The Config's object bytes (replay_format.hpp: same layout on both ABIs, checked above).
#if TAUGUARD_REPLAY_CALIBRATED
  // Compared with the flashed one in pieces, through the input batch buffer (no second
  // Config in RAM).
  {
    const auto* flashed = reinterpret_cast<const std::uint8_t*>(&rp::kCalibratedConfig);
    bool same = true;
    for (std::size_t at = 0; at < sizeof rp::kCalibratedConfig;) {
      const std::size_t n = sizeof rp::kCalibratedConfig - at < sizeof g_inputs ? sizeof rp::kCalibratedConfig - at
                                                                                 : sizeof g_inputs;
      if (!read_exact(in, g_inputs, n)) fail(kShortRead, "the input file ends inside the configuration");
      for (std::size_t i = 0; i < n; ++i) same = same && g_inputs[i] == flashed[at + i];
      at += n;
    }
    if (!same) fail(kOtherConfig, "the recording's configuration is not the one in flash (replay/calibrated_config.hpp)");
  }
#else
  if (!read_exact(in, &g_config, sizeof g_config)) fail(kShortRead, "the input file ends inside the configuration");
#endif

  // The cost of the measurement itself (two timer reads around an empty call), for the
  // instruction counts to subtract.
  const std::uint32_t overhead = tauguard::replay::measure_empty(g_timer);
  for (int i = 0; i < static_cast<int>(rp::kBoardNameBytes) - 1 && mps2::kBoardName[i] != '\0'; ++i) {
    header.board[i] = mps2::kBoardName[i];
  }
  header.timer_overhead = overhead;
  const std::size_t header_bytes = rp::encode_header(rp::kOutputMagic, header, true, g_header);
  if (sh::write(out, g_header, header_bytes) != header_bytes) fail(kShortWrite, "cannot write the output header");

  say("tauguard-replay on ");
  say(mps2::kBoardName);
  say(" (");
  say(mps2::kCoreName);
  say("): ");
  say_number(header.cycles);
  say(" cycles\n");

  for (std::uint32_t done = 0; done < header.cycles;) {
    const std::uint32_t n = header.cycles - done < kBatch ? header.cycles - done : kBatch;
    if (!read_exact(in, g_inputs, n * rp::kInputBytes)) fail(kShortRead, "the input file ends before its last cycle");
    for (std::uint32_t i = 0; i < n; ++i) {
      rp::InputT input;
      rp::decode(g_inputs + i * rp::kInputBytes, input);
      rp::StepTicks ticks;
#if TAUGUARD_REPLAY_STAGES
      rp::stage_ticks = {};
#endif
      const rp::OutputT& output = tauguard::replay::step_timed(g_detector, input, g_timer, ticks.step);
#if TAUGUARD_REPLAY_STAGES
      ticks.observer_terms = rp::stage_ticks.observer_terms;
      ticks.observer_and_model_terms = rp::stage_ticks.observer_and_model_terms;
      for (int k = 0; k < tauguard::detector::kNumStages; ++k) ticks.stage[k] = rp::stage_ticks.stage[k];
#endif
      rp::encode(output, ticks, g_outputs + i * rp::kOutputRecordBytes);
    }
    const std::size_t bytes = n * rp::kOutputRecordBytes;
    if (sh::write(out, g_outputs, bytes) != bytes) fail(kShortWrite, "cannot write the outputs");
    done += n;
  }
  sh::close(in);
  sh::close(out);
  say("tauguard-replay: done; stack used ");
  say_number(stack_used());
  say(" of ");
  say_number(static_cast<std::uint32_t>(&__stack_top__ - &__stack_limit__));
  say(" bytes\n");
  return kDone;
}
