// The human-readable model summary the generator prints: base parameters with values and
// closed forms (the layout of the thesis's Table 2.6), the rank analysis, and the
// operation count of every generated function.
#pragma once

#include <ostream>

#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/emit/fixed_model_files.hpp"

namespace tauguard::emit {

void print_summary(std::ostream& os, const dynamics::DerivedModel& model);
// Per fixed-point function: operation counts, widest word and the proven error bound.
void print_fixed_summary(std::ostream& os, const FixedModelFiles& files);

}  // namespace tauguard::emit
