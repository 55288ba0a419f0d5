#!/usr/bin/env bash
# The thesis's Section 5.5 experiment done as the thesis did it, on the simulated KUKA LWR IV+
# (docs/results/host-sim.md, "ch5-lwr (the main job)"); the main job's work after the build:
#   1. simulate: three collision-free runs of the Table 5.8 motion on the ch5-lwr robot
#      (host_sim/scenes/ch5-lwr-free.yaml: the same model error, other sensor noise), logged;
#   2. calibrate: tauguard-calibrate fits the constant (eq. 5.32) and time-variant (eq. 5.39)
#      thresholds of joints 1-3 on the runs of seeds 2 and 3 and checks them on seed 4;
#   3. simulate, score, plot: ch5-lwr with its ten pushes, watched by the fixed-point
#      detector with that fit; the results beside Table 5.9, and the page OUT/index.html.
# Usage: toolchain/ch5-lwr.sh [OUT]   (default build/results/ch5-lwr)
# BUILD_DIR (default build/release) must hold tauguard-sim and tauguard-calibrate. STAGE_FROM
# (default 2) numbers the stage lines after the caller's own (run-main.sh's build is 1).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/results/ch5-lwr}
build=${BUILD_DIR:-build/release}
case $build in /*) ;; *) build=$PWD/$build ;; esac
sim=$build/bin/tauguard-sim
cal=$build/bin/tauguard-calibrate
for p in "$sim" "$cal"; do
  [ -x "$p" ] || { echo "ch5-lwr.sh: $p is not built (cmake --build $build --target tauguard-sim tauguard-calibrate)" >&2; exit 1; }
done
stage=${STAGE_FROM:-2}
stages=$((stage + 2))
say() { echo; echo "[$stage/$stages] $*"; stage=$((stage + 1)); }

fit=$out/fit
rm -rf "$out"
mkdir -p "$fit"

say "simulate: three collision-free runs of the Table 5.8 motion (ch5-lwr-free.yaml, seeds 2, 3 and 4)"
for seed in 2 3 4; do
  "$sim" host_sim/scenes/ch5-lwr-free.yaml --seed "$seed" --quiet --no-plots --out "$fit/free-seed$seed" \
    --log "$fit/free-seed$seed.csv" >/dev/null
  echo "  seed $seed: $fit/free-seed$seed.csv"
done

say "calibrate: constant and time-variant thresholds of joints 1-3, fitted on seeds 2 and 3, checked on seed 4"
# From inside $fit, so that the file names its logs the same wherever OUT is.
(cd "$fit" && "$cal" --robot lwr4 --train free-seed2.csv free-seed3.csv --eval free-seed4.csv --joints 1,2,3 \
   --families constant,time_variant --out ch5-lwr-calibration.yaml) | sed 's/^/  /'
shipped=host_sim/scenes/calibrations/ch5-lwr.yaml
if cmp -s "$fit/ch5-lwr-calibration.yaml" "$shipped"; then
  echo "  the fit is byte for byte the shipped $shipped, which host_sim/scenes/ch5-lwr.yaml applies by itself"
else
  echo "  WARNING: the fit differs from the shipped $shipped; this run uses the new fit." >&2
  echo "  (ctest ch5_lwr_calibration_up_to_date fails until the shipped file is replaced by $fit/ch5-lwr-calibration.yaml)" >&2
fi

say "simulate, score and plot: ch5-lwr, ten pushes on link 2, the fixed-point detector with the fit"
"$sim" host_sim/scenes/ch5-lwr.yaml --calibration "$fit/ch5-lwr-calibration.yaml" --out "$out" >"$out/tauguard-sim.txt"
grep -v '^#' "$out/ch5-lwr_reference.md" | sed '/./,$!d'
echo
echo "Report: $out/index.html"
