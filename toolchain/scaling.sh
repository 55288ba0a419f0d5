#!/usr/bin/env bash
# The scaling figures of docs/results/scaling.md (issue 22): against the number of joints n,
# random serial revolute arms of n = 2 to 12 joints (tests/benchmarks/make_random_arm, one
# fixed seed) and the shipped lwr4, puma560, ur5e and panda, it measures
#   - tauguard-gen's wall time on the robot's detector file (best of 3), and its derivation phase;
#   - the operation counts of observer_terms and observer_and_model_terms, double and fixed;
#   - the proven error bounds: the largest output bound of observer_terms_fx and of
#     observer_and_model_terms_fx (<robot>_model_fx_report.json);
#   - the host time per detector step with every family on every joint, fixed point and double
#     (bench_step_<robot>, the median of 5 runs of 20 000 steps), and the build time of that
#     program (the robot's generated model compiled); above TAUGUARD_SCALING_DOUBLE_MAX_N
#     joints (default 8) the fixed point alone (bench_step_fixed_<robot>), since the double
#     <robot>_model.cpp, with its regressors, then takes many minutes to compile;
#   - the Cortex-M4F instructions per step under qemu-system-arm -icount (the stages image of
#     toolchain/mcu built for the robot, on the first 2 000 cycles of bench_step's inputs,
#     checked bit-exact against the host first);
# prints one table, fits the exponent b of each cost ~ a n^b over the random arms (least
# squares on log-log) and draws the plot (gnuplot: BUILD_DIR/scaling/scaling.png, and a text
# rendering on stdout). A benchmark, not a test: timings vary with the machine's load.
#   bash toolchain/scaling.sh [BUILD_DIR]      (default build/release, configured)
# Environment: TAUGUARD_SCALING_SEED (default 1), TAUGUARD_SCALING_MAX_N (default 12),
# TAUGUARD_SCALING_DOUBLE_MAX_N (default 8), TAUGUARD_SCALING_MCU=0 to skip the images.
# The random arms are added to a second host build, BUILD_DIR/scaling/host, configured with
# -DTAUGUARD_EXTRA_ROBOTS (docs/detector-file.md), so that BUILD_DIR's own programs do not
# carry them; only the bench_step programs are built there.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
seed=${TAUGUARD_SCALING_SEED:-1}
max_n=${TAUGUARD_SCALING_MAX_N:-12}
with_mcu=${TAUGUARD_SCALING_MCU:-1}
double_max_n=${TAUGUARD_SCALING_DOUBLE_MAX_N:-8}
shipped="lwr4 puma560 ur5e panda"
jobs=2
shift_n=3  # qemu -icount shift: 8 ns per instruction (toolchain/mcu/bench-icount.sh)

fail() { echo "scaling.sh: $*" >&2; exit 2; }
stage() { echo "== $* ($(date -u +%H:%M:%S))" >&2; }
[ -f "$build/CMakeCache.txt" ] || fail "$build is not a configured build (run: cmake --preset release)"
command -v python3 >/dev/null || fail "python3 is missing (bash toolchain/install-deps.sh)"
command -v gnuplot >/dev/null || fail "gnuplot is missing (bash toolchain/install-deps.sh installs it)"
if [ "$with_mcu" = 1 ]; then
  if ! command -v arm-none-eabi-g++ >/dev/null || ! command -v qemu-system-arm >/dev/null; then
    echo "scaling.sh: arm-none-eabi-g++ or qemu-system-arm missing: no M4F column (bash toolchain/install-deps.sh)" >&2
    with_mcu=0
  fi
fi
build=$(cd "$build" && pwd)
work=$build/scaling
host=$work/host
mkdir -p "$work/arms" "$work/gen" "$work/replay" "$work/logs"
data=$work/scaling.tsv
log=$work/logs

randoms=()
for n in $(seq 2 "$max_n"); do randoms+=("random${n}_s${seed}"); done

stage "build: tauguard-gen, make_random_arm, the MCU host tools, bench_step of the shipped robots in $build"
targets=(tauguard-gen make_random_arm)
for r in $shipped; do targets+=("bench_step_$r"); done
[ "$with_mcu" = 1 ] && targets+=(tauguard-mcu-compare tauguard-mcu-icount)
cmake --build "$build" -j"$jobs" --target "${targets[@]}" >"$log/build.log" 2>&1 || fail "build failed: $log/build.log"
gen=$build/bin/tauguard-gen

stage "random arms: n = 2 to $max_n, seed $seed, in $work/arms"
extra=()
for n in $(seq 2 "$max_n"); do
  "$build/tests/make_random_arm" --dof "$n" --seed "$seed" --out "$work/arms" >>"$log/arms.log"
  extra+=("$work/arms/random${n}_s${seed}_detector.yaml")
done
detector_file() {  # robot -> its detector file
  case $1 in random*) echo "$work/arms/$1_detector.yaml" ;; *) echo "robots/$1_detector.yaml" ;; esac
}
description_file() {  # robot -> the description its detector file names (relative to that file)
  local file
  file=$(detector_file "$1")
  echo "$(dirname "$file")/$(sed -n 's/^description:[ \t]*//p' "$file" | head -1)"
}

stage "generator: best of 3 per robot"
# One line per robot: robot n gen_ms derivation_s base ot_d omt_d ot_fx omt_fx ot_bound omt_bound
: >"$work/gen.tsv"
for r in "${randoms[@]}" $shipped; do
  file=$(detector_file "$r")
  best=""
  for run in 1 2 3; do
    t0=$(date +%s%N)
    "$gen" --quiet --detector "$file" --out "$work/gen" || fail "tauguard-gen failed on $file"
    t1=$(date +%s%N)
    ms=$(( (t1 - t0) / 1000000 ))
    if [ -z "$best" ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
  done
  "$gen" --detector "$file" --out "$work/gen" >"$log/gen-$r.txt"
  python3 toolchain/scaling_report.py gen-line "$r" "$best" "$log/gen-$r.txt" "$work/gen/$r/${r}_model_fx_report.json" \
    >>"$work/gen.tsv"
  echo "  $r: $best ms" >&2
done

stage "host step: bench_step_<robot> (the random arms in $host, -DTAUGUARD_EXTRA_ROBOTS)"
extra_list=$(IFS=';'; echo "${extra[*]}")
cmake -S . -B "$host" -G Ninja -DCMAKE_BUILD_TYPE=Release "-DTAUGUARD_EXTRA_ROBOTS=$extra_list" >"$log/host-configure.log" 2>&1 ||
  fail "configuring $host failed: $log/host-configure.log"
# What every bench_step shares (the generator, every robot's files, the replay writer) first,
# so that each robot's build time below is the compile of its own generated model.
cmake --build "$host" -j"$jobs" --target tauguard_generated_robots bench_step_replay >"$log/host-build.log" 2>&1 ||
  fail "building the generator and the robots' files in $host failed: $log/host-build.log"
: >"$work/host.tsv"
for r in "${randoms[@]}" $shipped; do
  case $r in random*) dir=$host ;; *) dir=$build ;; esac
  bench=bench_step_$r
  n=$(sed -n 's/^random\([0-9]*\)_.*/\1/p' <<<"$r")
  if [ -n "$n" ] && [ "$n" -gt "$double_max_n" ]; then bench=bench_step_fixed_$r; fi
  t0=$(date +%s%N)
  cmake --build "$dir" -j"$jobs" --target "$bench" >"$log/build-$bench.log" 2>&1 ||
    fail "building $bench failed: $log/build-$bench.log"
  t1=$(date +%s%N)
  line=$("$dir/tests/$bench" --description "$(description_file "$r")" --replay "$work/replay/$r" --cycles 2000) ||
    fail "$bench failed"
  echo "  $line (build $(( (t1 - t0) / 1000000000 )) s)" >&2
  echo "$line build_s $(( (t1 - t0) / 1000000000 ))" >>"$work/host.tsv"
done

: >"$work/mcu.tsv"
if [ "$with_mcu" = 1 ]; then
  stage "M4F: the stages image per robot (toolchain/mcu), qemu -icount shift=$shift_n"
  for r in "${randoms[@]}" $shipped; do
    case $r in random*) robots_dir=$host/generated/robots ;; *) robots_dir=$build/generated/robots ;; esac
    mcu=$work/mcu/$r
    if ! { cmake -S toolchain/mcu -B "$mcu" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$PWD/toolchain/cmake/cortex-m4f.cmake" \
             -DCMAKE_BUILD_TYPE=Release -DTAUGUARD_GENERATED_ROBOTS_DIR="$robots_dir" -DTAUGUARD_MCU_ROBOT="$r" &&
           cmake --build "$mcu" -j"$jobs" --target tauguard-replay-stages; } >"$log/mcu-$r.log" 2>&1; then
      echo "  $r: the image did not build ($log/mcu-$r.log)" >&2
      echo "$r image_failed" >>"$work/mcu.tsv"
      continue
    fi
    out=$work/replay/$r.m4f.tgout
    if ! bash toolchain/mcu/replay-compare.sh "$build/bin/tauguard-mcu-compare" mps2-an386 "$mcu/tauguard-replay-stages.elf" \
           "$work/replay/$r.tgin" "$work/replay/$r.expected.tgout" "$out" "$shift_n" >"$log/qemu-$r.log" 2>&1; then
      echo "  $r: not bit-exact with the host or QEMU failed ($log/qemu-$r.log)" >&2
      echo "$r not_bit_exact" >>"$work/mcu.tsv"
      continue
    fi
    counts=$("$build/bin/tauguard-mcu-icount" "$shift_n" "$out" | tail -n +2 | head -1)
    echo "  $r: $(grep -m1 '^bit-exact' "$log/qemu-$r.log"); $counts" >&2
    echo "$r ok $counts" >>"$work/mcu.tsv"
  done
fi

stage "table, fits, plot"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average $(cut -d' ' -f1-3 /proc/loadavg); $(date -u '+%Y-%m-%d %H:%M UTC'); commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- . || echo ' (with local changes)'); seed $seed"
python3 toolchain/scaling_report.py report "$work"
