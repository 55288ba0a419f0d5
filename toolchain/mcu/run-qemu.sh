#!/usr/bin/env bash
# The QEMU runner: runs a replay image on its mps2 board with semihosting file I/O.
#   toolchain/mcu/run-qemu.sh BOARD IMAGE INPUTS.tgin OUTPUTS.tgout [ICOUNT_SHIFT]
# BOARD is mps2-an385, mps2-an386 or mps2-an500. With ICOUNT_SHIFT every instruction takes
# 2^SHIFT ns of virtual time (-icount shift=N), which makes the image's timer an instruction
# counter (docs/mcu.md). The image's UART 0 is this script's stdout; QEMU's exit code is the
# image's (toolchain/replay/replay_main.cpp lists them). Paths must not contain commas or
# spaces (QEMU's option syntax and the semihosting command line split on them).
# TAUGUARD_QEMU_TIMEOUT (seconds, default 900) bounds a run that hangs.
set -euo pipefail
if [ $# -lt 4 ] || [ $# -gt 5 ]; then
  echo "usage: $0 BOARD IMAGE INPUTS.tgin OUTPUTS.tgout [ICOUNT_SHIFT]" >&2
  exit 2
fi
board=$1 image=$2 inputs=$3 outputs=$4
for p in "$inputs" "$outputs"; do
  case "$p" in *,* | *' '*) echo "$0: path with a comma or space: $p" >&2; exit 2 ;; esac
done
icount=()
if [ $# -eq 5 ]; then icount=(-icount "shift=$5"); fi
exec timeout "${TAUGUARD_QEMU_TIMEOUT:-900}" qemu-system-arm -M "$board" -nographic -monitor none -serial stdio \
  "${icount[@]}" -kernel "$image" \
  -semihosting-config "enable=on,target=native,arg=replay,arg=$inputs,arg=$outputs"
