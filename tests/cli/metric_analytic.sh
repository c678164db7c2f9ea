#!/usr/bin/env bash
# aniso metric --sizes [--angle | --axes] and --tensor: closed-form metrics sampled at the vertices
# (the values, the complexity, the bounds), bad input (exit 2, one line naming the option and the
# vertex, nothing written), and, when ../shared is beside the clone, that every case of
# tests/support/cases.sh equals ../shared/tools/cases.py's metric (gen.py --resample) on the
# same vertices.
source "$(dirname "$0")/lib.sh"
"$ANISO" generate square 8 -o "$W/sq.mesh" >/dev/null && "$ANISO" generate cube 3 -o "$W/cube.mesh" >/dev/null \
  || { echo "aniso generate failed"; exit 1; }

# values FILE.sol: the tensors of a Medit ASCII .sol, one per line (for the checks below)
values() { awk '/^SolAtVertices/{getline n; getline t; for (i = 0; i < n; i++) {getline l; print l}; exit}' "$1"; }
# points FILE.mesh: the vertex coordinates, one per line
points() { awk '/^Dimension/{getline d; if (d == "") d = $2} /^Vertices/{getline n; for (i = 0; i < n; i++) {getline l; $0 = l; NF = d; print}; exit}' "$1"; }

# --sizes along x and y: the exact diagonal 1/h²
expect_rc 0 "--sizes (linear-2d)" "$ANISO" metric "$W/sq.mesh" --sizes 0.1 '0.001 + 2*(0.1 - 0.001)*abs(y - 0.5)' -o "$W/lin.sol"
grep -q "analytic metric" "$W/out" && pass "reported as an analytic metric" || fail "summary: $(cat "$W/out")"
$PY - <(points "$W/sq.mesh") <(values "$W/lin.sol") <<'PYEOF' && pass "m11 = 1/0.1², m12 = 0, m22 = 1/hy(y)² at every vertex" || fail "--sizes values"
import sys
pts = [list(map(float, l.split())) for l in open(sys.argv[1])]
ms = [list(map(float, l.split())) for l in open(sys.argv[2])]
assert len(pts) == len(ms) == 81, (len(pts), len(ms))
for (x, y), (a, b, c) in zip(pts, ms):
    hy = 0.001 + 2 * (0.1 - 0.001) * abs(y - 0.5)
    assert a == 1 / (0.1 * 0.1) and b == 0 and abs(c * hy * hy - 1) < 1e-15, (x, y, a, b, c)
PYEOF

# --angle: the rotated ellipse; its complexity is exact (a constant metric): 1/(0.05·0.005) = 4000
expect_rc 0 "--sizes --angle (rotated-2d)" "$ANISO" metric "$W/sq.mesh" --sizes 0.05 0.005 --angle 'pi/6' -o "$W/rot.sol"
grep -q "complexity 4000 (about 9238 elements)" "$W/out" && pass "complexity 4000, (4/√3)·4000 = 9238 elements" || fail "complexity: $(cat "$W/out")"
$PY - <(values "$W/rot.sol") <<'PYEOF' && pass "sizes 0.05 along (cos 30°, sin 30°), 0.005 across" || fail "--angle values"
import math, sys
for l in open(sys.argv[1]):
    a, b, c = map(float, l.split())
    size = lambda u, v: 1 / math.sqrt(a * u * u + 2 * b * u * v + c * v * v)
    c6, s6 = math.cos(math.pi / 6), math.sin(math.pi / 6)
    assert abs(size(c6, s6) / 0.05 - 1) < 1e-12 and abs(size(-s6, c6) / 0.005 - 1) < 1e-12, (a, b, c)
PYEOF
# --axes with an unnormalised direction gives the same tensors; --tensor reads them back
expect_rc 0 "--sizes --axes" "$ANISO" metric "$W/sq.mesh" --sizes 0.05 0.005 --axes 'sqrt(3)' 1 -o "$W/rot_axes.sol"
read -r m11 m12 m22 < <(values "$W/rot.sol" | head -1)
expect_rc 0 "--tensor" "$ANISO" metric "$W/sq.mesh" --tensor "$m11" "$m12" "$m22" -o "$W/rot_tensor.sol"
$PY - <(values "$W/rot.sol") <(values "$W/rot_axes.sol") <(values "$W/rot_tensor.sol") <<'PYEOF' && pass "--angle, --axes and --tensor give the same tensors" || fail "--axes / --tensor differ"
import sys
a, b, c = ([list(map(float, l.split())) for l in open(p)] for p in sys.argv[1:4])
for x, y, z in zip(a, b, c):
    for i in range(3):
        assert abs(x[i] - y[i]) <= 1e-12 * x[2] and abs(x[i] - z[i]) <= 1e-12 * x[2], (x, y, z)
PYEOF

# 3D: polar-1 by --angle about z and by --axes; the tensor of a volume mesh has 6 components
polar=(--sizes '0.001 + 2*(0.1 - 0.001)*abs(hypot(x, y) - 0.5)' 0.1 0.1)
expect_rc 0 "3D --sizes --angle (polar1-3d)" "$ANISO" metric "$W/cube.mesh" "${polar[@]}" --angle 'atan2(y, x)' -o "$W/polar.sol"
expect_rc 0 "3D --sizes --axes" "$ANISO" metric "$W/cube.mesh" "${polar[@]}" --axes 'if(hypot(x, y) > 0, x, 1)' y 0 0 0 1 -o "$W/polar_axes.sol"
$PY - <(points "$W/cube.mesh") <(values "$W/polar.sol") <(values "$W/polar_axes.sol") <<'PYEOF' && pass "hr along the radius, 0.1 around it and along z, both ways" || fail "3D values"
import math, sys
pts = [list(map(float, l.split())) for l in open(sys.argv[1])]
a, b = ([list(map(float, l.split())) for l in open(p)] for p in sys.argv[2:4])
assert len(pts) == len(a) == len(b) == 64
for (x, y, z), m, n in zip(pts, a, b):
    assert len(m) == 6
    hr = 0.001 + 2 * (0.1 - 0.001) * abs(math.hypot(x, y) - 0.5)
    t = math.atan2(y, x)
    M = [[m[0], m[1], m[3]], [m[1], m[2], m[4]], [m[3], m[4], m[5]]]
    size = lambda u: 1 / math.sqrt(sum(u[i] * M[i][j] * u[j] for i in range(3) for j in range(3)))
    assert abs(size((math.cos(t), math.sin(t), 0)) / hr - 1) < 1e-12, (x, y, z, m)
    assert abs(size((-math.sin(t), math.cos(t), 0)) / 0.1 - 1) < 1e-12 and abs(size((0, 0, 1)) / 0.1 - 1) < 1e-12
    assert all(abs(p - q) <= 1e-9 * max(m) for p, q in zip(m, n)), (m, n)
PYEOF
expect_rc 0 "3D --tensor" "$ANISO" metric "$W/cube.mesh" --tensor 100 0 100 0 0 '100 + 900*z' -o "$W/t3.sol"
[ "$(values "$W/t3.sol" | tail -1)" = "100 0 100 0 0 1000" ] && pass "Medit order m11 m12 m22 m13 m23 m33" || fail "3D tensor: $(values "$W/t3.sol" | tail -1)"

# the bounds apply as to the other metrics: sizes clipped to [--hmin, --hmax]
expect_rc 0 "--hmin --hmax clip the sizes" "$ANISO" metric "$W/sq.mesh" --sizes 'x + 1e-6' 2 --hmin 0.01 --hmax 1 -o "$W/clip.sol"
$PY - <(values "$W/clip.sol") <<'PYEOF' && pass "sizes in [0.01, 1], both ends reached" || fail "clip"
import sys
m = [list(map(float, l.split())) for l in open(sys.argv[1])]
for a, b, c in m:  # eigenvalues 1/h² in [1, 1e4]; H2 = 2 becomes 1
    assert b == 0 and 1 - 1e-12 <= a <= 1e4 * (1 + 1e-12) and abs(c - 1) < 1e-12, (a, b, c)
assert abs(max(a for a, _, _ in m) / 1e4 - 1) < 1e-12 and abs(min(a for a, _, _ in m) - 1) < 1e-12
PYEOF

# the stats of a mesh in the written metric report the complexity aniso metric printed
expect_rc 0 "metric of the cube" "$ANISO" metric "$W/cube.mesh" "${polar[@]}" --angle 'atan2(y, x)' -o "$W/polar.sol"
printed=$(sed -n 's/.*complexity \([0-9.e+]*\) .*/\1/p' "$W/out")
expect_rc 0 "stats of the cube in it" "$ANISO" stats "$W/cube.mesh" --metric "$W/polar.sol" --json
$PY -c "import json,sys; r=json.load(open('$W/out')); sys.exit(0 if abs(r['complexity'] / $printed - 1) < 1e-5 and abs(r['measure'] - 1) < 1e-12 else 1)" \
  && pass "stats: the same complexity ($printed), volume 1" || fail "stats complexity: $(head -c 300 "$W/out")"

# bad input: exit 2, one line naming the option (and the vertex), nothing written
refused() {  # refused TEXT ARGS...
  local text=$1; shift
  rm -f "$W/bad.sol"
  "$ANISO" metric "$@" -o "$W/bad.sol" >"$W/out" 2>"$W/err"
  local rc=$?
  [ $rc -eq 2 ] || { fail "$*: exit $rc, expected 2 ($(head -c 300 "$W/err"))"; return; }
  [ "$(wc -l <"$W/err")" -eq 1 ] || { fail "$*: expected one line: $(cat "$W/err")"; return; }
  grep -qF -e "$text" "$W/err" || { fail "$*: message lacks '$text': $(cat "$W/err")"; return; }
  [ -e "$W/bad.sol" ] && { fail "$*: output written"; return; }
  pass "refused: $(cat "$W/err")"
}
refused "--sizes: H2 'y - 0.5' is -0.5 at vertex 1 (0, 0): a size must be > 0" "$W/sq.mesh" --sizes 0.1 'y - 0.5'
refused "--sizes: H1 '1/abs(x - 0.5)' is inf at vertex 37 (0.5, 0): not finite" "$W/sq.mesh" --sizes '1/abs(x - 0.5)' 0.1
refused "--sizes: H2 'sqrt(y - 1)' is nan at vertex 1 (0, 0)" "$W/sq.mesh" --sizes 0.1 'sqrt(y - 1)'
refused "--sizes: H1 '0' is 0 at vertex 1" "$W/sq.mesh" --sizes 0 0.1
refused "--angle: the angle 'log(x)' is -inf at vertex 1 (0, 0)" "$W/sq.mesh" --sizes 0.1 0.1 --angle 'log(x)'
refused "--axes: U1 is zero at vertex 41 (0.5, 0.5)" "$W/sq.mesh" --sizes 0.1 0.2 --axes 'x - 0.5' 'y - 0.5'
refused "--axes: U1 is zero or U2 is parallel to it at vertex 1 (0, 0, 0)" "$W/cube.mesh" "${polar[@]}" --axes x y 0 y x 0
refused "--tensor: the tensor at vertex 1 (0, 0) is not positive definite (eigenvalues -1, 1)" "$W/sq.mesh" --tensor 0 1 0
refused "--tensor: m12 'x/y' is nan at vertex 1 (0, 0)" "$W/sq.mesh" --tensor 1 'x/y' 1
refused "--sizes: a planar mesh takes 2 sizes, got 3" "$W/sq.mesh" --sizes 1 1 1
refused "--sizes: a volume mesh takes 3 sizes, got 2" "$W/cube.mesh" --sizes 1 1
refused "--tensor: a volume mesh takes 6 components" "$W/cube.mesh" --tensor 1 0 1
refused "--sizes: '1 + z' reads z, but the mesh is planar" "$W/sq.mesh" --sizes 1 '1 + z'
refused "--angle: give the axes by --angle or by --axes, not both" "$W/sq.mesh" --sizes 1 1 --angle 0 --axes 1 0
refused "--angle: sets the axes of --sizes, which is missing" "$W/sq.mesh" --angle 0.5
refused "--tensor: a tensor has its own axes" "$W/sq.mesh" --tensor 1 0 1 --angle 0.5
refused "--sizes: unknown variable 'q'" "$W/sq.mesh" --sizes 1 'q + 1'
refused "--sizes: expected a number" "$W/sq.mesh" --sizes 1 'y +'
refused "give exactly one of" "$W/sq.mesh" --sizes 1 1 --natural

# every case of tests/support/cases.sh against ../shared/tools/cases.py, on a grid and on an
# adapted mesh (vertices off the grid lines), through gen.py --resample
if have_tools "comparison of tests/support/cases.sh with cases.py (gen.py --resample)"; then
  "$ANISO" adapt "$W/sq.mesh" --metric "$W/rot.sol" -o "$W/rot_adapted.mesh" -v -1 >/dev/null 2>&1
  "$ANISO" adapt "$W/cube.mesh" --metric "$W/polar.sol" -o "$W/polar_adapted.mesh" -v -1 >/dev/null 2>&1
  for case_ in linear-2d linear-2d-fine linear-2d-x10 rotated-2d linear-3d linear-3d-ugawg linear-3d-x2 polar1-3d; do
    shape=$(case_shape "$case_")
    for mesh in "$W/$( [ "$shape" = square ] && echo sq || echo cube).mesh" "$W/$( [ "$shape" = square ] && echo rot || echo polar)_adapted.mesh"; do
      case_resample "$case_" "$mesh" "$W/ours.sol" || { fail "$case_: aniso metric"; continue; }
      $PY "$TOOLS/gen.py" --resample "$case_" "$mesh" "$W/ref.sol" || { fail "$case_: gen.py --resample"; continue; }
      if $PY - <(values "$W/ours.sol") <(values "$W/ref.sol") <<'PYEOF' >"$W/cmp"; then pass "$case_ on $(basename "$mesh"): $(cat "$W/cmp")"; else fail "$case_ on $(basename "$mesh"): $(cat "$W/cmp")"; fi
import sys
a, b = ([list(map(float, l.split())) for l in open(p)] for p in sys.argv[1:3])
assert len(a) == len(b) and len(a) > 0, (len(a), len(b))
worst = max(max(abs(x - y) for x, y in zip(m, n)) / max(abs(y) for y in n) for m, n in zip(a, b))
print("%d tensors equal cases.py's to %.1e of their largest entry" % (len(a), worst))
sys.exit(0 if worst <= 1e-12 else 1)
PYEOF
    done
  done
  # the start of the protocol: case_start (aniso generate + aniso metric) writes gen.py's files
  for spec in "linear-2d 20" "linear-3d-ugawg 10"; do
    set -- $spec
    case_start "$1" "$2" "$W/start" && $PY "$TOOLS/gen.py" "$1" "$2" "$W/gen" || { fail "$1: start files"; continue; }
    $PY - "$W/start.mesh" "$W/gen.mesh" <(values "$W/start.sol") <(values "$W/gen.sol") <<'PYEOF' >"$W/cmp" \
      && pass "$1 $2: $(cat "$W/cmp")" || fail "$1 $2: $(cat "$W/cmp")"
import sys
def blocks(path):
    tok, out, i = open(path).read().split(), {}, 0
    per = {"Edges": 3, "Triangles": 4, "Tetrahedra": 5, "Corners": 1}
    while tok[i] != "End":
        if tok[i] in ("MeshVersionFormatted", "Dimension"):
            dim = int(tok[i + 1]) if tok[i] == "Dimension" else 0
            i += 2
            continue
        k, n = per.get(tok[i], dim + 1), int(tok[i + 1])
        out[tok[i]] = [tuple(tok[i + 2 + j * k:i + 2 + (j + 1) * k]) for j in range(n)]
        i += 2 + n * k
    out["Vertices"] = [tuple(map(float, v)) for v in out["Vertices"]]
    return out
a, b = blocks(sys.argv[1]), blocks(sys.argv[2])
assert a["Vertices"] == b["Vertices"], "vertices differ"
assert a.get("Tetrahedra") == b.get("Tetrahedra"), "tetrahedra differ"
if "Edges" in b:  # planar: the same triangles and boundary edges in the same order
    assert a["Triangles"] == b["Triangles"] and a["Edges"] == b["Edges"], "triangles or edges differ"
else:  # the cube's boundary triangles: the same ones with the same refs (aniso orients them outwards)
    key = lambda t: (tuple(sorted(t[:3])), t[3])
    assert sorted(map(key, a["Triangles"])) == sorted(map(key, b["Triangles"])), "boundary triangles differ"
ours, theirs = ([list(map(float, l.split())) for l in open(p)] for p in sys.argv[3:5])
assert len(ours) == len(a["Vertices"]) and ours == theirs, "metrics differ"
print("aniso generate + aniso metric write gen.py's mesh and metric bit for bit (%d vertices)" % len(a["Vertices"]))
PYEOF
  done
fi
finish
