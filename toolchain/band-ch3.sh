#!/usr/bin/env bash
# The thesis's Table 3.1 procedure (Section 3.6.1: white noise added to the trajectory, the
# 5th-order Butterworth velocity and acceleration filter, eq. 3.18) rerun with tauguard-band
# on the three ch3 trajectories (host_sim/trajectories/ch3_lwr_trajectory{1,2,3}.yaml, LWR,
# joints 1, 2, 4 moving) and printed beside Table 3.1 and beside the shipped, thesis-derived
# robots/lwr4_model_band.yaml. Writes build/results/band-ch3/: one band file per trajectory,
# one over all three (lwr4_model_band.yaml, what a user would regenerate with), and the
# table (band_ch3.md). Changes nothing under robots/ or firmware/generated/.
# docs/calibration-band.md, explains the columns.
#
# TAUGUARD_BUILD_DIR=DIR uses an already configured build directory instead of the release
# preset's build/release. BAND_NOISE overrides the noise options (default below).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${TAUGUARD_BUILD_DIR:-}" ]; then
  build=$TAUGUARD_BUILD_DIR
  cmake --build "$build" --target tauguard-band
else
  bash toolchain/install-deps.sh
  build=build/release
  cmake --preset release >/dev/null
  cmake --build --preset release --target tauguard-band
fi
band=$build/bin/tauguard-band
out=build/results/band-ch3
mkdir -p "$out"
# The thesis gives no noise level. Ours, ASSUMED: host_sim's encoder (2^20 counts/rev) and
# white noise of 1e-5 rad (about two encoder counts). Seeds: trajectory k gets 1 + (k - 1),
# in its own run as in the run over all three (tauguard-band gives trajectory k seed + k).
noise=${BAND_NOISE:---encoder-counts 1048576 --noise-sigma 1e-5}
filter=butterworth5_20hz_1khz

# Thesis Table 3.1 (V. Sotoudehnejad, 2013, p. 73 of the thesis's Chapter 3), B_Q~ of
# trajectories 1, 2, 3, rows as printed: qdd1, qdd2, qdd4, qd1qd2, qd1qd4, qd2qd4, qd1^2,
# qd2^2, qd4^2 (rad/s^2, rad^2/s^2).
rows=(qdd1 qdd2 qdd4 "qd1*qd2" "qd1*qd4" "qd2*qd4" "qd1^2" "qd2^2" "qd4^2")
thesis1=(0.37725 0.37717 0.37705 4.7029e-5 4.6268e-5 4.5749e-5 4.7562e-5 4.6502e-5 4.5008e-5)
thesis2=(0.37694 0.37701 0.37717 4.7452e-5 4.6215e-5 4.568e-5 4.8007e-5 4.6902e-5 4.4684e-5)
thesis3=(0.37724 0.37715 0.37706 4.818e-5 4.7028e-5 4.5749e-5 4.9527e-5 4.687e-5 4.4655e-5)

# value NAME FILE: the B_Q (or velocity error) row NAME of a tauguard-band report.
value() { awk -v n="$1" '$1 == n { print $2; exit }' "$2"; }

for k in 1 2 3; do
  # shellcheck disable=SC2086
  "$band" --robot robots/lwr4.yaml --trajectory "host_sim/trajectories/ch3_lwr_trajectory$k.yaml" \
    --filter "$filter" $noise --seed "$k" --out "$out/lwr4_model_band_trajectory$k.yaml" >"$out/report_trajectory$k.txt"
done
# shellcheck disable=SC2086
"$band" --robot robots/lwr4.yaml --trajectory host_sim/trajectories/ch3_lwr_trajectory1.yaml \
  --trajectory host_sim/trajectories/ch3_lwr_trajectory2.yaml --trajectory host_sim/trajectories/ch3_lwr_trajectory3.yaml \
  --filter "$filter" $noise --seed 1 --out "$out/lwr4_model_band.yaml" >"$out/report_all.txt"

# The shipped band's value of a row (robots/lwr4_model_band.yaml, lists joined across lines).
shipped() {
  awk -v n="$1" '
    function grab(key,   s) { s = text; sub(".*" key ":[ ]*\\[", "", s); sub("\\].*", "", s); gsub(/[ ]/, "", s); return s }
    { sub(/#.*/, ""); text = text " " $0 }
    END {
      split(grab("qdd"), qdd, ","); split(grab("qd_squares"), sq, ","); split(grab("qd_products"), pr, ",")
      # pairs (1,2) (1,4) (2,4) of 7 joints: indices 1, 3, 8 (1-based, Q order)
      m["qdd1"] = qdd[1]; m["qdd2"] = qdd[2]; m["qdd4"] = qdd[4]
      m["qd1*qd2"] = pr[1]; m["qd1*qd4"] = pr[3]; m["qd2*qd4"] = pr[8]
      m["qd1^2"] = sq[1]; m["qd2^2"] = sq[2]; m["qd4^2"] = sq[4]
      print m[n]
    }' robots/lwr4_model_band.yaml
}

# The thesis's form of a product row: max|qd~_i| max|qd~_j| (rows 4 to 9 of Table 3.1 are
# exactly this, see docs/calibration.md).
thesis_form() {
  local name=$1 file=$2 i j
  case "$name" in
    qdd*) value "$name" "$file" ;;
    *"^2") i=${name%^2}; awk -v a="$(value "$i" "$file")" 'BEGIN { printf "%.6g\n", a * a }' ;;
    *) i=${name%%\**}; j=${name##*\*}
       awk -v a="$(value "$i" "$file")" -v b="$(value "$j" "$file")" 'BEGIN { printf "%.6g\n", a * b }' ;;
  esac
}

table=$out/band_ch3.md
{
  echo "# B_Q of the ch3 trajectories (thesis Table 3.1 procedure)"
  echo
  echo "tauguard-band, filter $filter (the detector's estimate, double precision), noise: $noise, seeds 1, 2, 3;"
  echo "run $(date -u '+%Y-%m-%d %H:%M UTC') on $(uname -n)."
  echo
  echo "| Q component | thesis T1 | thesis T2 | thesis T3 | ours T1 (eq. 3.18) | ours T2 | ours T3 | ours T1, thesis form | ours T2, thesis form | ours T3, thesis form | ours, all three | shipped band |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for r in 0 1 2 3 4 5 6 7 8; do
    n=${rows[$r]}
    printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$n" \
      "${thesis1[$r]}" "${thesis2[$r]}" "${thesis3[$r]}" \
      "$(value "$n" "$out/report_trajectory1.txt")" "$(value "$n" "$out/report_trajectory2.txt")" \
      "$(value "$n" "$out/report_trajectory3.txt")" \
      "$(thesis_form "$n" "$out/report_trajectory1.txt")" "$(thesis_form "$n" "$out/report_trajectory2.txt")" \
      "$(thesis_form "$n" "$out/report_trajectory3.txt")" \
      "$(value "$n" "$out/report_all.txt")" "$(shipped "$n")"
  done
  echo
  echo "Largest velocity errors max|qd^ - qd| (rad/s), all three trajectories: joint 1 $(value qd1 "$out/report_all.txt"),"
  echo "joint 2 $(value qd2 "$out/report_all.txt"), joint 4 $(value qd4 "$out/report_all.txt"); held joint 3: $(value qd3 "$out/report_all.txt")."
  echo "Thesis form: qdd rows as measured; product and square rows max|qd~_i| max|qd~_j|."
  echo
  echo "Recommended model_band_constant (N m), all three trajectories (|tau~_fr| only; tau~_L and B_d not given):"
  awk '/^per-joint constant/ { on = 1; next } on && $1 ~ /^[0-9]+$/ { printf "joint %s: %s\n", $1, $5 }' "$out/report_all.txt"
  echo
  echo "Band files: $out/lwr4_model_band_trajectory{1,2,3}.yaml and $out/lwr4_model_band.yaml (all three)."
} >"$table"
cat "$table"
echo
echo "wrote $table"
