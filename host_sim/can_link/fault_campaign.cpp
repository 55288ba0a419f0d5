#include "tauguard/host_sim/can_link/fault_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tauguard/hal/can/receiver_faults.hpp"
#include "tauguard/firmware/detector/families.hpp"

namespace tauguard::sim {

using hal::inprocess::CommError;
using hal::inprocess::kNumCommErrors;

const std::uint32_t CanFaultSchedule::kCommunicationFaults =
    detector::kFaultHalCheck | detector::kFaultSequenceJump | detector::kFaultStaleInput;

bool CanFaultCampaignResult::all_passed() const {
  bool ok = payload_mismatches == 0 && faults_without_injection == 0 && stop_mismatches == 0 && not_released == 0;
  for (const CanFaultKindResult& k : kind) {
    ok = ok && k.detected == k.injected && k.asserted_in_time == k.injected && k.modules_stopped == k.injected &&
         k.max_latency_cycles == 0;
  }
  return ok;
}

CanFaultSchedule::CanFaultSchedule(int per_kind, std::uint64_t seed) : rng_(seed ^ 0x9E3779B97F4A7C15ull) {
  for (int e = 0; e < kNumCommErrors; ++e) {
    for (int i = 0; i < per_kind; ++i) plan_.push_back(static_cast<CommError>(e));
  }
  std::shuffle(plan_.begin(), plan_.end(), rng_);
  start_gap();
}

void CanFaultSchedule::start_gap() {
  phase_ = Phase::kGap;
  gap_left_ = 2 + static_cast<int>(rng_() % 10);  // random injection times
}

void CanFaultSchedule::begin_run(double control_period_s) {
  ++result_.runs;
  recovery_cycles_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(recovery_s_ / control_period_s)));
  have_previous_ = false;
  start_gap();
}

const CommError* CanFaultSchedule::before_cycle(std::uint64_t k) {
  phase_cycle_ = k;
  if (phase_ == Phase::kGap && gap_left_ == 0 && next_ < plan_.size()) {
    phase_ = Phase::kInject;
    error_ = plan_[next_];
    return &error_;
  }
  return nullptr;
}

void CanFaultSchedule::after_step(std::uint64_t k, const CanCycleObservation& o) {
  ++result_.cycles;
  if (!o.payload_ok || (o.code == 0 && !o.fresh)) ++result_.payload_mismatches;
  if (have_previous_ && o.stop_heard != previous_safe_) ++result_.stop_mismatches;
  have_previous_ = true;
  previous_safe_ = o.safe_output;
  if (o.collision_now) ++result_.collision_cycles;

  // The injection's window: the promised cycle's verdict, the first cycle with the fault
  // latched, and whether the modules heard the stop in the cycle after the promised one.
  const auto track = [&] {
    codes_ |= o.code & hal::can::kFaultClassMask;
    if (k == promised_) {
      detected_ = o.code != 0;
      in_time_ = o.faults_latched_hal && o.safe_output;
    }
    if (o.faults_latched_hal && o.safe_output && !first_safe_seen_) {
      first_safe_seen_ = true;
      first_safe_ = k;
    }
    if (k == promised_ + 1) heard_ = o.stop_heard;
  };

  switch (phase_) {
    case Phase::kGap:
      if (o.code != 0) ++result_.faults_without_injection;
      if (gap_left_ > 0) --gap_left_;
      break;
    case Phase::kInject:
      promised_ = o.reaches >= 0 ? static_cast<std::uint64_t>(o.reaches) : k;
      window_end_ = promised_ + 2;  // the promised cycle, the next one, and a held sample's jump
      codes_ = 0;
      first_safe_seen_ = detected_ = in_time_ = heard_ = false;
      track();
      phase_ = Phase::kWindow;
      break;
    case Phase::kWindow:
      track();
      if (k >= window_end_) {
        CanFaultKindResult& r = result_.kind[static_cast<int>(error_)];
        ++r.injected;
        if (detected_) ++r.detected;
        if (in_time_) ++r.asserted_in_time;
        if (heard_) ++r.modules_stopped;
        r.codes_seen |= codes_;
        if (!first_safe_seen_) {
          r.max_latency_cycles = ~std::uint64_t{0};
        } else if (first_safe_ > promised_) {
          r.max_latency_cycles = std::max(r.max_latency_cycles, first_safe_ - promised_);
        }
        ++next_;
        phase_ = Phase::kClean;
        clean_left_ = recovery_cycles_;
      }
      break;
    case Phase::kClean:
      if (o.code != 0) ++result_.faults_without_injection;
      if (--clean_left_ == 0) phase_ = Phase::kReset;
      break;
    case Phase::kReset:  // this cycle's Input carried the reset
    case Phase::kAfterReset:
      if (o.code != 0) ++result_.faults_without_injection;
      if (o.latched_faults & kCommunicationFaults) ++result_.not_released;
      result_.latched_after_reset |= o.latched_faults;
      if (phase_ == Phase::kReset) {
        phase_ = Phase::kAfterReset;
      } else {
        start_gap();
      }
      break;
  }
}

void CanFaultSchedule::end_run() {
  if (phase_ == Phase::kInject || phase_ == Phase::kWindow) ++result_.interrupted;
  start_gap();
}

std::string format_can_fault_campaign(const CanFaultCampaignResult& r) {
  std::string s;
  char line[320];
  std::snprintf(line, sizeof line, "%-22s %9s %9s %9s %9s %8s  %s\n", "error", "injected", "detected", "asserted",
                "stopped", "latency", "receiver fault classes seen");
  s += line;
  for (int e = 0; e < kNumCommErrors; ++e) {
    const CanFaultKindResult& k = r.kind[e];
    std::string classes;
    for (int b = 0; b < hal::can::kNumReceiverFaults; ++b) {
      if (k.codes_seen & (1u << b)) classes += std::string(classes.empty() ? "" : ",") + hal::can::receiver_fault_name(b);
    }
    std::snprintf(line, sizeof line, "%-22s %9llu %9llu %9llu %9llu %8llu  %s\n",
                  hal::inprocess::comm_error_name(static_cast<CommError>(e)),
                  static_cast<unsigned long long>(k.injected), static_cast<unsigned long long>(k.detected),
                  static_cast<unsigned long long>(k.asserted_in_time), static_cast<unsigned long long>(k.modules_stopped),
                  static_cast<unsigned long long>(k.max_latency_cycles), classes.c_str());
    s += line;
  }
  std::snprintf(line, sizeof line,
                "runs %llu, cycles %llu, corrupted payloads at the observer %llu, faults without injection %llu,\n"
                "stop heard != last verdict %llu, communication faults latched after reset %llu (any fault: bits 0x%02x), injections cut off by a run's end %llu,\n"
                "cycles with a collision declared %llu\n",
                static_cast<unsigned long long>(r.runs), static_cast<unsigned long long>(r.cycles),
                static_cast<unsigned long long>(r.payload_mismatches),
                static_cast<unsigned long long>(r.faults_without_injection),
                static_cast<unsigned long long>(r.stop_mismatches), static_cast<unsigned long long>(r.not_released),
                r.latched_after_reset,
                static_cast<unsigned long long>(r.interrupted), static_cast<unsigned long long>(r.collision_cycles));
  s += line;
  return s;
}

}  // namespace tauguard::sim
