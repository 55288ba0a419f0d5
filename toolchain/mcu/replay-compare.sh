#!/usr/bin/env bash
# One target-in-the-loop check: the image replays INPUTS under QEMU, and its outputs must be
# bit-for-bit the host build's (EXPECTED), or the first differing cycle and field is printed
# and the exit status is 1. The image's UART log is also written to ACTUAL.log.
#   toolchain/mcu/replay-compare.sh COMPARE BOARD IMAGE INPUTS.tgin EXPECTED.tgout ACTUAL.tgout [ICOUNT_SHIFT]
# COMPARE is the host program tauguard-mcu-compare (tests/mcu/CMakeLists.txt builds it).
set -euo pipefail
if [ $# -lt 6 ]; then
  echo "usage: $0 COMPARE BOARD IMAGE INPUTS.tgin EXPECTED.tgout ACTUAL.tgout [ICOUNT_SHIFT]" >&2
  exit 2
fi
compare=$1 board=$2 image=$3 inputs=$4 expected=$5 actual=$6
shift 6
rm -f "$actual" "$actual.log"
start=$(date +%s%N)
# The image's log (board, cycles, measured stack) is kept as ACTUAL.log for
# tests/mcu/stack_bound_vs_measured.sh.
bash "$(dirname "$0")/run-qemu.sh" "$board" "$image" "$inputs" "$actual" "$@" | tee "$actual.log"
end=$(date +%s%N)
echo "qemu $board: $(( (end - start) / 1000000 )) ms"
exec "$compare" "$expected" "$actual"
