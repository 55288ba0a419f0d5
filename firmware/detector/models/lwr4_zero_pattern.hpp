// The detector's binding to the generated model of 'lwr4_zero_pattern' (firmware/generated/lwr4_zero_pattern/).
#pragma once

#include "lwr4_zero_pattern/lwr4_zero_pattern_model.hpp"
#include "lwr4_zero_pattern/lwr4_zero_pattern_model_fx.hpp"
#include "detector/model_binding.hpp"

TAUGUARD_DETECTOR_MODEL_BINDING(lwr4_zero_pattern)
