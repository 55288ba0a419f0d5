#!/usr/bin/env bash
# Every test: installs what is missing, then builds and runs the GoogleTest suites twice,
# in the release build and in the AddressSanitizer + UndefinedBehaviorSanitizer build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/install-deps.sh
jobs=$(nproc)
for preset in release asan; do
  echo "==== $preset build"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  echo "==== $preset tests"
  ctest --preset "$preset" -j "$jobs"
done
