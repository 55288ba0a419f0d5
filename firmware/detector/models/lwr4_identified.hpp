// The detector's binding to the generated model of 'lwr4_identified': the LWR IV+ with the
// base parameters identified from 30 simulated minutes of its torque-sensor data
// (robots/identified/lwr4_identified.yaml, tauguard-gen --parameters;
// firmware/generated/lwr4_identified/).
#pragma once

#include "lwr4_identified/lwr4_identified_model.hpp"
#include "lwr4_identified/lwr4_identified_model_fx.hpp"
#include "detector/model_binding.hpp"

TAUGUARD_DETECTOR_MODEL_BINDING(lwr4_identified)
