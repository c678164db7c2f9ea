#!/usr/bin/env bash
# Surface remeshing (issue 13) end to end, writing the "surfaces" section of bench/RESULTS.md:
# the torus R = 1, r = 0.25 from Gmsh's start (../shared/tools/geo/torus.geo when it is beside
# the clone and gmsh is installed; else `aniso generate torus 16`), at --hausd 1e-3:
#   exact (--surface F), discrete (the input made smooth), --iso, and HDE in R6 at N = 8000 for
#   several s, with Aniso's --iso mesh of the same count for comparison;
# and the closed cylinder with flat caps (Gmsh OpenCASCADE Cylinder, discrete mode): rims and caps.
# Distances by ../shared/tools/surfcheck.py (both directions, exact torus) when it is there; its
# surface -> mesh direction queries the 12 triangles of nearest centroid, too few for stretched
# triangles (it then reports far more than the distance is), so that direction is also measured
# with 48 (the same function, k = 48). mmgs (MMG's surface remesher) runs side by side when it is
# on the PATH (mmgs_O3 or mmgs); Debian has no MMG package, so here it is not.
# Usage: bench/surface.sh [ANISO]
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
PY=/usr/bin/python3
TOOLS=$(cd "$root/../shared/tools" 2>/dev/null && pwd || true)
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
TORUS='(sqrt(x^2+y^2)-1)^2+z^2-0.0625'
start="aniso generate torus 16"
if [ -n "$TOOLS" ] && command -v gmsh >/dev/null; then
  gmsh -2 "$TOOLS/geo/torus.geo" -o "$W/torus.mesh" -format mesh >/dev/null 2>&1 && start="gmsh -2 ../shared/tools/geo/torus.geo"
fi
[ -f "$W/torus.mesh" ] || "$ANISO" generate torus 16 -o "$W/torus.mesh" >/dev/null
MMGS=$(command -v mmgs_O3 || command -v mmgs || true)

# measure MESH: "triangles | mesh->surface | surface->mesh (k=12) | surface->mesh (k=48) | q_min"
measure() {
  if [ -n "$TOOLS" ]; then
    $PY - "$TOOLS" "$1" <<'PYEOF'
import sys, numpy as np
sys.path.insert(0, sys.argv[1])
import surfcheck, surfaces
from meshcheck import read_medit
r = surfcheck.check("torus", sys.argv[2])
m = read_medit(sys.argv[2]); xyz = m["xyz"]; tris = m["Triangles"][:, :3] - 1
pts = surfaces.load("torus").sample(200000, np.random.default_rng(0))
b48 = float(surfcheck.surface_to_mesh(pts, xyz, tris, k=48).max())
print("%d | %.3g | %.3g | %.3g | %.2f" % (r["triangles"], r["dist_max"], r["dist_back_max"], b48, r["q_min"]))
PYEOF
  else
    "$ANISO" stats "$1" --surface "$TORUS" --json -v -1 | $PY -c "
import json, sys
j = json.load(sys.stdin); d = j['distance']
print('%d | %.3g | %.3g | %.3g | %.2f' % (j['elements'], d['to_surface_max'], d['to_mesh_max'], d['to_mesh_max'], j['quality']['min']))"
  fi
}
run() {  # run NAME CMD...: the command timed, then its mesh measured
  local name=$1; shift
  local t0 t1; t0=$(date +%s.%N)
  "$@" -v -1 >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "| $name | $(measure "$W/out.mesh") | $(echo "$t1 - $t0" | bc -l | xargs printf %.2f) |"
}
out=$W/section.md
{
  echo "## Surfaces (issue 13): the torus and the cylinder"
  echo
  echo "\`bench/surface.sh\` on $(date +%F), Release build, 2 cores (AMD EPYC). Start: $start."
  echo "Distances by $([ -n "$TOOLS" ] && echo "../shared/tools/surfcheck.py against the exact torus" || echo "aniso stats --surface (surfcheck.py not found)");"
  echo "surface -> mesh with the checker's 12 nearest centroids and with 48 (see the script)."
  echo
  echo "| run | triangles | mesh -> torus | torus -> mesh (k 12) | torus -> mesh (k 48) | q_min (Euclidean) | s |"
  echo "|---|---|---|---|---|---|---|"
  run "exact, --hausd 1e-3" "$ANISO" adapt "$W/torus.mesh" --surface "$TORUS" --hausd 1e-3 -o "$W/out.mesh"
  run "discrete, --hausd 1e-3" "$ANISO" adapt "$W/torus.mesh" --hausd 1e-3 -o "$W/out.mesh"
  run "exact, --hausd 1e-3 --iso" "$ANISO" adapt "$W/torus.mesh" --surface "$TORUS" --hausd 1e-3 --iso -o "$W/out.mesh"
  run "exact, --hausd 2.7e-3 --iso (about 8000)" "$ANISO" adapt "$W/torus.mesh" --surface "$TORUS" --hausd 2.7e-3 --iso -o "$W/out.mesh"
  for s in 0.25 0.5 1 2; do
    run "HDE R6, N 8000, s $s" "$ANISO" hde "$W/torus.mesh" --surface "$TORUS" --target 8000 --scale $s -o "$W/out.mesh"
  done
  run "HDE R6, N 8000, s 0.5, discrete" "$ANISO" hde "$W/torus.mesh" --target 8000 -o "$W/out.mesh"
  if [ -n "$MMGS" ]; then
    cp "$W/torus.mesh" "$W/m.mesh"
    run "mmgs -hausd 1e-3" "$MMGS" -in "$W/m.mesh" -hausd 1e-3 -out "$W/out.mesh"
  else
    echo "| mmgs | not on this machine (Debian has no MMG package): the issue quotes mmgs 5.8 at 22,934 triangles, 1.56e-3, 1.6 s on this start | | | | | |"
  fi
  echo
  if command -v gmsh >/dev/null; then
    cat >"$W/cyl.geo" <<'GEO'
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 2, 1};
Mesh.MeshSizeMax = 0.15;
GEO
    gmsh -2 "$W/cyl.geo" -o "$W/cyl.mesh" -format mesh >/dev/null 2>&1
    cyl_start="Gmsh OpenCASCADE Cylinder(r 1, h 2), MeshSizeMax 0.15"
  else
    "$ANISO" generate cylinder 8 -o "$W/cyl.mesh" >/dev/null
    cyl_start="aniso generate cylinder 8"
  fi
  t0=$(date +%s.%N)
  "$ANISO" adapt "$W/cyl.mesh" --hausd 1e-3 -o "$W/cyl.o.mesh" -v -1 >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "Cylinder ($cyl_start), discrete, --hausd 1e-3:"
  echo
  $PY - "$W/cyl.o.mesh" "$(echo "$t1 - $t0" | bc -l)" <<'PYEOF'
import sys
import numpy as np
xyz, tris, refs, edges, sec = [], [], [], [], None
lines = open(sys.argv[1]).read().split("\n"); i = 0
while i < len(lines):
    w = lines[i].strip()
    if w == "Vertices":
        n = int(lines[i + 1]); xyz = np.array([[float(a) for a in l.split()[:3]] for l in lines[i + 2:i + 2 + n]]); i += 2 + n; continue
    if w == "Triangles":
        n = int(lines[i + 1]); t = np.array([[int(a) for a in l.split()] for l in lines[i + 2:i + 2 + n]]); i += 2 + n; continue
    i += 1
tri, ref = t[:, :3] - 1, t[:, 3]
z, rho = xyz[:, 2], np.hypot(xyz[:, 0], xyz[:, 1])
side = set(tri[ref == 1].ravel())
caps = set(tri[ref != 1].ravel())
rim = sorted(side & caps)
cap_only = sorted(caps - side)
print("| triangles | rim vertices | rim vertices off the circle (max) | cap vertices off their plane (max) | side vertices off the cylinder (max) | s |")
print("|---|---|---|---|---|---|")
print("| %d | %d | %.2g | %.2g | %.2g | %.2f |" % (len(tri), len(rim), np.max(np.abs(rho[rim] - 1)), max(min(abs(z[v]), abs(z[v] - 2)) for v in cap_only),
      np.max(np.abs(rho[sorted(side - caps)] - 1)), float(sys.argv[2])))
PYEOF
} >"$out"
cat "$out"
$PY "$here/update_section.py" surfaces "$out"
