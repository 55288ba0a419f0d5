#!/usr/bin/env bash
# Reproduces the ch5-puma calibration end to end (issue 6; docs/calibration.md):
#   1. the collision-free Table 5.1 motion of the ch5-puma robot (host_sim/scenes/
#      ch5-puma-free.yaml) and a collision-free variation of it on the same robot
#      (ch5-puma-free-eval.yaml), each logged with tauguard-sim --log;
#   2. tauguard-calibrate fits beta, alpha, gamma and eps_fr of joints 1-3 on the first,
#      checks them on the second, and prints them beside the robot's defaults (the
#      thesis's Table 5.3 and section 5.4.1: robots/puma560_detector.yaml);
#   3. ch5-puma, with its nine collisions, rerun with the calibration and with the defaults;
#   4. Section 5.4.2: the PUMA holding the shaft (robot puma560_shaft) fitted on its
#      collision-free joint-1 swing (ch5-puma-shaft-free.yaml), and ch5-puma-shaft, with the
#      two human-arm strikes, rerun with that calibration (Table 5.5).
# BUILD_DIR (default build/release, configured with the release preset if missing) can be set.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
if [ "$build" = build/release ] && [ ! -f build/release/build.ninja ]; then
  bash toolchain/install-deps.sh
  cmake --preset release >/dev/null
fi
cmake --build "$build" --target tauguard-sim tauguard-calibrate
out=build/results/calibrate-ch5-puma
mkdir -p "$out"
sim=$build/bin/tauguard-sim
cal=$build/bin/tauguard-calibrate

echo "==== collision-free logs"
"$sim" host_sim/scenes/ch5-puma-free.yaml --quiet --no-plots --out "$out/free" --log "$out/ch5-puma-free.csv" | tail -1
"$sim" host_sim/scenes/ch5-puma-free-eval.yaml --quiet --no-plots --out "$out/free-eval" --log "$out/ch5-puma-free-eval.csv" | tail -1

echo
echo "==== tauguard-calibrate --train ch5-puma-free.csv --eval ch5-puma-free-eval.csv --joints 1,2,3"
"$cal" --robot puma560 --train "$out/ch5-puma-free.csv" --eval "$out/ch5-puma-free-eval.csv" --joints 1,2,3 \
  --out "$out/ch5-puma-calibration.yaml" --emit-header "$out/puma560_calibration.hpp"

echo
echo "==== tauguard-sim host_sim/scenes/ch5-puma.yaml --calibration $out/ch5-puma-calibration.yaml"
"$sim" host_sim/scenes/ch5-puma.yaml --no-plots --quiet --out "$out/ch5-puma-calibrated" \
  --calibration "$out/ch5-puma-calibration.yaml" >/dev/null
cat "$out/ch5-puma-calibrated/ch5-puma_results.md"
echo
echo "==== the same with the defaults (Table 5.3, section 5.4.1), for comparison"
"$sim" host_sim/scenes/ch5-puma.yaml --no-plots --quiet --out "$out/ch5-puma-defaults" >/dev/null
sed -n '/^| family/,/^$/p' "$out/ch5-puma-defaults/ch5-puma_results.md"

echo
echo "==== Section 5.4.2: tauguard-calibrate on ch5-puma-shaft-free, then ch5-puma-shaft"
"$sim" host_sim/scenes/ch5-puma-shaft-free.yaml --quiet --no-plots --out "$out/shaft-free" \
  --log "$out/ch5-puma-shaft-free.csv" | tail -1
"$cal" --robot puma560_shaft --train "$out/ch5-puma-shaft-free.csv" --joints 1,2,3 \
  --out "$out/ch5-puma-shaft-calibration.yaml"
"$sim" host_sim/scenes/ch5-puma-shaft.yaml --no-plots --quiet --out "$out/ch5-puma-shaft-calibrated" \
  --calibration "$out/ch5-puma-shaft-calibration.yaml" >/dev/null
sed -n '/^| family/,$p' "$out/ch5-puma-shaft-calibrated/ch5-puma-shaft_results.md"
echo "results under $out"
