#!/usr/bin/env bash
# Regenerates the README's pictures (besides demo.svg, which `make demo` writes) with the built
# tool: the circular front tanh(50(r − 0.25)) at 2000 triangles from a 20x20 grid, by the Hessian
# metric (`aniso adapt --function`) and by HDE (`aniso hde`), and a zoom on the corner (1, 1) of
# the boundary-layer problem's metric solve loop (examples/boundary_layers.json).
# Usage: docs/images/make_images.sh [ANISO]   (default build/bin/aniso)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
CIRCLE='tanh(50*(sqrt((x-0.5)^2+(y-0.5)^2)-0.25))'
"$ANISO" generate square 20 -o "$W/s20.mesh" >/dev/null
"$ANISO" adapt "$W/s20.mesh" --function "$CIRCLE" --target 2000 -o "$W/metric.mesh" -v -1
rm -f "$W/metric.sol"  # uncoloured, as the HDE mesh (which has no metric)
"$ANISO" hde "$W/s20.mesh" --function "$CIRCLE" --target 2000 -o "$W/hde.mesh" -v -1
"$ANISO" render "$W/metric.mesh" -o "$here/circle_metric.svg" --width 360 -v 0
"$ANISO" render "$W/hde.mesh" -o "$here/circle_hde.svg" --width 360 -v 0
"$ANISO" solve "$root/examples/boundary_layers.json" -o "$W/bl" -v -1
"$ANISO" render "$W/bl/solution.mesh" -o "$here/boundary_layers_corner.svg" --window 0.95 0.95 1 1 --width 360 -v -1
for m in metric hde; do
  echo "$m: $("$ANISO" error "$W/$m.mesh" --function "$CIRCLE" --json -v -1)"
done
# Surfaces (issue 13), from `aniso generate` starts: the torus R = 1, r = 0.25 to its exact
# geometry at --hausd 1e-3, the same torus by HDE in R6 at N = 4000 for s = 0.25, 1 and 2 (the
# anisotropy grows with s), and the closed cylinder adapted as a discrete surface (its rims and
# flat caps kept).
TORUS='(sqrt(x^2+y^2)-1)^2+z^2-0.0625'
"$ANISO" generate torus 16 -o "$W/t.mesh" >/dev/null
"$ANISO" adapt "$W/t.mesh" --surface "$TORUS" --hausd 1e-3 -o "$W/torus.mesh" -v -1
"$ANISO" render "$W/torus.mesh" -o "$here/torus_hausd.png" --width 360 --view 30 50 -v 0
for s in 0.25 1 2; do
  "$ANISO" hde "$W/t.mesh" --surface "$TORUS" --target 4000 --scale $s -o "$W/hde$s.mesh" -v -1
  "$ANISO" render "$W/hde$s.mesh" -o "$here/torus_hde_s$s.png" --width 360 --view 30 50 -v 0
done
"$ANISO" generate cylinder 8 -o "$W/c.mesh" >/dev/null
"$ANISO" adapt "$W/c.mesh" --hausd 1e-3 -o "$W/cyl.mesh" -v -1
"$ANISO" render "$W/cyl.mesh" -o "$here/cylinder_discrete.png" --width 360 --view 20 30 -v 0
