#!/usr/bin/env bash
# The main job: installs what is missing, builds the simulator and runs the thesis's
# Section 5.5 scene (host_sim/scenes/ch5-lwr.yaml) end to end: the simulated KUKA LWR IV+
# on the Table 5.8 trajectory, pushed 10 times on link 2, watched by the fixed-point
# firmware detector with constant and time-variant thresholds. Prints the results table
# (in the style of the thesis's Table 5.9) and where the tables and plots were written.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tauguard-sim
out=build/results/ch5-lwr
echo
echo "==== tauguard-sim host_sim/scenes/ch5-lwr.yaml --out $out"
./build/release/host_sim/app/tauguard-sim host_sim/scenes/ch5-lwr.yaml --out "$out"
