#!/usr/bin/env bash
# The long fuzzing run of the FRI datagram codec: toolchain/fuzz.sh fri (it says what it does).
#   bash toolchain/fuzz-fri.sh [BUILD_DIR] [RUNS]     (defaults: build/release, 10000000)
exec bash "$(dirname "$0")/fuzz.sh" fri "$@"
