#!/usr/bin/env bash
# Reproduces the thesis's Chapter 4 comparison (Table 4.3) in simulation (issue 6;
# docs/results/calibration.md, "Results: ch4-lwr"):
#   1. collision-free random quintic motion of the ch4-lwr robot (host_sim/scenes/
#      ch4-lwr-free.yaml, the ch4-lwr trajectory without its collisions) and of the same
#      robot on other set points (ch4-lwr-free-eval.yaml), each logged with tauguard-sim --log;
#   2. tauguard-calibrate fits, on joints 1-4 (the joints the motion moves), the constant
#      bands on r and r_s (eq. 5.32) and the velocity-based ones on r and r_s (eq. 4.45,
#      4.46) on the first log, and checks them on the second; twice: as one problem through
#      eq. 4.21 (section 4.5.2, the thesis's way) and as the two problems apart;
#   3. ch4-lwr, with its 18 pushes on link 2 and 6 head strikes, rerun with each calibration
#      and the four families (constant, constant_sensor, velocity, velocity_sensor) on joints
#      1-4; the 18 pushes are tabled beside Table 4.3's counts.
# BUILD_DIR (default build/release, configured with the release preset if missing) can be set.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${BUILD_DIR:-build/release}
if [ "$build" = build/release ] && [ ! -f build/release/build.ninja ]; then
  bash toolchain/install-deps.sh
  cmake --preset release >/dev/null
fi
cmake --build "$build" --target tauguard-sim tauguard-calibrate
out=build/results/calibrate-ch4-lwr
mkdir -p "$out"
sim=$build/bin/tauguard-sim
cal=$build/bin/tauguard-calibrate

echo "==== collision-free logs"
"$sim" host_sim/scenes/ch4-lwr-free.yaml --quiet --no-plots --out "$out/free" --log "$out/ch4-lwr-free.csv" | tail -1
"$sim" host_sim/scenes/ch4-lwr-free-eval.yaml --quiet --no-plots --out "$out/free-eval" --log "$out/ch4-lwr-free-eval.csv" | tail -1

# ch4-lwr with the calibrated families instead of its own: the same file with another name,
# the four compared families on joints 1-4, and its relative paths made absolute (it is
# written outside host_sim/scenes/), so the collisions stay defined in one place.
scene=$out/ch4-lwr-calibrated.yaml
sed -e 's/^name: ch4-lwr$/name: ch4-lwr-calibrated/' \
    -e "s|^robot: \.\./\.\./|robot: $root/|" \
    -e "s|^trajectory: \.\./|trajectory: $root/host_sim/|" \
    -e 's/^  families: .*/  families: {constant: [1, 2, 3, 4], constant_sensor: [1, 2, 3, 4], velocity: [1, 2, 3, 4], velocity_sensor: [1, 2, 3, 4]}/' \
    host_sim/scenes/ch4-lwr.yaml >"$scene"
grep -q '^name: ch4-lwr-calibrated$' "$scene" && grep -q 'velocity_sensor: \[1, 2, 3, 4\]' "$scene" ||
  { echo "calibrate-ch4-lwr.sh: could not derive $scene from host_sim/scenes/ch4-lwr.yaml" >&2; exit 1; }

# Table 4.3 (thesis, section 4.5.3): 18 collisions "by an individual's forearm colliding with
# the second joint"; detected 18 of 18 by the velocity-based thresholds on r_s and on r,
# 13 of 18 by the constant ones on r_s (collisions 2, 5, 8, 13, 18 missed) and 9 of 18 on r
# (collisions 2, 4, 5, 6, 7, 8, 12, 17, 18 missed); no false alarm is reported.
pushes_table() {  # events.csv -> the 18 pushes (kind ramp) with each family's delay, and the counts
  awk -F, '
    NR > 1 && $3 == "ramp" {
      if (!($1 in seen)) { seen[$1] = ++n; id[n] = $1; force[n] = $6; torque[n] = $7 }
      k = seen[$1]; cell[k, $8] = $9 == 1 ? sprintf("%.0f", $10 * 1000) : "missed"; if ($9 == 1) hits[$8]++
    }
    END {
      split("velocity_sensor constant_sensor velocity constant", fam, " ")
      print "| push | collision | peak force (N) | peak joint torque (N m) | velocity_sensor (ms) | constant_sensor (ms) | velocity (ms) | constant (ms) |"
      print "|---|---|---|---|---|---|---|---|"
      for (k = 1; k <= n; ++k) {
        line = "| " k " | " id[k] " | " force[k] " | " torque[k]
        for (f = 1; f <= 4; ++f) line = line " | " cell[k, fam[f]]
        print line " |"
      }
      print ""
      print "| | velocity-based, r_s | constant, r_s | velocity-based, r | constant, r |"
      print "|---|---|---|---|---|"
      printf "| detected (ours, of %d pushes) | %d | %d | %d | %d |\n", n, hits["velocity_sensor"], hits["constant_sensor"], hits["velocity"], hits["constant"]
      print "| detected (thesis, Table 4.3, of 18) | 18 | 13 | 18 | 9 |"
    }' "$1"
}

# Two velocity-based fits: the thesis's one problem through eq. 4.21 (gamma = gamma_s,
# eq. 4.47), and eq. 4.45 and 4.46 apart (docs/calibration.md says why both are shown).
for problem in combined separate; do
  calfile=$out/ch4-lwr-calibration-$problem.yaml
  echo
  echo "==== tauguard-calibrate --train ch4-lwr-free.csv --eval ch4-lwr-free-eval.csv --joints 1,2,3,4 --velocity-problem $problem"
  "$cal" --robot lwr4 --train "$out/ch4-lwr-free.csv" --eval "$out/ch4-lwr-free-eval.csv" --joints 1,2,3,4 \
    --velocity-problem "$problem" --out "$calfile" --emit-header "$out/lwr4_calibration_$problem.hpp"
  echo
  echo "==== tauguard-sim ch4-lwr (constant and velocity-based families on joints 1-4) --calibration $calfile"
  "$sim" "$scene" --no-plots --quiet --out "$out/ch4-lwr-$problem" --calibration "$calfile" >/dev/null
  cat "$out/ch4-lwr-$problem/ch4-lwr-calibrated_results.md"
  echo
  echo "==== the 18 pushes on link 2 against Table 4.3 ($problem velocity-based fit)"
  pushes_table "$out/ch4-lwr-$problem/ch4-lwr-calibrated_events.csv" | tee "$out/ch4-lwr-$problem/pushes.md"
  echo
  echo "false alarms over the collision-free time (the thesis reports none):"
  awk -F, 'NR > 1 { printf "  %-16s %d (%.1f per hour)\n", $1, $5, $6 }' "$out/ch4-lwr-$problem/ch4-lwr-calibrated_summary.csv"
done
echo "results under $out"
