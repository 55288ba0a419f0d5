// The detector's binding to the generated model of 'puma560_shaft' (the PUMA 560 holding
// the 2.86 kg shaft of the thesis's section 5.4.2; firmware/generated/puma560_shaft/).
#pragma once

#include "puma560_shaft/puma560_shaft_model.hpp"
#include "puma560_shaft/puma560_shaft_model_fx.hpp"
#include "detector/model_binding.hpp"

TAUGUARD_DETECTOR_MODEL_BINDING(puma560_shaft)
