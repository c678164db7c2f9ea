#!/usr/bin/env bash
# Issue 15 acceptance (part 4), 2D: conformity on metric fields whose principal directions turn —
# fields no issue lists. Each: 5 cycles of the reference protocol (aniso adapt --hgrad -1, then
# the analytic metric re-sampled at the new vertices by aniso metric) from the 20x20 grid, or
# from a Gmsh start for the curved wall (tests/data/hole.msh: the unit square minus the disc of
# radius 0.2 at (0.5, 0.5), wall ref 5; made by `gmsh -2 hole.geo -format msh22`). Measured as
# the benchmark protocol's checker does (tests/support/analytic_check.py: lengths integrated
# along the edges in the analytic metric, quality at the centroids, the complexity by
# quadrature; it agrees with ../shared/tools/meshcheck.py to the last digit on rotated-2d), not
# with the metric sampled at the vertices, which hides the edges that bow across a layer:
# ≥ 97% of the edges in [1/√2, √2], q_min ≥ 0.4, elements within [0.9, 1.4] × the complexity
# estimate; the wall's vertices within 1e-5 of the circle; aniso stats accepts the mesh (valid).
#
# Which fields can be met at all. A straight edge of length h_t along a curve of radius R (the
# turning rate of the metric's frame) strays h_t²/(8R) from it; where that exceeds the size
# across, h_r, no straight-sided mesh is unit: its long edges cut across the layer. The family
# is therefore built with h_t = min(h_max, √(R h_r)) (bow h_r/8) and the anisotropy at the core
# √(R/h0): 30 and 100 on a circle of radius 0.3, 1000 on an arc of radius 3, 36 along a sine
# front, 24 along an Archimedean spiral, 14 along the curved wall. Fields beyond that bound
# (h_t fixed at 0.1 over h_r = 1e-4 on the radius-0.3 circle: 82% in band, 4× the count) are
# printed, not asserted.
#
# The worst quality a domain corner allows. The square's corners are fixed with their two sides;
# where the metric is oblique to them the corner's angle in the metric is small (the spiral's:
# 14.2°), and no triangle having that angle reaches q = 4√3·area/Σl² above that of the isosceles
# one, 0.413 there. The q_min asked is therefore min(0.4, 0.9 × that bound), the bound printed.
source "$(dirname "$0")/lib/common.sh"
R='hypot(x-0.5,y-0.5)'
T='atan2(y-0.5,x-0.5)'
# an Archimedean spiral r = 0.05 θ about (0.5, −0.15), below the square: its pole, where the
# frame turns by 2π about a point and an anisotropic field is discontinuous, is kept outside
# (about (0.5, 0.5) the run is printed: q_min 0.20 at the pole, 0.39 at the corners)
RS='hypot(x-0.5,y+0.15)'
TS='atan2(y+0.15,x-0.5)'
SP="(5e-4+0.3*abs(sin($RS/0.05-$TS))/sqrt(400+1/$RS^2))"
SPP="(5e-4+0.3*abs(sin($R/0.05-$T))/sqrt(400+1/($R^2+1e-4)))"
WAVE='abs(y-0.5-0.2*sin(2*pi*x))'
# name|size across (along the angle)|size along|angle|start|assert (1) or print (0)
fields=(
  "circle-a30|3e-4+0.3*abs($R-0.3)|min(0.1,sqrt(0.3*(3e-4+0.3*abs($R-0.3))))|$T|grid|1"
  "circle-a100|3e-5+0.3*abs($R-0.3)|min(0.1,sqrt(0.3*(3e-5+0.3*abs($R-0.3))))|$T|grid|1"
  "arc-a1000|3e-6+0.3*abs(hypot(x-0.5,y+2.5)-3)|min(0.1,sqrt(3*(3e-6+0.3*abs(hypot(x-0.5,y+2.5)-3))))|atan2(y+2.5,x-0.5)|grid|1"
  "offcentre-a10|0.005+0.3*abs(hypot(x-0.3,y-0.4)-0.2)|min(0.1,sqrt(0.2*(0.005+0.3*abs(hypot(x-0.3,y-0.4)-0.2))))|atan2(y-0.4,x-0.3)|grid|1"
  "sine-front-a36|1e-4+0.3*$WAVE|min(0.05,sqrt(0.127*(1e-4+0.3*$WAVE)))|atan2(0.4*pi*cos(2*pi*x),1)+pi/2|grid|1"
  "spiral-a24|$SP|min(0.1,sqrt($SP*$RS))|$TS-atan(0.05/$RS)|grid|1"
  "spiral-with-pole|$SPP|min(0.1,sqrt($SPP*($R+0.02)))|$T-atan(0.05/($R+1e-3))|grid|0"
  "wall-a14|1e-3+0.3*abs($R-0.2)|min(0.05,sqrt(0.2*(1e-3+0.3*abs($R-0.2))))|$T|hole|1"
  "wall-a45|1e-4+0.3*abs($R-0.2)|min(0.05,sqrt(0.2*(1e-4+0.3*abs($R-0.2))))|$T|hole|1"
  "wall-a141|1e-5+0.3*abs($R-0.2)|min(0.05,sqrt(0.2*(1e-5+0.3*abs($R-0.2))))|$T|hole|1"
  "circle-beyond-bound|0.0001+2*(0.1-0.0001)*abs($R-0.3)|0.1|$T|grid|0"
)
"$ANISO" generate square 20 -o "$W/grid.mesh" >/dev/null || { echo "aniso generate failed"; exit 1; }
"$ANISO" convert "$SRC/tests/data/hole.msh" "$W/hole.mesh" >/dev/null || { echo "aniso convert failed"; exit 1; }
for spec in "${fields[@]}"; do
  IFS='|' read -r name hr ht angle start strict <<<"$spec"
  cp "$W/$start.mesh" "$W/m.mesh"
  ok_run=1
  for cycle in 1 2 3 4 5; do
    "$ANISO" metric "$W/m.mesh" --sizes "$hr" "$ht" --angle "$angle" -o "$W/m.sol" -v -1 || { ok_run=0; break; }
    "$ANISO" adapt "$W/m.mesh" --metric "$W/m.sol" --hgrad -1 -o "$W/o.mesh" -v -1 2>"$W/err"
    rc=$?
    [ $rc -le 1 ] || { ok_run=0; echo "$name: cycle $cycle exit $rc: $(cat "$W/err")"; break; }
    mv "$W/o.mesh" "$W/m.mesh"
  done
  [ $ok_run = 1 ] || { fail "$name: the run stopped"; continue; }
  "$ANISO" metric "$W/m.mesh" --sizes "$hr" "$ht" --angle "$angle" -o "$W/m.sol" -v -1
  "$ANISO" stats "$W/m.mesh" --metric "$W/m.sol" --json >"$W/s.json" || { fail "$name: aniso stats refused the mesh"; continue; }
  wall=0
  if [ "$start" = hole ]; then
    wall=$($PY - "$W/m.mesh" <<'EOF'
import sys
# the vertices of the edges with ref 5 (the wall), from the Medit file
lines = open(sys.argv[1]).read().split("\n")
words = " ".join(lines).split()
i = words.index("Vertices"); n = int(words[i + 1])
xy = [(float(words[i + 2 + 3 * k]), float(words[i + 3 + 3 * k])) for k in range(n)]
j = words.index("Edges"); ne = int(words[j + 1]); worst = 0.0
for k in range(ne):
    a, b, ref = (int(w) for w in words[j + 2 + 3 * k: j + 5 + 3 * k])
    if ref == 5:
        for v in (a, b):
            x, y = xy[v - 1]
            worst = max(worst, abs(((x - 0.5) ** 2 + (y - 0.5) ** 2) ** 0.5 - 0.2))
print(worst)
EOF
)
  fi
  $PY "$SRC/tests/support/analytic_check.py" "$W/m.mesh" "$hr" "$ht" "$angle" >"$W/a.json" || { fail "$name: analytic_check.py"; continue; }
  line=$($PY -c "
import json; r = json.load(open('$W/a.json')); s = json.load(open('$W/s.json'))
print('%s: %d triangles, %.2f x the estimate, %.2f%% in band (vertex metric %.2f%%), q_min %.3f (a corner allows %.3f), wall %.1e' % ('$name',
      r['elements'], r['over_estimate'], 100 * r['in_band'], 100 * s['length']['in_band'], r['q_min'], r['corner_q_bound'], $wall))")
  met=$($PY -c "
import json; r = json.load(open('$W/a.json')); s = json.load(open('$W/s.json'))
print(int(r['in_band'] >= 0.97 and r['q_min'] >= min(0.4, 0.9 * r['corner_q_bound'])
          and 0.9 <= r['over_estimate'] <= 1.4 and $wall <= 1e-5 and s['quality']['inverted'] == 0))")
  if [ "$strict" = 1 ]; then
    [ "$met" = 1 ] && ok "$line" || fail "$line"
  else
    echo "printed (not asserted): $line$([ "$met" = 1 ] && echo ' [met]' || echo ' [unmet]')"
  fi
done
finish
