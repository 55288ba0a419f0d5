#!/usr/bin/env bash
# The long fuzzing runs, benchmarks rather than CI tests: builds a libFuzzer target in
# BUILD_DIR and runs it for at least 10^7 executions under ASan and UBSan from its seeds,
# then prints the executions and the coverage.
#   fri   the FRI datagram codec (hal/fri/, tests/fri/fuzz/)
#   can   the CAN receiving path (hal/can/, tests/hal/fuzz/)
#
#   bash toolchain/fuzz.sh fri|can [BUILD_DIR] [RUNS]     (defaults: build/release, 10000000)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
which="${1:-}"
build="${2:-$root/build/release}"
runs="${3:-10000000}"
case "$which" in
  fri) fuzzer=fuzz_fri_parser; seeder=fuzz_fri_make_seeds; dir="$build/tests/fri" ;;
  can) fuzzer=fuzz_can_receiver; seeder=fuzz_can_make_seed; dir="$build/tests/hal" ;;
  *) echo "usage: bash toolchain/fuzz.sh fri|can [BUILD_DIR] [RUNS]" >&2; exit 2 ;;
esac
cmake --build "$build" --target "$fuzzer" "$seeder" -j2
work="$(mktemp -d)"
seeds="$work/seeds"
corpus="$work/corpus"
mkdir -p "$seeds" "$corpus"
trap 'rm -rf "$work"' EXIT
if [ "$which" = can ]; then "$dir/$seeder" "$seeds/clean_cycle"; else "$dir/$seeder" "$seeds"; fi
log="$work/fuzz.log"
start=$(date +%s)
"$dir/fuzz/$fuzzer" -runs="$runs" -seed=1 -max_len=1024 -print_final_stats=1 "$corpus" "$seeds" 2>"$log" || {
  tail -40 "$log" >&2
  echo "fuzz-$which: the fuzzer failed (above)" >&2
  exit 1
}
end=$(date +%s)
done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 | tr '\t' ' ')
execs=$(grep -E 'stat::number_of_executed_units' "$log" | awk '{print $2}')
echo "fuzz-$which: $execs executions in $((end - start)) s, no crash under ASan+UBSan"
echo "fuzz-$which: final: $done_line"
echo "fuzz-$which: corpus $(ls "$corpus" | wc -l) inputs; cov = edges covered, ft = features (libFuzzer's coverage)"
