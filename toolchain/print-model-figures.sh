#!/usr/bin/env bash
# Prints the figures of docs/results/figures.md: generator wall time per robot, operation counts of
# every generated function, and host time per call of the generated LWR functions beside
# orocos KDL (Google Benchmark), and for the fixed-point functions their proven bounds beside the
# largest errors measured over 10^6 states. A benchmark, not a test: timings vary with the machine.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tauguard-gen bench_model fixed_accuracy >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u +%Y-%m-%d)"
echo
echo "generator wall time (derivation, emission, writing; best of 3 runs):"
for robot in lwr4 lwr4_zero_pattern puma560; do
  best=""
  for run in 1 2 3; do
    t0=$(date +%s%N)
    ./build/release/bin/tauguard-gen --quiet --robot "robots/$robot.yaml" --out build/release/generated
    t1=$(date +%s%N)
    ms=$(( (t1 - t0) / 1000000 ))
    if [ -z "$best" ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
  done
  printf '  %-18s %6d ms\n' "$robot" "$best"
done
for robot in lwr4 lwr4_zero_pattern puma560; do
  echo
  echo "operation counts, $robot:"
  ./build/release/bin/tauguard-gen --robot "robots/$robot.yaml" | sed -n '/^generated functions/,$p' | tail -n +2
done
echo
echo "host time per call, LWR (generated double code and KDL ChainDynParam, same inputs, same run):"
./build/release/tests/bench_model --benchmark_min_time=0.5 2>&1 | grep -v "WARNING"
echo
echo "fixed-point functions (from the generator):"
for robot in lwr4 lwr4_zero_pattern puma560; do
  echo "  $robot:"
  ./build/release/bin/tauguard-gen --robot "robots/$robot.yaml" --out build/release/generated |
    sed -n '/^fixed-point functions/,/theta_b: bound/p' | tail -n +2
done
echo
echo "largest measured error against the proven bound (10^6 random states and the range corners):"
./build/release/tests/fixed_accuracy
