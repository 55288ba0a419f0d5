#include "tauguard/host_sim/contact/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tauguard/formats/common/text.hpp"

namespace tauguard::sim {

ContactRecorder::ContactRecorder(int contacts, double threshold_n) : threshold_(threshold_n) {
  if (contacts < 0) throw std::invalid_argument("ContactRecorder: contacts = " + std::to_string(contacts) + " is negative");
  if (!(threshold_n >= 0) || !std::isfinite(threshold_n))
    throw std::invalid_argument("ContactRecorder: threshold = " + format_number(threshold_n) + " N must be >= 0");
  state_.resize(static_cast<std::size_t>(contacts));
}

void ContactRecorder::record(int contact, double t, double force_magnitude) {
  if (contact < 0 || contact >= contacts())
    throw std::invalid_argument("ContactRecorder: contact " + std::to_string(contact) + " does not exist (0.." +
                                std::to_string(contacts() - 1) + ")");
  State& s = state_[static_cast<std::size_t>(contact)];
  // The message prefix is built only on failure: record() runs every cycle for every contact.
  const auto who = [&] { return "ContactRecorder: contact " + std::to_string(contact) + " at t = " + format_number(t) + " s: "; };
  if (!std::isfinite(t)) throw std::invalid_argument(who() + "time is not finite");
  if (s.any && t < s.last_t)
    throw std::invalid_argument(who() + "time goes back (previous sample at " + format_number(s.last_t) + " s)");
  if (!(force_magnitude >= 0) || !std::isfinite(force_magnitude))
    throw std::invalid_argument(who() + "force magnitude " + format_number(force_magnitude) + " N is not a finite value >= 0");
  s.any = true;
  s.last_t = t;
  const bool contact_now = force_magnitude > threshold_;
  if (contact_now && !s.in_contact) {
    s.open = ContactEvent{contact, t, t, force_magnitude, t, true};
  } else if (contact_now) {
    s.open.t_end = t;
    if (force_magnitude > s.open.peak) {
      s.open.peak = force_magnitude;
      s.open.t_peak = t;
    }
  } else if (s.in_contact) {
    s.open.ongoing = false;
    s.closed.push_back(s.open);
  }
  s.in_contact = contact_now;
}

std::vector<ContactEvent> ContactRecorder::events(int contact) const {
  if (contact < 0 || contact >= contacts())
    throw std::invalid_argument("ContactRecorder: contact " + std::to_string(contact) + " does not exist (0.." +
                                std::to_string(contacts() - 1) + ")");
  const State& s = state_[static_cast<std::size_t>(contact)];
  std::vector<ContactEvent> out = s.closed;
  if (s.in_contact) out.push_back(s.open);
  return out;
}

std::vector<ContactEvent> ContactRecorder::events() const {
  std::vector<ContactEvent> out;
  for (int c = 0; c < contacts(); ++c) {
    const auto e = events(c);
    out.insert(out.end(), e.begin(), e.end());
  }
  std::stable_sort(out.begin(), out.end(), [](const ContactEvent& a, const ContactEvent& b) {
    return a.t_start < b.t_start || (a.t_start == b.t_start && a.contact < b.contact);
  });
  return out;
}

}  // namespace tauguard::sim
