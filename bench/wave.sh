#!/usr/bin/env bash
# The wave example (issue 16): examples/wave.json on fixed grids and with windows of Hessian-
# adapted meshes, each final u against a fixed 512x512 reference (relative L2 at T, by
# `aniso compare --reference`), with the energy lost to remeshing. Prints a markdown table.
# Usage: bench/wave.sh [build/bin/aniso]   (the reference alone takes about 3.5 minutes)
set -eu
ANISO=${1:-build/bin/aniso}
SRC=$(cd "$(dirname "$0")/.." && pwd)
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
P=$SRC/examples/wave.json
variant() {  # OUT.json MESH-N (0: the example's) EVERY TARGET [TRANSFER]
  /usr/bin/python3 - "$P" "$@" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
out, n, every, target = sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
transfer = sys.argv[6] if len(sys.argv) > 6 else "linear"
p.pop("output", None)
if n > 0:
    p["mesh"] = {"square": n}
    p["wave"]["source_resolution"] = 0  # a fixed grid integrates f by the 7-point rule, as FreeFEM does
if every == 0:
    p.pop("adapt", None)
else:
    p["adapt"]["every"] = every
    p["adapt"]["target"] = target
    p["adapt"]["transfer"] = transfer
json.dump(p, open(out, "w"))
PY
}
# WAVE_REFERENCE=DIR reuses a reference run's output folder (the same problem on 512x512)
if [ -n "${WAVE_REFERENCE:-}" ]; then
  mkdir -p "$W/ref" && cp "$WAVE_REFERENCE"/solution.mesh "$WAVE_REFERENCE"/u.sol "$WAVE_REFERENCE"/report.json "$W/ref/"
  cp "$WAVE_REFERENCE"/report.json "$W/ref.out"
else
  variant "$W/ref.json" 512 0 0
  "$ANISO" solve "$W/ref.json" -o "$W/ref" --json -v -1 >"$W/ref.out"
fi
# ‖u_ref‖: the reference against a zero field
"$ANISO" generate square 2 -o "$W/zero.mesh" >/dev/null
/usr/bin/python3 -c "
import sys
n = 9
open(sys.argv[1], 'w').write('MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n%d\n1 1\n' % n + '0\n' * n + 'End\n')" "$W/zero.sol"
norm=$("$ANISO" compare "$W/zero.mesh" "$W/zero.sol" --reference "$W/ref/solution.mesh" "$W/ref/u.sol" --json -v -1 | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['l2'])")
echo "| run | vertices (mean) | max | remeshes | relative L2 at T | energy lost to remeshing (total / largest) | s |"
echo "|---|---|---|---|---|---|---|"
row() {  # LABEL MESH-N EVERY TARGET [TRANSFER]
  variant "$W/run.json" "$2" "$3" "$4" "${5:-linear}"
  "$ANISO" solve "$W/run.json" -o "$W/run" --json -v -1 >"$W/run.out"
  l2=$("$ANISO" compare "$W/run/solution.mesh" "$W/run/u.sol" --reference "$W/ref/solution.mesh" "$W/ref/u.sol" --json -v -1 | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['l2'])")
  /usr/bin/python3 - "$W/run.out" "$1" "$l2" "$norm" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print("| %s | %.0f | %d | %d | %.4f | %.2f%% / %.2f%% | %.1f |" % (sys.argv[2], r["vertices_mean"], r["vertices_max"], r["remeshes"],
      float(sys.argv[3]) / float(sys.argv[4]), 100 * r["energy_lost_total"], 100 * r["energy_lost_max"], r["seconds"]))
PY
}
for n in 64 128 256; do row "fixed ${n}x$n" "$n" 0 0; done
for spec in "5 8000 linear" "10 8000 linear" "20 8000 linear" "10 16000 linear" "20 16000 linear" \
            "10 8000 quadratic" "10 16000 quadratic"; do
  set -- $spec
  row "windows of $1 steps, target $2, $3 transfer" 0 "$1" "$2" "$3"
done
echo
echo "reference: fixed 512x512 ($(/usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print('%d vertices, %.0f s' % (r['vertices'], r['seconds']))" "$W/ref.out")), ||u_ref|| = $norm"
