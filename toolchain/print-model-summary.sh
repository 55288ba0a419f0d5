#!/usr/bin/env bash
# The model summary (tauguard's main job until host_sim existed): installs what is missing,
# builds the generator and runs it on the KUKA LWR IV+ (with the thesis's zero pattern, then with the full CAD inertia), printing the
# model summary: base parameters with their closed forms, operation counts, and where the
# generated code went. Each robot's model band (robots/<robot>_model_band.yaml: the bounds
# of the model-based collision threshold, eq. 3.36) is passed with --model-band.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tauguard-gen
out=build/release/generated
for robot in lwr4_zero_pattern lwr4; do
  band=()
  if [ -f "robots/${robot}_model_band.yaml" ]; then band=(--model-band "robots/${robot}_model_band.yaml"); fi
  echo
  echo "==== tauguard-gen --robot robots/$robot.yaml ${band[*]} --out $out"
  ./build/release/bin/tauguard-gen --robot "robots/$robot.yaml" "${band[@]}" --out "$out"
  # The build's own copy (build/release/generated/robots/, from the detector files) is made
  # with --detector, so its banner differs; this run's files are the ones printed above.
done
