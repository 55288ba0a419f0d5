#!/usr/bin/env bash
# CI check of toolchain/sensitivity-lwr.sh on seconds of motion (tests/host_sim/data/
# sensitivity-ci*.yaml): the chain finishes, logs only the collision-free training runs,
# writes a calibration with the chosen per-family margins, and the evaluation's sensitivity
# tables have every family. Usage: sensitivity_chain_test.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=$1 out=$2
cd "$(dirname "$0")/../.."
fail() { echo "sensitivity_chain_test: $*" >&2; exit 1; }
printed=$(NO_BUILD=1 BUILD_DIR="$build" OUT="$out" TRAIN=tests/host_sim/data/sensitivity-ci-train.yaml \
  VALIDATE=tests/host_sim/data/sensitivity-ci-train.yaml VALIDATE_SEED=102 \
  EVAL=tests/host_sim/data/sensitivity-ci.yaml MARGINS="0.1 1" SIM_ARGS="--min-tail 1" bash toolchain/sensitivity-lwr.sh) ||
  fail "the chain failed"
echo "$printed"
[ "$(ls "$out"/train-logs/*.csv | wc -l)" = 2 ] || fail "expected 2 training logs"
grep -q "margin of the constant family" "$out/sensitivity-calibration.yaml" || fail "no per-family margin note in the calibration"
md=$out/eval/sensitivity-ci_sensitivity.md csv=$out/eval/sensitivity-ci_sensitivity.csv
[ -f "$md" ] && [ -f "$csv" ] || fail "no sensitivity tables"
for f in constant constant_sensor time_variant velocity velocity_sensor decision; do
  grep -q "^$f,all,all,4," "$csv" || fail "family $f: no 'all' row with 4 collisions in $csv"
done
grep -q "Goal (issue 6)" <<<"$printed" || fail "the goal line was not printed"
echo "sensitivity_chain_test: ok"
