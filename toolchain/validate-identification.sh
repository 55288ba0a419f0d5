#!/usr/bin/env bash
# The validation of issue 9 on simulated robots with known truth (docs/identification.md,
# "Validation on simulated robots"): for the PUMA 560 and the LWR IV+,
#   1. 30 simulated minutes of excitation (host_sim/scenes/identify-<robot>.yaml: sensor
#      noise, the plant's friction, for the LWR a torque-sensor bias), logged;
#   2. 2 minutes of other motion (identify-<robot>-heldout.yaml), logged;
#   3. tauguard-identify on the 30 minutes, with the thesis's relative-weight elimination and
#      as plain least squares (--no-elimination);
#   4. tauguard-identify-validate on both: every parameter against the truth, whether the
#      truth lies in the reported bound, and the torque prediction error on the held-out log;
#   5. the detection campaign with the identified model: the LWR's elimination fit is the
#      checked-in robots/identified/lwr4_identified.yaml, from which tauguard-gen made the
#      detector model lwr4_identified (the script says whether this run's fit still equals
#      it); the study of toolchain/sensitivity-lwr.sh on host_sim/scenes/identified-lwr*.yaml
#      (no model error: the plant is the truth) runs once with the true model in the
#      detector and once with the identified one, each calibrated on its own logs.
# The PUMA from its commanded torque (its rotor inertias and friction sit on the motor side
# of host_sim's torque sensor), the LWR from its torque sensors (Table 2.3 link friction plus
# the 0.1 N m bias). BUILD_DIR (default build/release) can be set; CAMPAIGN=0 skips step 5.
# About 4 minutes on 2 cores, and 10 more for step 5.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
if [ "$build" = build/release ] && [ ! -f build/release/build.ninja ]; then
  bash toolchain/install-deps.sh
  cmake --preset release >/dev/null
fi
cmake --build "$build" --target tauguard-sim tauguard-identify tauguard-identify-validate tauguard-calibrate >/dev/null
skip_sim=${SKIP_SIM:-0}  # 1: reuse the logs of a previous run
out=build/results/validate-identification
mkdir -p "$out"
sim=$build/bin/tauguard-sim
identify=$build/bin/tauguard-identify
validate=$build/bin/tauguard-identify-validate
lwr_link=0.9661,0.4561,0.9952,0.8136,0.2805,0.1313,0.1865  # identify-lwr*.yaml's link_coulomb_Nm

for r in puma lwr; do
  if [ $r = puma ]; then robot=puma560 torque=commanded truth=(--robot-description robots/puma560.yaml); else robot=lwr4 torque=sensor truth=(--link-coulomb $lwr_link --sensor-bias 0.1); fi
  echo "==== $robot: simulating 30 + 2 minutes"
  if [ "$skip_sim" != 1 ] || [ ! -f "$out/$r-heldout.csv" ]; then
    "$sim" host_sim/scenes/identify-$r.yaml --quiet --no-plots --out "$out/$r" --log "$out/$r-train.csv" | grep "simulated in"
    "$sim" host_sim/scenes/identify-$r-heldout.yaml --quiet --no-plots --out "$out/$r-heldout" --log "$out/$r-heldout.csv" | grep "simulated in"
  fi
  for method in elimination ols; do
    extra=()
    [ $method = ols ] && extra=(--no-elimination)
    echo "==== $robot: tauguard-identify ($method)"
    /usr/bin/time -f "%e s wall, %M kB" "$identify" --robot $robot --torque $torque "${extra[@]}" \
      --out "$out/$r-$method.yaml" "$out/$r-train.csv" > "$out/$r-$method-report.txt" 2> "$out/$r-$method-time.txt" ||
      { cat "$out/$r-$method-time.txt" >&2; exit 1; }
    head -1 "$out/$r-$method-report.txt"
    tail -1 "$out/$r-$method-time.txt"
    "$validate" --parameters "$out/$r-$method.yaml" "${truth[@]}" --heldout "$out/$r-heldout.csv" > "$out/$r-$method-validation.txt"
    grep -E "^[0-9]+ parameters|held-out|on the rows" "$out/$r-$method-validation.txt"
  done
done
echo "tables: $out/*-validation.txt"

shipped=robots/identified/lwr4_identified.yaml
if cmp -s "$out/lwr-elimination.yaml" "$shipped"; then
  echo "==== this run's LWR fit ($out/lwr-elimination.yaml) equals $shipped, the detector model lwr4_identified"
else
  echo "==== NOTE: this run's LWR fit differs from $shipped, from which lwr4_identified was generated;"
  echo "     to ship it: cp $out/lwr-elimination.yaml $shipped and cmake --build $build (the build regenerates lwr4_identified)"
fi
[ "${CAMPAIGN:-1}" = 0 ] && exit 0
for model in lwr4 lwr4_identified; do
  echo
  echo "==== detection campaign, detector model $model (host_sim/scenes/identified-lwr.yaml)"
  DETECTOR_MODEL=$model NO_BUILD=1 BUILD_DIR="$build" OUT="$out/campaign-$model" \
    TRAIN=host_sim/scenes/identified-lwr-train.yaml VALIDATE=host_sim/scenes/identified-lwr-validate.yaml \
    EVAL=host_sim/scenes/identified-lwr.yaml bash toolchain/sensitivity-lwr.sh | sed -n '/^==== 4/,$p'
done
