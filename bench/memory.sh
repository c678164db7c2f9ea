#!/usr/bin/env bash
# Peak memory and speed of one-pass adaptation at about 10^6 elements (issue 17): the linear
# layer in 2D (sizes / sqrt(840): 1.0M triangles from a 50x50 grid) and in 3D (sizes / 2.8: 1.3M
# tetrahedra from a 20^3 grid), one `aniso adapt` each, input read and output written
# (.meshb), peak resident memory by /usr/bin/time. With OTHER=path/to/aniso (and OTHER_LABEL)
# the same runs with that binary, alternating, for ratios (the previous build, or the 64-bit-index
# build). Prints a markdown table (bench/RESULTS.md).
# Usage: bench/memory.sh [build/bin/aniso]
set -eu
ANISO=${1:-build/bin/aniso}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
"$ANISO" generate square 50 -o "$W/s.mesh" >/dev/null
"$ANISO" metric "$W/s.mesh" --tensor '1/0.1^2*840' 0 '1/(0.001 + 2*(0.1 - 0.001)*abs(y - 0.5))^2*840' -o "$W/s.sol" -v -1
"$ANISO" generate cube 20 -o "$W/c.mesh" >/dev/null
"$ANISO" metric "$W/c.mesh" --tensor '1/0.1^2*7.84' 0 '1/0.1^2*7.84' 0 0 '1/(0.001 + 2*(0.1 - 0.001)*abs(z - 0.5))^2*7.84' -o "$W/c.sol" -v -1
run() {  # LABEL BINARY MESH SOL EXTRA...
  local label=$1 bin=$2 mesh=$3 sol=$4; shift 4
  /usr/bin/time -f "%M %e" -o "$W/time" "$bin" adapt "$mesh" --metric "$sol" -o "$W/out.meshb" --json -v -1 "$@" >"$W/r.json"
  /usr/bin/python3 - "$W/r.json" "$W/time" "$label" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
kb, wall = open(sys.argv[2]).read().split()[-2:]
n = r["after"]["elements"] if "after" in r else r["elements"]
print("| %s | %d | %.1f | %.0f | %.1f | %.0f |" % (sys.argv[3], n, int(kb) / 1024, int(kb) * 1024 / n, float(wall), n / float(wall)))
PY
}
echo "| run | elements | peak MB | bytes/element | wall s | elements/s |"
echo "|---|---|---|---|---|---|"
run "2D linear layer, 1 pass" "$ANISO" "$W/s.mesh" "$W/s.sol"
[ -n "${OTHER:-}" ] && run "2D linear layer, 1 pass (${OTHER_LABEL:-other})" "$OTHER" "$W/s.mesh" "$W/s.sol"
run "3D linear layer, 1 pass, no gradation" "$ANISO" "$W/c.mesh" "$W/c.sol" --hgrad -1
[ -n "${OTHER:-}" ] && run "3D linear layer, 1 pass, no gradation (${OTHER_LABEL:-other})" "$OTHER" "$W/c.mesh" "$W/c.sol" --hgrad -1
exit 0
