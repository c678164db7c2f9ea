#!/usr/bin/env bash
# Distributed adaptation (issue 17): `mpirun -np K aniso adapt` against the serial run on one
# input, K = 1 (the serial run itself) and 2 on this 2-core machine, at about 10^6 tetrahedra:
# the linear layer with sizes / 2.8 from a 20^3 grid (1.3M tetrahedra, bench/memory.sh's 3D case),
# gradation off, one call each, input read and output written. Measured: wall time, peak memory
# of rank 0 (/usr/bin/time on mpirun reports the largest child), and the conformity of each mesh
# in the case's analytic metric re-sampled at its vertices (aniso stats). Prints a markdown table.
# SIZE=2.8 (sizes divided by this; 6.0 gives about 10^7), START=20 (the grid).
# Usage: bench/mpi.sh [build/bin/aniso]
set -eu
ANISO=${1:-build/bin/aniso}
SIZE=${SIZE:-2.8}
START=${START:-20}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
k2=$(echo "$SIZE * $SIZE" | bc -l)
tensor=("1/0.1^2*$k2" 0 "1/0.1^2*$k2" 0 0 "1/(0.001 + 2*(0.1 - 0.001)*abs(z - 0.5))^2*$k2")
"$ANISO" generate cube "$START" -o "$W/c.meshb" >/dev/null
"$ANISO" metric "$W/c.meshb" --tensor "${tensor[@]}" -o "$W/c.solb" -v -1
row() {  # LABEL CMD...
  local label=$1; shift
  /usr/bin/time -f "%M %e" -o "$W/time" "$@" "$ANISO" adapt "$W/c.meshb" --metric "$W/c.solb" -o "$W/out.meshb" --hgrad -1 -v 0
  "$ANISO" metric "$W/out.meshb" --tensor "${tensor[@]}" -o "$W/band.solb" -v -1
  "$ANISO" stats "$W/out.meshb" --metric "$W/band.solb" --json >"$W/s.json"
  /usr/bin/python3 - "$W/s.json" "$W/time" "$label" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
kb, wall = open(sys.argv[2]).read().split()[-2:]
n = r["elements"]
print("| %s | %d | %.2f%% | %.3f | %.3f | %.1f | %.0f | %.0f |" % (sys.argv[3], n, 100 * r["length"]["in_band"], r["quality"]["min"],
      r["quality"]["mean"], float(wall), n / float(wall), int(kb) / 1024))
PY
}
echo "| run | elements | in band | q_min | q_mean | wall s | elements/s | peak MB (largest process) |"
echo "|---|---|---|---|---|---|---|---|"
row "serial"
# np 1 is the serial run bit for bit (tests/cli/mpi_cli.sh): NP1=0 skips it on long runs
[ "${NP1:-1}" = 1 ] && row "mpirun -np 1" mpirun -np 1
row "mpirun -np 2" mpirun -np 2
exit 0
