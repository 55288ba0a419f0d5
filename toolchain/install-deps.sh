#!/usr/bin/env bash
# Installs the Debian 12 packages tauguard builds with, only those that are missing.
# Runs apt-get directly as root, through sudo otherwise. Idempotent: a second run installs
# nothing and does not touch the network.
set -euo pipefail

# One list for the host build, the Cortex-M images and their tests; every entry is a
# Debian 12 package name.
packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev libginac-dev liborocos-kdl-dev liburdfdom-dev libyaml-cpp-dev libssl-dev
  libnlopt-cxx-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  # The main job's report page opened in a real browser by a test (tests/report/): Debian's
  # Chromium, its WebDriver and the Selenium bindings that drive it.
  chromium chromium-driver python3-selenium
  # libFuzzer targets (tests/fri/fuzz/): Debian's clang and its compiler-rt (libFuzzer,
  # ASan and UBSan runtimes).
  clang-14 libclang-rt-14-dev
  # The Cortex-M images and their emulator (docs/mcu.md): the cross compiler, newlib (C
  # library and, through libstdc++-arm-none-eabi-newlib, the C++ headers the firmware
  # includes), and QEMU's mps2 boards.
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "tauguard: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "tauguard: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update
"${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
