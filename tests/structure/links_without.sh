#!/usr/bin/env bash
# links_without.sh BUILD_NINJA PROGRAM PATTERN: fails when the program's link line (its
# LINK_LIBRARIES in build.ninja) or its dynamic dependencies (ldd) match PATTERN (an
# extended regular expression); prints what it found either way.
set -euo pipefail
ninja_file=$1 program=$2 pattern=$3
name=$(basename "$program")
libraries=$(awk -v target="build bin/$name:" 'index($0, target) == 1 { on = 1; next } on && /^build / { exit } on && /LINK_LIBRARIES/ { print }' "$ninja_file")
[ -n "$libraries" ] || { echo "links_without.sh: no link line for bin/$name in $ninja_file" >&2; exit 2; }
found=$( { tr ' ' '\n' <<<"$libraries"; ldd "$program"; } | grep -E -i -- "$pattern" || true)
if [ -n "$found" ]; then
  echo "$name links what it must not ($pattern):"
  echo "$found"
  exit 1
fi
echo "$name: neither its link line nor its dynamic dependencies match $pattern"
