// The detector's binding to the generated model of 'lwr4' (firmware/generated/lwr4/).
#pragma once

#include "lwr4/lwr4_model.hpp"
#include "lwr4/lwr4_model_fx.hpp"
#include "detector/model_binding.hpp"

TAUGUARD_DETECTOR_MODEL_BINDING(lwr4)
