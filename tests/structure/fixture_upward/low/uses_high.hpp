// Fixture for check_layers.py's positive control: a file on the low floor that includes one
// above it, and a project header included without the tauguard/ prefix. Never compiled.
#pragma once
#include "tauguard/high/above.hpp"
#include "high/above.hpp"
