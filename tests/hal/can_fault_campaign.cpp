#include "can_fault_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "can/can_joint_bus.hpp"
#include "can/can_stop_output.hpp"
#include "can/joint_module_emulator.hpp"
#include "detector/detector.hpp"
#include "detector/models/lwr4.hpp"
#include "inprocess_can/inprocess_bus.hpp"
#include "socketcan/linux_can_frame.hpp"
#include "support/detector_harness.hpp"
#include "support/robots.hpp"

namespace tauguard::test {
namespace {

using namespace hal;
using Fx = detector::FixedArith;
constexpr int kN = 7;
constexpr std::uint64_t kPeriodUs = 1000;   // 1 kHz
constexpr std::uint32_t kDeadlineUs = 400;  // frames due 400 us after the sync
constexpr std::uint16_t kCoprocessor = 0xC0DE;
constexpr std::uint16_t kModules[kN] = {0x5101, 0x5202, 0x5303, 0x5404, 0x5505, 0x5606, 0x5707};
constexpr double kPose[kN] = {0.1, 0.5, -0.2, -0.8, 0.3, 0.6, 0.0};

struct RawTruth {
  std::int32_t q[kN];
  std::int16_t tau_s[kN], tau_m[kN];
};

// The arm at rest, gravity held by the motors; torques dithered by a few LSB per cycle so
// that every cycle's payload differs from its neighbours'.
void measure(std::uint32_t k, const double (&gravity)[kN], can::ModuleMeasurement (&m)[kN], RawTruth& truth) {
  for (int j = 0; j < kN; ++j) {
    const double d = 0.05 * std::sin(0.37 * k + j);
    m[j] = {kPose[j], gravity[j] - d, gravity[j] + d, 0};
    truth.q[j] = can::position_to_raw(m[j].q);
    truth.tau_s[j] = can::torque_to_raw(m[j].tau_s);
    truth.tau_m[j] = can::torque_to_raw(m[j].tau_m);
  }
}

bool input_matches(const detector::Input<Fx, kN>& in, const RawTruth& t) {
  for (int j = 0; j < kN; ++j) {
    if (in.q[j] != can::angle_from_raw<Fx>(t.q[j])) return false;
    if (in.tau_s[j].raw != can::torque_from_raw<Fx>(t.tau_s[j]).raw) return false;
    if (in.tau_m[j].raw != can::torque_from_raw<Fx>(t.tau_m[j]).raw) return false;
  }
  return true;
}

}  // namespace

CampaignResult run_can_fault_campaign(int per_kind, std::uint64_t seed, bool reseal_control) {
  using Det = detector::Detector<Fx, detector::models::lwr4::Model<Fx>>;
  auto params = base_parameters_for<kN>(shipped_robot("lwr4"), 1e-3, 20.0);
  params->has_torque_sensors = true;
  for (int j = 0; j < kN; ++j) {
    params->enabled[int(detector::Family::kConstant)][j] = true;
    params->constant_beta[j] = 1.0;
    params->constant_sensor_beta[j] = 1.0;
  }
  auto cfg = std::make_unique<detector::Config<Fx, kN>>(detector::quantize<Fx>(*params));
  auto det = std::make_unique<Det>(*cfg);

  inprocess::SimClock clock;
  inprocess::InProcessBus module_bus(clock), coprocessor_bus(clock);
  inprocess::InProcessEndpoint& modules_end = module_bus.attach(socketcan::module_filters());
  inprocess::InProcessEndpoint& gateway_low = module_bus.attach(socketcan::coprocessor_filters());
  inprocess::InProcessEndpoint& gateway_high = coprocessor_bus.attach(socketcan::module_filters());
  inprocess::InProcessEndpoint& coprocessor_end = coprocessor_bus.attach(socketcan::coprocessor_filters());
  inprocess::FaultyGateway gateway(gateway_low, gateway_high, std::vector<std::uint16_t>(kModules, kModules + kN), seed);

  gateway.set_reseal_corruption(reseal_control);
  can::JointModuleBank<inprocess::InProcessEndpoint, kN> modules(modules_end, kModules, kCoprocessor);
  can::ReceiverConfig rc;
  rc.joints = kN;
  for (int j = 0; j < kN; ++j) rc.module_address[j] = kModules[j];
  rc.deadline_us = kDeadlineUs;
  can::CanJointBus<inprocess::InProcessEndpoint> joint_bus(coprocessor_end, rc, kCoprocessor);
  can::CanStopOutput<inprocess::InProcessEndpoint> stop(coprocessor_end, kCoprocessor);

  double gravity[kN], zero[kN] = {};
  generated::lwr4::inverse_dynamics(kPose, zero, zero, gravity);

  std::vector<inprocess::CommError> plan;
  for (int e = 0; e < inprocess::kNumCommErrors; ++e) {
    for (int i = 0; i < per_kind; ++i) plan.push_back(static_cast<inprocess::CommError>(e));
  }
  std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ull);
  std::shuffle(plan.begin(), plan.end(), rng);

  CampaignResult res;
  std::map<std::uint32_t, RawTruth> truth;  // by cycle
  detector::Input<Fx, kN> in;
  std::uint32_t k = 0;

  // One cycle; returns the receiver's code. `inject`: arm this error for this cycle.
  auto cycle = [&](const inprocess::CommError* inject, std::int64_t& detect, bool reset) {
    ++k;
    clock.set_us(k * kPeriodUs);
    can::ModuleMeasurement m[kN];
    RawTruth t;
    measure(k, gravity, m, t);
    truth[k] = t;
    if (truth.size() > 300) truth.erase(truth.begin());
    for (int j = 0; j < kN; ++j) modules.module(j).set_measurement(m[j]);
    joint_bus.start_cycle(k, clock.now_us());
    stop.set_cycle(k);
    gateway.forward_down();
    clock.advance_us(100);
    modules.poll();
    if (inject != nullptr) gateway.arm(*inject);
    const std::int64_t d = gateway.forward_up(k);
    if (inject != nullptr) detect = d;
    clock.set_us(k * kPeriodUs + kDeadlineUs);
    const std::uint32_t code = joint_bus.read(in);
    in.reset = reset;
    const auto& out = det->step(in);
    ++res.cycles;
    // The observer's input is what the modules measured in the cycle it names.
    const auto it = truth.find(in.sequence);
    if (in.sequence != 0 && (it == truth.end() || !input_matches(in, it->second))) ++res.payload_mismatches;
    if (code == 0 && in.sequence != k) ++res.payload_mismatches;
    if (out.collision) ++res.collisions;
    if (out.safe_output) {
      StopReason r;
      r.fault = out.latched_faults;
      r.hal_fault = out.hal_fault;
      stop.assert_stop(r);
    } else if (stop.stop_asserted()) {
      stop.release_stop();
    }
    stop.broadcast(k);
    gateway.release_between_cycles();
    return std::make_pair(code, out.safe_output);
  };

  std::int64_t unused = 0;
  for (int i = 0; i < 5; ++i) cycle(nullptr, unused, i == 4);  // settle, then one reset
  for (const inprocess::CommError e : plan) {
    FaultKindResult& r = res.kind[static_cast<int>(e)];
    const int gap = 2 + static_cast<int>(rng() % 10);  // random injection times
    for (int i = 0; i < gap; ++i) {
      if (cycle(nullptr, unused, false).first != 0) ++res.faults_without_injection;
    }
    ++r.injected;
    std::int64_t detect = -1;
    const std::uint32_t inject_cycle = k + 1;
    auto [code, safe] = cycle(&e, detect, false);
    std::uint64_t first_safe = safe ? k : 0;
    bool detected = detect == static_cast<std::int64_t>(k) && code != 0;
    bool in_time = detect == static_cast<std::int64_t>(k) && safe;
    r.codes_seen |= code & can::kFaultClassMask;
    // The window: the promised cycle and one more (a held sample's sequence jump).
    bool modules_heard = false;
    while (k < static_cast<std::uint32_t>(detect) + 2) {
      auto [c2, s2] = cycle(nullptr, unused, false);
      r.codes_seen |= c2 & can::kFaultClassMask;
      if (k == static_cast<std::uint32_t>(detect)) {
        detected = c2 != 0;
        in_time = s2;
      }
      if (s2 && first_safe == 0) first_safe = k;
      if (k == static_cast<std::uint32_t>(detect) + 1) modules_heard = modules.module(0).stop_commanded();
    }
    if (detected) ++r.detected;
    if (in_time) ++r.asserted_in_time;
    if (modules_heard) ++r.modules_stopped;
    const std::uint64_t promised = detect >= 0 ? static_cast<std::uint64_t>(detect) : inject_cycle;
    const std::uint64_t latency = first_safe >= promised ? first_safe - promised : 0;
    if (first_safe == 0) {
      r.max_latency_cycles = ~std::uint64_t{0};
    } else {
      r.max_latency_cycles = std::max(r.max_latency_cycles, latency);
    }
    // Clean cycle, then reset: the stop must be released.
    if (cycle(nullptr, unused, false).first != 0) ++res.faults_without_injection;
    if (cycle(nullptr, unused, true).second) ++res.not_released;
    if (cycle(nullptr, unused, false).second) ++res.not_released;
    // ... and the modules heard the release (so the next injection's stop is its own).
    for (int j = 0; j < kN; ++j) {
      if (modules.module(j).stop_commanded()) ++res.not_released;
    }
  }
  return res;
}

std::string format_campaign(const CampaignResult& r) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%-22s %9s %9s %9s %9s %8s  %s\n", "error", "injected", "detected", "asserted",
                "stopped", "latency", "receiver fault classes seen");
  s += line;
  for (int e = 0; e < hal::inprocess::kNumCommErrors; ++e) {
    const FaultKindResult& k = r.kind[e];
    std::string classes;
    for (int b = 0; b < hal::can::kNumReceiverFaults; ++b) {
      if (k.codes_seen & (1u << b)) classes += std::string(classes.empty() ? "" : ",") + hal::can::receiver_fault_name(b);
    }
    std::snprintf(line, sizeof line, "%-22s %9llu %9llu %9llu %9llu %8llu  %s\n",
                  hal::inprocess::comm_error_name(static_cast<hal::inprocess::CommError>(e)),
                  static_cast<unsigned long long>(k.injected), static_cast<unsigned long long>(k.detected),
                  static_cast<unsigned long long>(k.asserted_in_time), static_cast<unsigned long long>(k.modules_stopped),
                  static_cast<unsigned long long>(k.max_latency_cycles), classes.c_str());
    s += line;
  }
  std::snprintf(line, sizeof line,
                "cycles %llu, corrupted payloads at the observer %llu, faults without injection %llu, "
                "collisions %llu, stops not released after reset %llu\n",
                static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.payload_mismatches),
                static_cast<unsigned long long>(r.faults_without_injection), static_cast<unsigned long long>(r.collisions),
                static_cast<unsigned long long>(r.not_released));
  s += line;
  return s;
}

}  // namespace tauguard::test
