#!/usr/bin/env bash
# Level-set transport (issue 16): the examples run as given, without the mass correction, with
# moving nodes (remeshing every 5 steps) with and without it; the two unlisted transports against
# a fixed uniform grid of at least as many vertices. Prints a markdown table (bench/RESULTS.md).
# Usage: bench/transport.sh [build/bin/aniso]
set -eu
ANISO=${1:-build/bin/aniso}
SRC=$(cd "$(dirname "$0")/.." && pwd)
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
source "$SRC/bench/transport_lib.sh"
no_mass() {  # PROBLEM OUT: the problem without the mass correction
  /usr/bin/python3 -c "import json,sys; p=json.load(open(sys.argv[1])); p['transport']['mass_correction']=False; json.dump(p, open(sys.argv[2],'w'))" "$1" "$2"
}
fixed() {  # PROBLEM N OUT: the problem on a fixed N x N grid
  /usr/bin/python3 -c "import json,sys; p=json.load(open(sys.argv[1])); p['mesh']={'square': int(sys.argv[2])}; p['interface']['every']=0; json.dump(p, open(sys.argv[3],'w'))" "$1" "$2" "$3"
}
echo "| run | steps | vertices (mean) | max | remeshes/moves/fallbacks | area error | L1 shape error | s |"
echo "|---|---|---|---|---|---|---|---|"
for ex in zalesak vortex vortex_t2; do
  P=$SRC/examples/$ex.json
  no_mass "$P" "$W/${ex}_nm.json"
  row "$ex" "$P"
  row "$ex, no mass correction" "$W/${ex}_nm.json"
  row "$ex, moving nodes, remesh every 5" "$P" --moving-nodes --remesh-every 5
  row "$ex, moving nodes, remesh every 5, no mass correction" "$W/${ex}_nm.json" --moving-nodes --remesh-every 5
done
for ex in deformation rotating_square; do
  P=$SRC/examples/$ex.json
  "$ANISO" solve "$P" -o "$W/out" --json -v -1 >"$W/a.json"
  n=$(/usr/bin/python3 -c "import json,math,sys; print(math.ceil(math.sqrt(json.load(open(sys.argv[1]))['vertices_mean'])))" "$W/a.json")
  fixed "$P" "$n" "$W/${ex}_fixed.json"
  row "$ex" "$P"
  row "$ex, fixed ${n}x$n grid" "$W/${ex}_fixed.json"
  row "$ex, moving nodes, remesh every 5" "$P" --moving-nodes --remesh-every 5
done
