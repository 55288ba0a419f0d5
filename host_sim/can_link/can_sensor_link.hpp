// The simulated robot's sensor data reaching the detector over the CAN joint-module
// protocol (docs/can-protocol.md) instead of directly: one emulated joint module per joint
// on an in-process bus segment, a gateway (hal/inprocess_can/fault_injector.hpp) to the
// co-processor's segment, the co-processor's CanJointBus filling the detector's Input and
// its CanStopOutput broadcasting the detector's verdict back to the modules.
//
// Per control cycle k, in the order of the protocol:
//   exchange(k, measurement, in)  the sync of k goes down, the modules answer with what the
//                                 plant measured, the frames go up (an armed error hits one),
//                                 and at the deadline the receiver's checked sample and fault
//                                 code land in `in`;
//   detector.step(in)
//   publish(k, out)               the stop broadcast of k (sent at once when newly asserted).
// The modules take the stop of cycle k when they poll in cycle k+1, before they answer its
// sync: stop_heard() then tells the plant's side whether its drives were told to stop.
//
// Every cycle the link also keeps what the modules measured (raw, as transmitted) so that
// payload_matches() can check that the Input the detector got is, bit for bit, the
// measurement of the cycle its sequence names: no corrupted payload reaches the observer.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "tauguard/hal/can/can_joint_bus.hpp"
#include "tauguard/hal/can/can_stop_output.hpp"
#include "tauguard/hal/can/joint_module_emulator.hpp"
#include "tauguard/firmware/detector/io.hpp"
#include "tauguard/hal/inprocess_can/fault_injector.hpp"
#include "tauguard/hal/inprocess_can/inprocess_bus.hpp"
#include "tauguard/host_sim/plant/plant.hpp"
#include "tauguard/hal/socketcan/linux_can_frame.hpp"

namespace tauguard::sim {

// The bus's node addresses and timing. The deadline is a fraction of the control period:
// 40 % leaves the rest of the cycle for the detector's step and the stop broadcast.
struct CanLinkConfig {
  std::uint64_t period_us = 1000;
  std::uint32_t deadline_us = 400;
  std::uint16_t coprocessor_address = 0xC0DE;
  std::uint16_t module_address_base = 0x5100;  // joint j (0-based): base + 0x101 * (j + 1)
  std::uint64_t gateway_seed = 1;              // where in a cycle an armed error strikes
  bool reseal_corruption = false;              // FaultyGateway::set_reseal_corruption (control)
};

// A scene's period in whole microseconds, with the deadline at 40 % of it.
inline CanLinkConfig can_link_config_for(double control_period_s, std::uint64_t seed) {
  CanLinkConfig c;
  c.period_us = static_cast<std::uint64_t>(std::llround(control_period_s * 1e6));
  c.deadline_us = static_cast<std::uint32_t>(c.period_us * 2 / 5);
  c.gateway_seed = seed * 7 + 5;
  return c;
}

template <class Arith, int N>
class CanSensorLink {
 public:
  using InputT = detector::Input<Arith, N>;
  using OutputT = detector::Output<Arith, N>;

  explicit CanSensorLink(const CanLinkConfig& c)
      : cfg_(c),
        module_bus_(clock_),
        coprocessor_bus_(clock_),
        modules_end_(module_bus_.attach(hal::socketcan::module_filters())),
        gateway_low_(module_bus_.attach(hal::socketcan::coprocessor_filters())),
        gateway_high_(coprocessor_bus_.attach(hal::socketcan::module_filters())),
        coprocessor_end_(coprocessor_bus_.attach(hal::socketcan::coprocessor_filters())),
        addresses_(make_addresses(c)),
        gateway_(gateway_low_, gateway_high_, std::vector<std::uint16_t>(addresses_.a, addresses_.a + N), c.gateway_seed),
        modules_(modules_end_, addresses_.a, c.coprocessor_address),
        joint_bus_(coprocessor_end_, receiver_config(c, addresses_), c.coprocessor_address),
        stop_(coprocessor_end_, c.coprocessor_address) {
    gateway_.set_reseal_corruption(c.reseal_corruption);
  }

  // One cycle up to the detector's Input (sequence = cycle number k + 1, so that 0 never
  // names a real cycle). `inject`: an error the gateway applies to one joint frame of this
  // cycle. Returns the receiver's fault code; `reaches` is the cycle (numbered like k) the
  // armed error reaches the receiver in (the one the protocol promises to detect it in),
  // -1 if none.
  std::uint32_t exchange(std::uint64_t k, const Measurement& m, InputT& in,
                         const hal::inprocess::CommError* inject, std::int64_t& reaches) {
    const auto cycle = static_cast<std::uint32_t>(k + 1);
    clock_.set_us(cycle * cfg_.period_us);
    Raw truth{};
    for (int j = 0; j < N; ++j) {
      hal::can::ModuleMeasurement mm;
      mm.q = m.q_encoder[j];
      mm.tau_m = m.tau_m[j];
      mm.tau_s = m.tau_s ? (*m.tau_s)[j] : 0.0;
      modules_.module(j).set_measurement(mm);
      truth.q[j] = hal::can::position_to_raw(mm.q);
      truth.tau_m[j] = hal::can::torque_to_raw(mm.tau_m);
      truth.tau_s[j] = hal::can::torque_to_raw(mm.tau_s);
    }
    truth_[cycle] = truth;
    if (truth_.size() > kTruthCycles) truth_.erase(truth_.begin());

    joint_bus_.start_cycle(cycle, clock_.now_us());
    stop_.set_cycle(cycle);
    gateway_.forward_down();
    clock_.advance_us(cfg_.deadline_us / 4);  // the modules answer a quarter of the deadline later
    modules_.poll();
    stop_heard_ = false;
    for (int j = 0; j < N; ++j) stop_heard_ = stop_heard_ || modules_.module(j).stop_commanded();
    last_stop_ = modules_.module(0).last_stop();
    if (inject != nullptr) gateway_.arm(*inject);
    const std::int64_t bus_cycle = gateway_.forward_up(cycle);
    reaches = bus_cycle >= 0 ? bus_cycle - 1 : -1;
    clock_.set_us(cycle * cfg_.period_us + cfg_.deadline_us);
    const std::uint32_t code = joint_bus_.read(in);
    last_cycle_ = cycle;
    return code;
  }

  // After the detector's step of the same cycle: the stop broadcast with its verdict.
  void publish(const OutputT& out) {
    if (out.safe_output) {
      hal::StopReason r;
      r.collision = out.collision;
      r.colliding_link = out.collision ? out.first_candidate_joint : std::int8_t{-1};
      r.fault = out.latched_faults;
      r.hal_fault = out.hal_fault;
      stop_.assert_stop(r);
    } else if (stop_.stop_asserted()) {
      stop_.release_stop();
    }
    stop_.broadcast(last_cycle_);
    gateway_.release_between_cycles();
  }

  // Whether a module, when they last polled (this cycle, before answering its sync), had
  // taken a stop: the drives' side of the safe output; and the last stop frame they took.
  bool stop_heard() const { return stop_heard_; }
  const hal::can::StopData& last_stop() const { return last_stop_; }

  // The Input carries exactly what the modules measured in the cycle its sequence names
  // (sequence 0: nothing good received yet, no data to check).
  bool payload_matches(const InputT& in) const {
    if (in.sequence == 0) return true;
    const auto it = truth_.find(in.sequence);
    if (it == truth_.end()) return false;
    for (int j = 0; j < N; ++j) {
      if (!same(in.q[j], hal::can::angle_from_raw<Arith>(it->second.q[j]))) return false;
      if (!same(in.tau_m[j], hal::can::torque_from_raw<Arith>(it->second.tau_m[j]))) return false;
      if (!same(in.tau_s[j], hal::can::torque_from_raw<Arith>(it->second.tau_s[j]))) return false;
    }
    return true;
  }

  const hal::can::CycleReceiver& receiver() const { return joint_bus_.receiver(); }
  std::uint64_t frames_forwarded() const { return gateway_.frames_forwarded(); }

 private:
  static constexpr std::size_t kTruthCycles = 512;  // the oldest a held sample can name
  struct Raw {
    std::int32_t q[N];
    std::int16_t tau_m[N], tau_s[N];
  };
  struct Addresses {
    std::uint16_t a[N];
  };
  static Addresses make_addresses(const CanLinkConfig& c) {
    Addresses r{};
    for (int j = 0; j < N; ++j) r.a[j] = static_cast<std::uint16_t>(c.module_address_base + 0x101 * (j + 1));
    return r;
  }
  static hal::can::ReceiverConfig receiver_config(const CanLinkConfig& c, const Addresses& a) {
    hal::can::ReceiverConfig rc;
    rc.joints = N;
    for (int j = 0; j < N; ++j) rc.module_address[j] = a.a[j];
    rc.deadline_us = c.deadline_us;
    return rc;
  }
  template <class T>
  static bool same(const T& a, const T& b) {
    if constexpr (Arith::kIsFixed) {
      if constexpr (requires { a.raw; }) {
        return a.raw == b.raw;
      } else {
        return a == b;
      }
    } else {
      return a == b;  // the double twin: exact powers of two, so equality is exact
    }
  }

  static_assert(N <= hal::can::kMaxJoints, "the CAN protocol carries at most kMaxJoints joints");

  CanLinkConfig cfg_;
  hal::inprocess::SimClock clock_;
  hal::inprocess::InProcessBus module_bus_, coprocessor_bus_;
  hal::inprocess::InProcessEndpoint& modules_end_;
  hal::inprocess::InProcessEndpoint& gateway_low_;
  hal::inprocess::InProcessEndpoint& gateway_high_;
  hal::inprocess::InProcessEndpoint& coprocessor_end_;
  Addresses addresses_;
  hal::inprocess::FaultyGateway gateway_;
  hal::can::JointModuleBank<hal::inprocess::InProcessEndpoint, N> modules_;
  hal::can::CanJointBus<hal::inprocess::InProcessEndpoint> joint_bus_;
  hal::can::CanStopOutput<hal::inprocess::InProcessEndpoint> stop_;
  std::map<std::uint32_t, Raw> truth_;
  std::uint32_t last_cycle_ = 0;
  bool stop_heard_ = false;
  hal::can::StopData last_stop_{};
};

}  // namespace tauguard::sim
