#!/usr/bin/env bash
# A copy of the main job's page with one plot deleted and a family renamed in its results
# table, and a plot script with enhanced text: both checks must refuse them.
set -euo pipefail
python=$1 here=$2 results=$3 scratch=$4
rm -rf "$scratch" && cp -r "$results" "$scratch"
rm "$scratch"/ch5-lwr_constant.png
sed -i 's|<td>time_variant</td>|<td>time-variant</td>|' "$scratch/index.html"
if "$python" "$here/check_report.py" "$scratch/index.html" --summary "$scratch/ch5-lwr_summary.csv" \
     --screenshot "$scratch/shot.png"; then
  echo "check_report.py accepted a page with a missing image and a renamed row" >&2
  exit 1
fi
sed -e 's/noenhanced/enhanced/' -e "s|$results/|$scratch/|g" "$results/ch5-lwr_plots.gp" > "$scratch/ch5-lwr_plots.gp"
if "$python" "$here/check_plot_titles.py" "$scratch/ch5-lwr_plots.gp"; then
  echo "check_plot_titles.py accepted enhanced text" >&2
  exit 1
fi
echo "both broken inputs refused as it should be"
