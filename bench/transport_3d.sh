#!/usr/bin/env bash
# Level-set transport on tetrahedra (issue 16, "3D on the same code"): Enright's deformation test
# (examples/enright.json, T = 1.5) as given, without the mass correction, with moving nodes
# (remeshing every 5 steps), and on a fixed uniform grid of at least as many vertices, with and
# without the correction. Prints a markdown table (bench/RESULTS.md).
# Usage: bench/transport_3d.sh [build/bin/aniso]
set -eu
ANISO=${1:-build/bin/aniso}
SRC=$(cd "$(dirname "$0")/.." && pwd)
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
source "$SRC/bench/transport_lib.sh"
variant() {  # PROBLEM OUT MASS_CORRECTION [N]: the problem with or without the correction, on a fixed N^3 grid
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["transport"]["mass_correction"] = sys.argv[3] == "1"
if len(sys.argv) > 4:
    p["mesh"] = {"cube": int(sys.argv[4])}
    p["interface"]["every"] = 0
json.dump(p, open(sys.argv[2], "w"))
PY
}
P=$SRC/examples/enright.json
echo "| run | steps | vertices (mean) | max | remeshes/moves/fallbacks | volume error | L1 shape error | s |"
echo "|---|---|---|---|---|---|---|---|"
row "enright" "$P"
cp "$W/r.json" "$W/a.json"
n=$(/usr/bin/python3 -c "import json,math,sys; print(math.ceil(json.load(open(sys.argv[1]))['vertices_mean'] ** (1/3)) - 1)" "$W/a.json")
variant "$P" "$W/nm.json" 0
row "enright, no mass correction" "$W/nm.json"
row "enright, moving nodes, remesh every 5" "$P" --moving-nodes --remesh-every 5
variant "$P" "$W/fixed.json" 1 "$n"
row "enright, fixed ${n}^3 grid" "$W/fixed.json"
variant "$P" "$W/fixed_nm.json" 0 "$n"
row "enright, fixed ${n}^3 grid, no mass correction" "$W/fixed_nm.json"
