#!/usr/bin/env bash
# The thesis's Chapter 3 comparison (Section 3.6, Tables 3.2 and 3.3) rerun: installs what
# is missing, builds tauguard-em and tauguard-sim, computes the estimation metric EM[q]
# (eq. 3.28, 3.32) of the three ch3 trajectories (host_sim/trajectories/ch3_lwr_trajectory*.yaml,
# joints 1, 2, 4 weighted 1, the band of robots/lwr4_model_band.yaml), runs the three ch3
# scenes (host_sim/scenes/ch3-lwr-*.yaml) and takes the mean detection delay of the
# model-based thresholds from their events CSV; prints one table with the thesis's numbers
# beside ours and the rankings, and writes it to build/results/ch3-lwr/ch3_comparison.md.
# docs/calibration-metric.md, explains the columns.
#
# TAUGUARD_BUILD_DIR=DIR uses an already configured build directory instead of the release
# preset's build/release (for a second build tree beside it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/install-deps.sh
if [ -n "${TAUGUARD_BUILD_DIR:-}" ]; then
  build=$TAUGUARD_BUILD_DIR
  cmake --build "$build" --target tauguard-em tauguard-sim
else
  build=build/release
  cmake --preset release >/dev/null
  cmake --build --preset release --target tauguard-em tauguard-sim
fi
em=$build/bin/tauguard-em
sim=$build/bin/tauguard-sim
out=build/results/ch3-lwr
mkdir -p "$out"

# The thesis's numbers: Table 3.2 (EM) and Table 3.3 (average detection delay, s), as in
# ../shared/reference/thesis-data.yaml (lwr4.ch3_results).
thesis_em=(19.422 19.433 20.668)
thesis_delay_ms=(14 13 20)

em_value() {  # trajectory number, extra options: the "EM = x" of tauguard-em
  local k=$1
  shift
  "$em" --robot robots/lwr4.yaml --trajectory "host_sim/trajectories/ch3_lwr_trajectory$k.yaml" --joints 1,2,4 "$@" |
    awk '$1 == "EM" && $2 == "=" { print $3 }'
}

# "1 < 2 < 3" from three values (smaller first; "=" for equal values as printed).
ranking() {
  printf '%s 1\n%s 2\n%s 3\n' "$1" "$2" "$3" | sort -g -s -k1,1 |
    awk 'NR == 1 { s = $2; prev = $1; next } { s = s ($1 == prev ? " = " : " < ") $2; prev = $1 } END { print s }'
}

ours_em=() ours_em_held=() ours_delay_ms=() ours_detected=() ours_false=()
for k in 1 2 3; do
  echo "==== tauguard-em ch3_lwr_trajectory$k.yaml, tauguard-sim host_sim/scenes/ch3-lwr-$k.yaml --out $out/ch3-lwr-$k"
  ours_em+=("$(em_value "$k")")
  ours_em_held+=("$(em_value "$k" --held-joints 3,5,6,7)")
  "$sim" "host_sim/scenes/ch3-lwr-$k.yaml" --out "$out/ch3-lwr-$k" --no-plots --quiet >/dev/null
  events=$out/ch3-lwr-$k/ch3-lwr-${k}_events.csv
  summary=$out/ch3-lwr-$k/ch3-lwr-${k}_summary.csv
  # events CSV: collision,link,kind,start_s,end_s,peak_force_N,peak_joint_torque_Nm,family,detected,delay_s,...
  ours_delay_ms+=("$(awk -F, '$8 == "model_based" && $9 == 1 { s += $10; n++ } END { if (n) printf "%.1f", 1000 * s / n; else print "-" }' "$events")")
  ours_detected+=("$(awk -F, '$8 == "model_based" { n++; d += $9 } END { printf "%d of %d", d, n }' "$events")")
  # summary CSV: family,collisions,detected,missed,false_alarms,...
  ours_false+=("$(awk -F, '$1 == "model_based" { print $5 }' "$summary")")
done

report=$out/ch3_comparison.md
{
  echo "| trajectory | EM (ours, N m s) | EM, held joints' rates exact (ours) | EM (thesis, Table 3.2) | mean model-based delay (ours, ms) | detected (ours) | false alarms (ours, 8 s) | mean delay (thesis, Table 3.3, ms) |"
  echo "|---|---|---|---|---|---|---|---|"
  for i in 0 1 2; do
    echo "| $((i + 1)) | ${ours_em[$i]} | ${ours_em_held[$i]} | ${thesis_em[$i]} | ${ours_delay_ms[$i]} | ${ours_detected[$i]} | ${ours_false[$i]} | ${thesis_delay_ms[$i]} |"
  done
  echo
  echo "Rankings (smaller first):"
  echo
  echo "- EM, ours: $(ranking "${ours_em[@]}")"
  echo "- EM, ours with held joints' rates exact: $(ranking "${ours_em_held[@]}")"
  echo "- EM, thesis: $(ranking "${thesis_em[@]}")"
  echo "- mean model-based delay, ours: $(ranking "${ours_delay_ms[@]}")"
  echo "- mean delay, thesis: $(ranking "${thesis_delay_ms[@]}")"
} >"$report"
echo
cat "$report"
echo
echo "written: $report, the scenes' tables in $out/ch3-lwr-{1,2,3}/"
