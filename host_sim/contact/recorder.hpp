// The ground truth of a run: from the force magnitude of every contact model at every
// control cycle, the contact events (maximal runs of samples above the contact threshold),
// each with its first and last sample time in contact and its peak force. Detection delays
// are measured from an event's t_start; a detection outside every event is a false alarm.
#pragma once

#include <string>
#include <vector>

#include "tauguard/host_sim/contact/contact_model.hpp"

namespace tauguard::sim {

struct ContactEvent {
  int contact = 0;       // index of the contact model (as given to record())
  double t_start = 0;    // s, first sample in contact
  double t_end = 0;      // s, last sample in contact
  double peak = 0;       // N, max |F| over the event
  double t_peak = 0;     // s, when the peak was sampled
  bool ongoing = false;  // still in contact at the last sample recorded
};

class ContactRecorder {
 public:
  // `contacts` models, indexed 0..contacts-1. threshold_n: |F| above it is contact.
  explicit ContactRecorder(int contacts, double threshold_n = kContactThresholdN);

  // One sample; each contact's times must not decrease. Throws std::invalid_argument
  // naming the contact, the time and the value on a bad index, time or force.
  void record(int contact, double t, double force_magnitude);

  // Every event of every contact, ordered by t_start (then contact index).
  std::vector<ContactEvent> events() const;
  std::vector<ContactEvent> events(int contact) const;
  int contacts() const { return static_cast<int>(state_.size()); }

 private:
  struct State {
    std::vector<ContactEvent> closed;
    ContactEvent open;
    bool in_contact = false;
    bool any = false;
    double last_t = 0;
  };
  double threshold_;
  std::vector<State> state_;
};

}  // namespace tauguard::sim
