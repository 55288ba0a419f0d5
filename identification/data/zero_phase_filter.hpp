// Offline zero-phase low-pass filtering (forward-backward, "filtfilt"): a Butterworth
// cascade (codegen/filters' design, the same as the detector's filters) run forwards and
// then backwards over the whole record, so that the phase cancels and q, qd, qdd and the
// torques are not shifted against each other; the magnitude response is squared (-6 dB at
// the cut-off). The record is extended at both ends by its odd reflection and the filter
// starts in the steady state of the first value, so that the ends do not ring.
#pragma once

#include <vector>

namespace tauguard::identification {

struct LowPass {
  int order = 4;           // of the Butterworth, 1..8
  double cutoff_hz = 10;   // -3 dB point of one pass
  double rate_hz = 1000;   // sample rate of the record
};

// The filtered record (same length). std::invalid_argument naming the value for a design
// codegen/filters rejects, or for a record shorter than 2 samples.
std::vector<double> zero_phase_filter(const std::vector<double>& x, const LowPass& filter);

}  // namespace tauguard::identification
