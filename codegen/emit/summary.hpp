// The human-readable model summary the generator prints: base parameters with values and
// closed forms (the layout of the thesis's Table 2.6), the rank analysis, and the
// operation count of every generated function.
#pragma once

#include <ostream>

#include "dynamics/derived_model.hpp"

namespace tauguard::emit {

void print_summary(std::ostream& os, const dynamics::DerivedModel& model);

}  // namespace tauguard::emit
