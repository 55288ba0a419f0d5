#!/usr/bin/env bash
# The main job: installs what is missing, builds the two programs it runs and reproduces the
# thesis's Section 5.5 experiment in simulation as the thesis did it (toolchain/ch5-lwr.sh):
# the constant and time-variant thresholds fitted on collision-free runs of the Table 5.8
# motion and checked on a held-out one, then the ten pushes on link 2 scored, watched by the
# fixed-point firmware detector. Prints the results beside the thesis's Table 5.9 and the
# path of the report page, build/results/ch5-lwr/index.html.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash toolchain/install-deps.sh
echo "[1/4] build: tauguard-sim and tauguard-calibrate (release)"
cmake --preset release >/dev/null
cmake --build --preset release --target tauguard-sim tauguard-calibrate
STAGE_FROM=2 BUILD_DIR=build/release bash toolchain/ch5-lwr.sh build/results/ch5-lwr
echo "main job: $(( $(date +%s) - start )) s"
