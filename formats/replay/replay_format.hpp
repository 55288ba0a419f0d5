// The replay files between the host and the firmware image under QEMU (docs/mcu.md):
//
//   inputs  (.tgin)  header | Config<FixedArith, N> bytes | cycles x encoded Input
//   outputs (.tgout) header | cycles x (encoded Output, StepTicks of that step)
//
// for a robot of N joints: the header carries N, and Layout<N> has the sizes (an image is
// built for one robot, docs/mcu.md; the host tools read N from the file).
//
// The host recorder (record_scene.cpp) writes the inputs and the host build's outputs; the
// image (replay_main.cpp) reads the inputs by semihosting, steps the same detector and
// writes its outputs; compare_outputs.cpp compares the two output files field by field.
//
// Input and Output are encoded field by field (little-endian, each field at its own width,
// no padding) through one visitor per struct, so that both sides agree by construction and
// the compare can name the field that differs. The Config is sent as its object bytes: it is
// a trivially copyable struct of integers, bools and (unused by the fixed build) doubles,
// whose layout is the same under the x86-64 System V and the ARM AAPCS ABIs (natural
// alignment, int64 and double 8-aligned in both); the header carries a layout signature
// (sizes and member offsets) that the image checks before using a single byte.
//
// Freestanding (no heap, no stdio): the firmware image includes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <type_traits>

#include "tauguard/firmware/detector/arith.hpp"
#include "tauguard/firmware/detector/config.hpp"
#include "tauguard/firmware/detector/io.hpp"
#include "tauguard/firmware/detector/joint_counts.hpp"
#include "tauguard/firmware/detector/stage_probe.hpp"

namespace tauguard::replay {

using Arith = detector::FixedArith;
using detector::kMaxJoints;  // the host tools read files of 1 to kMaxJoints joints

inline constexpr std::uint32_t kVersion = 4;  // 3: per-stage ticks in the output records; 4: the joint count
inline constexpr char kInputMagic[8] = {'T', 'G', 'R', 'I', 'N', 0, 0, 1};
inline constexpr char kOutputMagic[8] = {'T', 'G', 'R', 'O', 'U', 'T', 0, 1};


// ---- the field visitors ----------------------------------------------------------------
// v(name, field) for every field, in file order; field is an integer, bool, Signal, or an
// array of them. Templated on the (const or not) struct so that encoding and decoding share
// the one list.

template <class In, class V>
constexpr void visit_input(In& in, V&& v) {
  v("sequence", in.sequence);
  v("q", in.q);
  v("qd", in.qd);
  v("qdd", in.qdd);
  v("tau_m", in.tau_m);
  v("tau_s", in.tau_s);
  v("hal_fault", in.hal_fault);
  v("reset", in.reset);
}

template <class Out, class V>
constexpr void visit_output(Out& o, V&& v) {
  v("cycle", o.cycle);
  v("collision", o.collision);
  v("collision_now", o.collision_now);
  v("safe_output", o.safe_output);
  v("faults", o.faults);
  v("latched_faults", o.latched_faults);
  v("hal_fault", o.hal_fault);
  v("crossed", o.crossed);
  v("contact", o.contact);
  v("families_crossing", o.families_crossing);
  v("candidate_joint", o.candidate_joint);
  v("detected", o.detected);
  v("first_detection_cycle", o.first_detection_cycle);
  v("first_candidate_joint", o.first_candidate_joint);
  v("r", o.r);
  v("r_s", o.r_s);
  v("tau_c", o.tau_c);
  v("h", o.h);
  for (int f = 0; f < detector::kNumFamilies; ++f) {
    v("lower", o.lower[f], f);
    v("upper", o.upper[f], f);
  }
  v("qd", o.qd);
  v("qdd", o.qdd);
  v("tau_fr", o.tau_fr);
  v("tau_fr_link", o.tau_fr_link);
}

// ---- one element's wire form -----------------------------------------------------------

template <class T>
struct Wire {  // integers and bool: their own width
  static_assert(std::is_integral_v<T>);
  static constexpr std::size_t kBytes = sizeof(T);
  static constexpr std::int64_t value(T x) { return static_cast<std::int64_t>(x); }
  static constexpr T from(std::int64_t v) {
    if constexpr (std::is_same_v<T, bool>) {
      return v != 0;
    } else {
      return static_cast<T>(v);
    }
  }
};
template <>
struct Wire<Arith::Signal> {  // Q20 raw
  static constexpr std::size_t kBytes = 4;
  static constexpr std::int64_t value(Arith::Signal x) { return x.raw; }
  static constexpr Arith::Signal from(std::int64_t v) { return {static_cast<std::int32_t>(v)}; }
};

template <class T>
constexpr void put(std::uint8_t*& p, T x) {
  auto u = static_cast<std::uint64_t>(Wire<T>::value(x));
  for (std::size_t b = 0; b < Wire<T>::kBytes; ++b, u >>= 8) *p++ = static_cast<std::uint8_t>(u & 0xFFu);
}

// Signed fields are sign-extended from their width on decoding.
template <class T>
inline constexpr bool kSignedWire = std::is_same_v<T, Arith::Signal> || std::is_signed_v<T>;

template <class T>
constexpr T get(const std::uint8_t*& p) {
  std::uint64_t u = 0;
  for (std::size_t b = 0; b < Wire<T>::kBytes; ++b) u |= static_cast<std::uint64_t>(*p++) << (8 * b);
  if constexpr (kSignedWire<T> && Wire<T>::kBytes < 8) {
    const std::uint64_t sign = std::uint64_t{1} << (8 * Wire<T>::kBytes - 1);
    if ((u & sign) != 0) u |= ~((sign << 1) - 1);
  }
  return Wire<T>::from(static_cast<std::int64_t>(u));
}

// ---- whole structs ---------------------------------------------------------------------

struct Encoder {
  std::uint8_t* p;
  template <class T>
  constexpr void operator()(const char*, const T& field, int = -1) {
    if constexpr (std::is_array_v<T>) {
      for (const auto& e : field) put(p, e);
    } else {
      put(p, field);
    }
  }
};

struct Decoder {
  const std::uint8_t* p;
  template <class T>
  constexpr void operator()(const char*, T& field, int = -1) {
    if constexpr (std::is_array_v<T>) {
      for (auto& e : field) e = get<std::remove_reference_t<decltype(e)>>(p);
    } else {
      field = get<T>(p);
    }
  }
};

struct Counter {
  std::size_t bytes = 0;
  template <class T>
  constexpr void operator()(const char*, const T& field, int = -1) {
    if constexpr (std::is_array_v<T>) {
      bytes += Wire<std::remove_cvref_t<decltype(field[0])>>::kBytes * std::extent_v<T>;
    } else {
      bytes += Wire<T>::kBytes;
    }
  }
};

// Timer ticks of one step: the whole step and, in the stages image, the generated model's
// function within it (observer_terms_fx, or observer_and_model_terms_fx with the model-based
// family) and the detector's stages (detector/stage_probe.hpp); zero in the plain image and
// in the host's file.
struct StepTicks {
  std::uint32_t step = 0, observer_terms = 0, observer_and_model_terms = 0;
  std::uint32_t stage[detector::kNumStages] = {};
};
inline constexpr std::size_t kTickBytes = 4 * (3 + detector::kNumStages);

template <int N>
constexpr std::size_t input_bytes() {
  detector::Input<Arith, N> in{};
  Counter c;
  visit_input(in, c);
  return c.bytes;
}
template <int N>
constexpr std::size_t output_bytes() {
  detector::Output<Arith, N> out{};
  Counter c;
  visit_output(out, c);
  return c.bytes;
}

// The sizes of a robot of N joints.
template <int N>
struct Layout {
  using ConfigT = detector::Config<Arith, N>;
  using InputT = detector::Input<Arith, N>;
  using OutputT = detector::Output<Arith, N>;
  static_assert(std::is_trivially_copyable_v<ConfigT> && std::is_standard_layout_v<ConfigT>);
  static constexpr std::size_t kInputBytes = input_bytes<N>();
  static constexpr std::size_t kOutputBytes = output_bytes<N>();
  static constexpr std::size_t kOutputRecordBytes = kOutputBytes + kTickBytes;
};

template <int N>
void encode(const detector::Input<Arith, N>& in, std::uint8_t* p) { visit_input(in, Encoder{p}); }
template <int N>
void decode(const std::uint8_t* p, detector::Input<Arith, N>& in) { visit_input(in, Decoder{p}); }
template <int N>
void encode(const detector::Output<Arith, N>& out, const StepTicks& ticks, std::uint8_t* p) {
  Encoder e{p};
  visit_output(out, e);
  for (std::uint32_t t : {ticks.step, ticks.observer_terms, ticks.observer_and_model_terms}) put(e.p, t);
  for (std::uint32_t t : ticks.stage) put(e.p, t);
}
template <int N>
void decode(const std::uint8_t* p, detector::Output<Arith, N>& out, StepTicks& ticks) {
  Decoder d{p};
  visit_output(out, d);
  ticks.step = get<std::uint32_t>(d.p);
  ticks.observer_terms = get<std::uint32_t>(d.p);
  ticks.observer_and_model_terms = get<std::uint32_t>(d.p);
  for (std::uint32_t& t : ticks.stage) t = get<std::uint32_t>(d.p);
}

// ---- headers ---------------------------------------------------------------------------

// What both sides must agree on before the Config's bytes mean the same thing.
inline constexpr int kLayoutWords = 10;
template <int N>
constexpr void layout_signature(std::uint32_t (&w)[kLayoutWords]) {
  using ConfigT = typename Layout<N>::ConfigT;
  w[0] = sizeof(ConfigT);
  w[1] = alignof(ConfigT);
  w[2] = offsetof(ConfigT, velocity_filter);
  w[3] = offsetof(ConfigT, motor_friction);
  w[4] = offsetof(ConfigT, enabled);
  w[5] = offsetof(ConfigT, velocity_table);
  w[6] = offsetof(ConfigT, tv_alpha);
  w[7] = offsetof(ConfigT, stale_cycles);
  w[8] = offsetof(ConfigT, acceleration_max);
  w[9] = static_cast<std::uint32_t>(Layout<N>::kInputBytes << 16 | Layout<N>::kOutputBytes);
}

// magic[8], version, joints, layout[kLayoutWords], cycles, then (outputs only) a 16-byte
// board name and the timer ticks of an empty measurement (subtracted by the instruction count).
inline constexpr std::size_t kHeaderWords = 2 + kLayoutWords + 1;
inline constexpr std::size_t kInputHeaderBytes = 8 + 4 * kHeaderWords;
inline constexpr std::size_t kBoardNameBytes = 16;
inline constexpr std::size_t kOutputHeaderBytes = kInputHeaderBytes + kBoardNameBytes + 4;

struct Header {
  std::uint32_t version = kVersion;
  std::uint32_t joints = 0;
  std::uint32_t layout[kLayoutWords] = {};
  std::uint32_t cycles = 0;
  char board[kBoardNameBytes] = {};  // outputs only
  std::uint32_t timer_overhead = 0;  // outputs only
};

template <int N>
Header make_header(std::uint32_t cycles) {
  Header h;
  h.joints = static_cast<std::uint32_t>(N);
  layout_signature<N>(h.layout);
  h.cycles = cycles;
  return h;
}

// Writes the header; returns its size.
inline std::size_t encode_header(const char (&magic)[8], const Header& h, bool output, std::uint8_t* p) {
  std::uint8_t* const start = p;
  for (char c : magic) *p++ = static_cast<std::uint8_t>(c);
  put(p, h.version);
  put(p, h.joints);
  for (std::uint32_t w : h.layout) put(p, w);
  put(p, h.cycles);
  if (output) {
    for (char c : h.board) *p++ = static_cast<std::uint8_t>(c);
    put(p, h.timer_overhead);
  }
  return static_cast<std::size_t>(p - start);
}

// The joint count of a file starting with this magic and this build's version, or 0.
inline std::uint32_t peek_joints(const char (&magic)[8], const std::uint8_t* p, std::size_t size) {
  if (size < 16) return 0;
  for (char c : magic) {
    if (*p++ != static_cast<std::uint8_t>(c)) return 0;
  }
  if (get<std::uint32_t>(p) != kVersion) return 0;
  return get<std::uint32_t>(p);
}

// False if the magic, the version, the joint count or the layout signature is not Layout<N>'s.
template <int N>
bool decode_header(const char (&magic)[8], const std::uint8_t* p, bool output, Header& h) {
  for (char c : magic) {
    if (*p++ != static_cast<std::uint8_t>(c)) return false;
  }
  h.version = get<std::uint32_t>(p);
  h.joints = get<std::uint32_t>(p);
  for (std::uint32_t& w : h.layout) w = get<std::uint32_t>(p);
  h.cycles = get<std::uint32_t>(p);
  if (output) {
    for (char& c : h.board) c = static_cast<char>(*p++);
    h.board[kBoardNameBytes - 1] = '\0';
    h.timer_overhead = get<std::uint32_t>(p);
  }
  std::uint32_t mine[kLayoutWords] = {};
  layout_signature<N>(mine);
  if (h.version != kVersion || h.joints != static_cast<std::uint32_t>(N)) return false;
  for (int i = 0; i < kLayoutWords; ++i) {
    if (h.layout[i] != mine[i]) return false;
  }
  return true;
}

}  // namespace tauguard::replay
