#!/usr/bin/env bash
# The call-graph bound of an image against what the image measured: runs tauguard-mcu-stack
# on the image's .ci files (no QEMU run: the measured figure is read from the log a bit-exact
# test left, "stack used N of M bytes") and fails unless bound >= measured.
#   tests/mcu/stack_bound_vs_measured.sh TOOL IMAGE_BUILD_DIR EXCEPTION_FRAME LOG
# IMAGE_BUILD_DIR is an image project's build directory (build/release/mcu/<core>); the
# plain image's objects are those of tauguard-replay, board_mps2 and firmware_robot.
# EXCEPTION_FRAME: 108 with an FPU (extended frame), 36 without.
set -euo pipefail
if [ $# -ne 4 ]; then
  echo "usage: $0 TOOL IMAGE_BUILD_DIR EXCEPTION_FRAME LOG" >&2
  exit 2
fi
tool=$1 dir=$2 frame=$3 log=$4
image=$dir/tauguard-replay.elf
# The reset handler's only indirect call runs the static constructors of .init_array: the
# bound may say it reaches nothing only while that section is empty.
init_array=$(arm-none-eabi-size -A "$image" | awk '$1 == ".init_array" { print $2 }')
if [ "${init_array:-0}" != 0 ]; then
  echo "$image: .init_array has $init_array bytes of constructors; name them with --indirect tauguard_reset_handler=..." >&2
  exit 1
fi
out=$("$tool" --elf "$image" --indirect tauguard_reset_handler= --exception-frame "$frame" \
  "$dir/CMakeFiles/tauguard-replay.dir" "$dir/CMakeFiles/board_mps2.dir" "$dir/CMakeFiles/firmware_robot.dir")
echo "$out"
bound=$(echo "$out" | sed -n 's/^from void tauguard_reset_handler(): \([0-9]*\) bytes$/\1/p')
measured=$(sed -n 's/.*stack used \([0-9]*\) of [0-9]* bytes.*/\1/p' "$log")
if [ -z "$bound" ] || [ -z "$measured" ]; then
  echo "no bound in the tool's output or no \"stack used\" in $log" >&2
  exit 1
fi
if [ "$bound" -lt "$measured" ]; then
  echo "NOT A BOUND: $bound bytes from the call graph, but the image used $measured ($log)" >&2
  exit 1
fi
echo "bound $bound >= measured $measured bytes ($log)"
