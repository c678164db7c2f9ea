#!/usr/bin/env bash
# `make bench`: every benchmark in one go, each writing its own section of bench/RESULTS.md.
# The end-to-end scripts install freefem++ (BAMG) when it is missing. Tens of minutes here
# (metric_2d.sh alone about 7: it tunes BAMG's err to each count).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
BUILD=${BUILD:-$root/build}
"$here/kernels.sh" "$BUILD"
for script in adapt_2d metric_2d adapt_3d solve_2d rotating_2d h1_2d; do
  echo "== bench/$script.sh" >&2
  "$here/$script.sh" "$BUILD/bin/aniso"
done
