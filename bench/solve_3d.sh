#!/usr/bin/env bash
# The solve loop on tetrahedra (issue 14), writing the "solve-3d" section of bench/RESULTS.md:
# examples/boundary_layers_3d.json (three layers of width 1e-2) by the metric loop at three
# counts and the HDE loop at one, against uniform Kuhn cubes solved in the same run; e_tot and
# the run's seconds as `aniso solve` reports them. Usage: bench/solve_3d.sh [ANISO]
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
PY=/usr/bin/python3
BL=$root/examples/boundary_layers_3d.json
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
row() {  # row LABEL JSON
  $PY - "$1" "$2" <<'PY'
import json, sys
r = json.load(open(sys.argv[2]))
print("| %s | %d | %.3g | %.3g | %.1f |" % (sys.argv[1], r["elements"], r["e_tot"], r["sigma_max"], r["seconds"]))
PY
}
out=$W/section.md
{
  echo "## The solve loop on tetrahedra (issue 14)"
  echo
  echo "\`bench/solve_3d.sh\` on $(date +%F), Release build, 2 cores (AMD EPYC): \`aniso solve\` on"
  echo "examples/boundary_layers_3d.json (−10⁻² Δu + (1, 1, 1)·∇u = f, u = p(x) p(y) p(z)), 6 cycles from"
  echo "the 10³ Kuhn cube (uniform rows: the Kuhn cube solved once, \`--cycles 0\`)."
  echo
  echo "| mesh | tetrahedra | e_tot | σmax | s |"
  echo "|---|---|---|---|---|"
  for n in 12 16 20; do
    $PY -c "import json, sys; d = json.load(open(sys.argv[1])); d['mesh'] = {'cube': $n}; json.dump(d, open(sys.argv[2], 'w'))" "$BL" "$W/u$n.json"
    "$ANISO" solve "$W/u$n.json" --cycles 0 -o "$W/u" --json -v -1 >"$W/r.json" 2>/dev/null
    row "uniform $n³" "$W/r.json"
  done
  for n in 12500 25000 50000; do
    "$ANISO" solve "$BL" --target $n -o "$W/m" --json -v -1 >"$W/r.json" 2>/dev/null
    row "metric loop, target $n" "$W/r.json"
  done
  "$ANISO" solve "$BL" --method hde --target 12500 -o "$W/h" --json -v -1 >"$W/r.json" 2>/dev/null
  row "HDE loop (R⁷), target 12500" "$W/r.json"
} >"$out"
cat "$out"
$PY "$here/update_section.py" solve-3d "$out"
