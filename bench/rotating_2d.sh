#!/usr/bin/env bash
# Issue 15 (part 4) benchmark: conformity on metric fields whose principal directions turn
# (circles, an arc, a sine front, a spiral, layers along a curved wall from a Gmsh start), 5
# cycles of the reference protocol, gradation off. Runs tests/acceptance/rotating_2d.sh (the
# fields, the protocol and the measure — lengths integrated along the edges in the analytic
# metric, as ../shared/tools/meshcheck.py does — are defined there, once) and writes its figures
# with the wall time as the "rotating-2d" section of bench/RESULTS.md.
# Usage: bench/rotating_2d.sh [ANISO]   (default build/bin/aniso)
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
start=$(date +%s)
bash "$root/tests/acceptance/rotating_2d.sh" "$ANISO" "$root" >"$W/log" 2>&1
rc=$?
secs=$(($(date +%s) - start))
out=$W/section.md
{
  echo "## Turning metric fields (issue 15): 2D conformity where the principal directions rotate"
  echo
  echo "\`bench/rotating_2d.sh\` on $(date +%F), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')), build type"
  echo "$(grep -m1 CMAKE_BUILD_TYPE: "$(dirname "$ANISO")/../CMakeCache.txt" 2>/dev/null | sed 's/.*=//'), of tests/acceptance/rotating_2d.sh"
  echo "(5 cycles of adapt --hgrad -1 + the analytic metric re-sampled, from the 20x20 grid or tests/data/hole.msh),"
  echo "all fields in ${secs} s, exit $rc. In band and q_min as the protocol's checker measures them (the analytic metric"
  echo "along each edge, at each centroid); the vertex-metric figure is \`aniso stats\`'. Targets: >= 97% in band, q_min >="
  echo "min(0.4, 0.9 x the corner bound), count in [0.9, 1.4] x the estimate, wall within 1e-5."
  echo
  echo "| field | asserted | triangles | x estimate | in band | in band (vertex metric) | q_min | corner bound | wall |"
  echo "|---|---|---|---|---|---|---|---|---|"
  sed -n 's/^\(ok\|FAIL\|printed (not asserted)\): \([^:]*\): \([0-9]*\) triangles, \([0-9.]*\) x the estimate, \([0-9.]*%\) in band (vertex metric \([0-9.]*%\)), q_min \([0-9.]*\) (a corner allows \([0-9.]*\)), wall \([-0-9.e+]*\).*/| \2 | \1 | \3 | \4 | \5 | \6 | \7 | \8 | \9 |/p' "$W/log" |
    sed 's/| ok |/| yes, met |/; s/| FAIL |/| yes, UNMET |/; s/| printed (not asserted) |/| no |/'
} >"$out"
cat "$out"
/usr/bin/python3 "$here/update_section.py" rotating-2d "$out"
