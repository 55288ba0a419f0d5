// Fixture for check_no_hal_includes.cmake's positive control: a firmware-like header that
// includes a HAL backend, which the check must refuse. Never compiled.
#pragma once
#include "tauguard/hal/socketcan/socketcan_channel.hpp"
