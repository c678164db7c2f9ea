#!/usr/bin/env bash
# Surfaces from the command line (issue 13): a torus made by `aniso generate`, adapted to its
# exact geometry (--surface) and to itself (discrete), lifted to R6 (hde), a parametric patch;
# every result within its bound (the summary's distance, and ../shared/tools/surfcheck.py when it
# is there); bad surfaces refused with exit 2, the file and the triangle named, nothing written.
source "$(dirname "$0")/lib.sh"
TORUS='(sqrt(x^2+y^2)-1)^2+z^2-0.0625'
"$ANISO" generate torus 16 -o "$W/t.mesh" >/dev/null || fail "generate torus"
cp "$W/t.mesh" "$W/t.orig"
json_get() { $PY -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
le() { $PY -c "import sys; sys.exit(0 if float(sys.argv[1]) <= float(sys.argv[2]) else 1)" "$1" "$2"; }

expect_rc 0 "adapt --surface --hausd 2e-3" "$ANISO" adapt "$W/t.mesh" --surface "$TORUS" --hausd 2e-3 -o "$W/a.mesh" --json
cp "$W/out" "$W/a.json"
d=$(json_get "$W/a.json" "j['distance']['hausdorff']")
le "$d" 2e-3 && pass "exact: distance $d within 2e-3" || fail "exact: distance $d above 2e-3"
cmp -s "$W/t.mesh" "$W/t.orig" && pass "input unchanged" || fail "input modified"
[ -f "$W/a.sol" ] && pass "metric written beside" || fail "no a.sol"
if have_tools "surfcheck.py cross-check"; then
  $PY "$TOOLS/surfcheck.py" torus "$W/a.mesh" --json >"$W/sc.json" 2>"$W/err" || fail "surfcheck ran: $(head -c 300 "$W/err")"
  s=$(json_get "$W/sc.json" "j['dist_max']")
  le "$s" 2e-3 && pass "surfcheck: mesh to torus $s" || fail "surfcheck: mesh to torus $s above 2e-3"
  b=$(json_get "$W/sc.json" "j['bad_edges'] + j['misoriented_edges'] + j['degenerate']")
  [ "$b" = 0 ] && pass "surfcheck: closed, oriented" || fail "surfcheck: $b bad edges/orientations"
fi
expect_rc 0 "stats of the surface with its distance" "$ANISO" stats "$W/a.mesh" --surface "$TORUS" --json
s=$(json_get "$W/out" "j['distance']['to_surface_max']")
le "$s" 2e-3 && pass "stats agrees: $s" || fail "stats distance $s"

expect_rc 0 "adapt discrete (no --surface)" "$ANISO" adapt "$W/t.mesh" --hausd 2e-3 -o "$W/d.mesh" --json
d=$(json_get "$W/out" "j['distance']['hausdorff']")
le "$d" 2e-3 && pass "discrete: distance $d to the reconstruction" || fail "discrete: $d"
expect_rc 0 "exact distance of the discrete result" "$ANISO" stats "$W/d.mesh" --surface "$TORUS" --json
d=$(json_get "$W/out" "j['distance']['hausdorff']")
le "$d" 4e-3 && pass "discrete: distance $d to the exact torus (bound + the start's reconstruction)" || fail "discrete vs exact: $d"

expect_rc 0 "hde in R6, N 3000" "$ANISO" hde "$W/t.mesh" --surface "$TORUS" --target 3000 -o "$W/h.mesh" --json
n=$(json_get "$W/out" "j['after']['elements']")
[ "$n" -ge 2550 ] && [ "$n" -le 3450 ] && pass "hde count $n within 15%" || fail "hde count $n"

expect_rc 0 "parametric height field" "$ANISO" adapt --parametric "u; v; 0.3*exp(-20*((u-0.5)^2+(v-0.5)^2))" \
  --domain 0 1 0 1 --hausd 1e-3 -o "$W/p.mesh" --json
d=$(json_get "$W/out" "j['distance']['hausdorff']")
le "$d" 1e-3 && pass "parametric: distance $d" || fail "parametric: $d"

# bad surfaces: exit 2, named, nothing written
$PY - "$W/t.mesh" "$W" <<'PYEOF' || fail "making the bad surfaces"
import sys
src, w = sys.argv[1], sys.argv[2]
lines = open(src).read().split("\n")
i = lines.index("Triangles")
n = int(lines[i + 1])
def write(name, tris, extra_vertex=None):
    out = lines[:i] + ["Triangles", str(len(tris))] + tris + ["End"]
    if extra_vertex is not None:
        j = out.index("Vertices")
        out[j + 1] = str(int(out[j + 1]) + 1)
        out.insert(j + 2 + int(out[j + 1]) - 1, extra_vertex)
    open(w + "/" + name, "w").write("\n".join(out) + "\n")
tris = lines[i + 2:i + 2 + n]
a, b, c, r = tris[4].split()
write("flip.mesh", tris[:4] + [" ".join([a, c, b, r])] + tris[5:])
write("dup.mesh", tris + [tris[7]])
nv = int(lines[lines.index("Vertices") + 1])
a, b, c, r = tris[0].split()
write("fin.mesh", tris + [" ".join([a, b, str(nv + 1), r])], extra_vertex="0 0 3 0")
v = lines.index("Vertices") + 2
lines[v] = "nan 0 0 0"
write("nan.mesh", tris)
PYEOF
for bad in flip:orientation dup:duplicates fin:non-manifold nan:; do
  f=${bad%%:*}; why=${bad#*:}
  expect_rc 2 "bad surface $f refused" "$ANISO" adapt "$W/$f.mesh" --surface "$TORUS" -o "$W/$f.o.mesh"
  grep -q "$f.mesh" "$W/err" && pass "$f: the file named" || fail "$f: file not named: $(head -c 200 "$W/err")"
  [ -z "$why" ] || { grep -q "$why" "$W/err" && pass "$f: '$why' said" || fail "$f: no '$why': $(head -c 200 "$W/err")"; }
  [ ! -e "$W/$f.o.mesh" ] && pass "$f: nothing written" || fail "$f: output written"
done
expect_rc 2 "a surface far from --surface refused" "$ANISO" adapt "$W/t.mesh" --surface "x^2+y^2+z^2-100" -o "$W/far.mesh"
grep -q "vertex 1 is not near the surface" "$W/err" && pass "far: vertex named" || fail "far: $(head -c 200 "$W/err")"
expect_rc 2 "--parametric with x refused" "$ANISO" adapt --parametric "x; v; u" --domain 0 1 0 1 -o "$W/px.mesh"
finish
