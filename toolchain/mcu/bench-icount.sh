#!/usr/bin/env bash
# The Cortex-M figures of docs/mcu.md, outside CI: every image replays whole scenes under
# qemu-system-arm -icount (bit-exact against the host build, as in CI) and the instructions
# per detector step are printed per core (min, median, p99, max, mean, and the medians of the
# generated model's three functions and of the rest of the step): the stages image
# (toolchain/replay/timed_model.hpp), itself checked bit-exact here.
#   bash toolchain/mcu/bench-icount.sh [BUILD_DIR]     (default build/release)
# BUILD_DIR is a configured host build; the images and host programs are built in it first.
# Recordings: ch5-lwr and ch4-lwr whole with the scenes' own families, and 3 s of ch4-lwr
# with every family on every joint (the upper end of a step's cost) and with every family
# but the model-based one on every joint (the issue's second goal).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
shift_n=3  # 8 ns per instruction: one 40 ns timer tick is 5 instructions
bin=$build/bin
work=$build/tests/mcu/bench
mkdir -p "$work"
cmake --build "$build" --target tauguard-mcu-record tauguard-mcu-compare tauguard-mcu-icount \
  mcu_image_m3 mcu_image_m4f mcu_image_m7 >/dev/null
declare -A board=([m3]=mps2-an385 [m4f]=mps2-an386 [m7]=mps2-an500)

record() {  # name scene [options]
  local name=$1 scene=$2
  shift 2
  "$bin/tauguard-mcu-record" "$scene" "$work/$name.tgin" "$work/$name.expected.tgout" "$@" 2>/dev/null
}
record ch5-lwr host_sim/scenes/ch5-lwr.yaml
record ch4-lwr host_sim/scenes/ch4-lwr.yaml
record ch4-lwr-3s-all host_sim/scenes/ch4-lwr.yaml --duration 3 --all-families
record ch4-lwr-3s-no-model host_sim/scenes/ch4-lwr.yaml --duration 3 --all-families --without model_based

echo "date: $(date -u '+%Y-%m-%d %H:%M UTC'); host: $(nproc) cores, $(uname -m); $(qemu-system-arm --version | head -1)"
echo "instructions per detector step (-icount shift=$shift_n)"
for name in ch5-lwr ch4-lwr ch4-lwr-3s-all ch4-lwr-3s-no-model; do
  files=()
  for core in m3 m4f m7; do
    out=$work/$name.$core.tgout
    bash toolchain/mcu/replay-compare.sh "$bin/tauguard-mcu-compare" "${board[$core]}" \
      "$build/mcu/$core/tauguard-replay-stages.elf" "$work/$name.tgin" "$work/$name.expected.tgout" "$out" "$shift_n" \
      | grep -E "^(qemu|bit-exact|DIFFERENT)|stack used"
    files+=("$out")
  done
  echo "== $name"
  "$bin/tauguard-mcu-icount" "$shift_n" "${files[@]}"
done
