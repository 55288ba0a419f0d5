#!/usr/bin/env bash
# The long fuzzing run of the FRI datagram codec (hal/fri/), a benchmark, not a CI test:
# builds the libFuzzer target (tests/fri/fuzz/fuzz.cmake) in BUILD_DIR and runs it for at
# least 10^7 executions under ASan and UBSan, then prints the executions and the coverage.
#
#   bash toolchain/fuzz-fri.sh [BUILD_DIR] [RUNS]     (defaults: build/release, 10000000)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/release}"
runs="${2:-10000000}"
cmake --build "$build" --target fuzz_fri_parser fuzz_fri_make_seeds -j2
dir="$build/tests/fri"
work="$(mktemp -d)"
seeds="$work/seeds"
corpus="$work/corpus"
mkdir -p "$seeds" "$corpus"
trap 'rm -rf "$work"' EXIT
"$dir/fuzz_fri_make_seeds" "$seeds"
log="$work/fuzz.log"
start=$(date +%s)
"$dir/fuzz/fuzz_fri_parser" -runs="$runs" -seed=1 -max_len=1024 -print_final_stats=1 "$corpus" "$seeds" 2>"$log" || {
  tail -40 "$log" >&2
  echo "fuzz-fri: the fuzzer failed (above)" >&2
  exit 1
}
end=$(date +%s)
done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 | tr '\t' ' ')
execs=$(grep -E 'stat::number_of_executed_units' "$log" | awk '{print $2}')
echo "fuzz-fri: $execs executions in $((end - start)) s, no crash under ASan+UBSan"
echo "fuzz-fri: final: $done_line"
echo "fuzz-fri: corpus $(ls "$corpus" | wc -l) inputs; cov = edges covered, ft = features (libFuzzer's coverage)"
