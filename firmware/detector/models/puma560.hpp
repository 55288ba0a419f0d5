// The detector's binding to the generated model of 'puma560' (firmware/generated/puma560/).
#pragma once

#include "puma560/puma560_model.hpp"
#include "puma560/puma560_model_fx.hpp"
#include "detector/model_binding.hpp"

TAUGUARD_DETECTOR_MODEL_BINDING(puma560)
