#!/usr/bin/env bash
# The sensitivity study of issue 6 end to end (docs/results/sensitivity.md):
#   1. training: the collision-free runs of host_sim/scenes/sensitivity-lwr-train.yaml
#      (seed 101), each logged (tauguard-sim CAMPAIGN --log DIR);
#   2. validation: the collision-free runs of sensitivity-lwr-validate.yaml (seed 102: other
#      motion and noise, the same robot), logged;
#   3. tauguard-calibrate fits every family on the training logs (a held joint's bands on r
#      keep the robot's defaults: --held-joints defaults) and chooses each family's
#      margin on the validation logs (--choose-margins: the smallest of the ladder at which
#      no validation cycle is outside the family's band, i.e. no false alarm there; a family
#      outside at every margin takes the largest, with a warning);
#   4. evaluation: host_sim/scenes/sensitivity-lwr.yaml (seed 1: neither training nor
#      validation motion) with that calibration and --sensitivity, which prints and writes
#      the table (per family T95 at zero false alarms, the rate and median delay per bin).
# Environment (defaults for the study; the CI test sets small ones):
#   BUILD_DIR      build tree (default build/release, configured if missing)
#   OUT            results (default build/results/sensitivity-lwr)
#   TRAIN          training and validation campaign (default host_sim/scenes/sensitivity-lwr-train.yaml)
#   EVAL           evaluation campaign (default host_sim/scenes/sensitivity-lwr.yaml)
#   VALIDATE       validation campaign (default host_sim/scenes/sensitivity-lwr-validate.yaml)
#   VALIDATE_SEED  if set, overrides the validation campaign's seed
#   MARGINS        the ladder, increasing (default "0.1 0.25 0.5 1 2")
#   SIM_ARGS       tauguard-sim options for the evaluation (default --double: the detector's
#                  double twin, the arithmetic tauguard-calibrate replays when it chooses
#                  the margins; SIM_ARGS= evaluates the fixed-point build, docs/results/sensitivity.md
#                  says what changes)
#   DETECTOR_MODEL if set, the generated model the detector runs in all three campaigns
#                  (tauguard-sim --detector-model; e.g. lwr4_identified: docs/identification.md)
#   NO_BUILD=1     do not build (the programs must exist)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
out=${OUT:-build/results/sensitivity-lwr}
train=${TRAIN:-host_sim/scenes/sensitivity-lwr-train.yaml}
eval_campaign=${EVAL:-host_sim/scenes/sensitivity-lwr.yaml}
validate=${VALIDATE:-host_sim/scenes/sensitivity-lwr-validate.yaml}
validate_seed=(${VALIDATE_SEED:+--seed "$VALIDATE_SEED"})
margins=${MARGINS:-0.1 0.2 0.3 0.5 1 2 4}
read -r -a sim_args <<<"${SIM_ARGS---double}"
model_args=(${DETECTOR_MODEL:+--detector-model "$DETECTOR_MODEL"})
if [ -z "${NO_BUILD:-}" ]; then
  if [ "$build" = build/release ] && [ ! -f build/release/build.ninja ]; then
    bash toolchain/install-deps.sh
    cmake --preset release >/dev/null
  fi
  cmake --build "$build" --target tauguard-sim tauguard-calibrate
fi
sim=$build/bin/tauguard-sim
cal=$build/bin/tauguard-calibrate
for f in "$train" "$validate" "$eval_campaign"; do
  [ -f "$f" ] || { echo "sensitivity-lwr.sh: no campaign file '$f'" >&2; exit 2; }
done
prev=
for m in $margins; do
  awk -v m="$m" -v p="${prev:--1}" 'BEGIN { exit !(m + 0 == m && m >= 0 && m > p) }' ||
    { echo "sensitivity-lwr.sh: MARGINS must be increasing numbers >= 0, got '$margins'" >&2; exit 2; }
  prev=$m
done
rm -rf "$out"
mkdir -p "$out"

echo "==== 1. training logs: $train (its own seed), collision-free runs"
"$sim" "$train" "${model_args[@]}" --quiet --no-plots --out "$out/train" --log "$out/train-logs" | grep -E "^logs:|times real time"
logs=("$out"/train-logs/*.csv)

echo
echo "==== 2. validation logs: $validate ${validate_seed[*]} (other motion and noise, the same robot)"
"$sim" "$validate" "${validate_seed[@]}" "${model_args[@]}" --quiet --no-plots --out "$out/validate" --log "$out/validate-logs" |
  grep -E "^logs:|times real time"
validation=("$out"/validate-logs/*.csv)

echo
echo "==== 3. the calibration: fit on the training logs, each family's margin chosen on the validation logs"
# --held-joints defaults: the motion holds joints 5-7 still, and r there has no noise floor in
# this plant, so their bands on r keep the robot's defaults (docs/results/sensitivity.md).
"$cal" --train "${logs[@]}" --eval "${validation[@]}" --choose-margins "${margins// /,}" --held-joints defaults \
  --out "$out/sensitivity-calibration.yaml" >"$out/sensitivity-calibration.txt" 2>"$out/sensitivity-calibration.warnings"
sed -n '/^Margins chosen/,/chosen:/p' "$out/sensitivity-calibration.txt"
echo "  (the fit's tables: $out/sensitivity-calibration.txt; warnings: $(wc -l <"$out/sensitivity-calibration.warnings") lines in $out/sensitivity-calibration.warnings)"
grep "outside its band on the evaluation logs at every margin" "$out/sensitivity-calibration.warnings" | sed 's/^/  /' || true

echo
echo "==== 4. evaluation: $eval_campaign --calibration ... --sensitivity"
"$sim" "$eval_campaign" "${model_args[@]}" --calibration "$out/sensitivity-calibration.yaml" --sensitivity --quiet --no-plots \
  --out "$out/eval" "${sim_args[@]}" | sed -n '/: sensitivity$/,$p'
echo "results under $out"
