#!/usr/bin/env bash
# aniso compare: e_tot = ∫ (u_h − u)², L2 and H1 semi errors of a P1 solution against an exact
# solution (closed forms of the interpolant of x²) and against a P1 reference on another mesh
# (exact for linear fields, close to the exact figures for a fine reference); bad input → exit 2
# with one line.
source "$(dirname "$0")/lib.sh"

# sol MESH EXPR OUT.sol: the P1 interpolant of EXPR(x, y) at the vertices of MESH (ASCII Medit)
sol() {
  $PY - "$1" "$2" "$3" <<'PYEOF'
import math, sys
words = open(sys.argv[1]).read().split()
i = words.index("Vertices"); n = int(words[i + 1])
xy = [(float(words[i + 2 + 3 * k]), float(words[i + 3 + 3 * k])) for k in range(n)]
f = eval("lambda x, y: " + sys.argv[2], {"math": math})
with open(sys.argv[3], "w") as out:
    out.write("MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n%d\n1 1\n" % n)
    out.write("".join("%.17g\n" % f(x, y) for x, y in xy))
    out.write("End\n")
PYEOF
}
# field JSON KEY: prints one key of a JSON object file
field() { $PY -c "import json, sys; v = json.load(open(sys.argv[1]))[sys.argv[2]]; print('null' if v is None else v)" "$1" "$2"; }

"$ANISO" generate square 10 -o "$W/g10.mesh" >/dev/null || { echo "generate failed"; exit 1; }
"$ANISO" generate square 7 -o "$W/g7.mesh" >/dev/null
"$ANISO" generate square 160 -o "$W/g160.mesh" >/dev/null
sol "$W/g10.mesh" "x * x" "$W/x2.sol"
sol "$W/g160.mesh" "x * x" "$W/x2_160.sol"
sol "$W/g10.mesh" "2 * x + 3 * y - 1" "$W/lin.sol"
sol "$W/g7.mesh" "2 * x + 3 * y - 1" "$W/lin7.sol"

# x² on the 10x10 grid: e = x(x − h) per column: ∫ e² = h⁴/30, ∫ |e'|² = h²/3 (h = 0.1)
expect_rc 0 "--exact x^2 --json" "$ANISO" compare "$W/g10.mesh" "$W/x2.sol" --exact 'x^2' --json
cp "$W/out" "$W/x2.json"
$PY - "$W/x2.json" <<'PYEOF' && pass "closed forms of x^2 on the 10x10 grid" || fail "x^2: $(cat "$W/x2.json")"
import json, math, sys
r = json.load(open(sys.argv[1])); h = 0.1
assert abs(r["e_tot"] / (h ** 4 / 30) - 1) < 1e-10, r["e_tot"]
assert abs(r["l2"] - math.sqrt(h ** 4 / 30)) < 1e-13, r["l2"]
assert abs(r["h1_semi"] - h / math.sqrt(3)) < 1e-12, r["h1_semi"]
assert r["elements"] == 200 and r["vertices"] == 121 and abs(r["sigma_max"] - 2) < 1e-12
assert r["subdivisions"] == 4 and r["degree"] == 8
PYEOF
expect_rc 0 "text output" "$ANISO" compare "$W/g10.mesh" "$W/x2.sol" --exact 'x^2'
grep -q "e_tot" "$W/out" && grep -q "L2" "$W/out" && grep -q "H1 semi" "$W/out" && grep -q "sigma_max 2" "$W/out" \
  && pass "text lists e_tot, L2, H1 semi, sigma_max" || fail "text output: $(cat "$W/out")"

# against P1 references: a linear field is the same on any mesh; the same field on the same mesh
expect_rc 0 "linear field against a 7x7 reference" "$ANISO" compare "$W/g10.mesh" "$W/lin.sol" --reference "$W/g7.mesh" "$W/lin7.sol" --json
e=$(field "$W/out" e_tot); h1=$(field "$W/out" h1_semi)
$PY -c "import sys; sys.exit(0 if float('$e') < 1e-24 else 1)" && [ "$h1" = null ] \
  && pass "linear: e_tot $e, no H1 against a reference" || fail "linear: e_tot $e, h1 $h1"
expect_rc 0 "field against itself" "$ANISO" compare "$W/g10.mesh" "$W/x2.sol" --reference "$W/g10.mesh" "$W/x2.sol" --json
e=$(field "$W/out" e_tot)
$PY -c "import sys; sys.exit(0 if float('$e') < 1e-28 else 1)" && pass "itself: e_tot $e" || fail "itself: e_tot $e"
# x² against its interpolant on 160x160: the reference's own error is (1/16)² smaller per point
expect_rc 0 "x^2 against a 160x160 reference" "$ANISO" compare "$W/g10.mesh" "$W/x2.sol" --reference "$W/g160.mesh" "$W/x2_160.sol" --json
e=$(field "$W/out" e_tot)
$PY -c "import sys; sys.exit(0 if abs(float('$e') / (1e-4 / 30) - 1) < 0.03 else 1)" \
  && pass "x^2 against 160x160: e_tot $e (exact 3.333e-06)" || fail "x^2 against 160x160: e_tot $e"
expect_rc 0 "--reference text" "$ANISO" compare "$W/g10.mesh" "$W/x2.sol" --reference "$W/g160.mesh" "$W/x2_160.sol"
grep -q "P1 reference" "$W/out" && ! grep -q "H1 semi" "$W/out" && pass "reference text: no H1 line" || fail "reference text: $(cat "$W/out")"
expect_rc 0 "--degree 4 --subdivisions 1" "$ANISO" compare "$W/g10.mesh" "$W/x2.sol" --exact 'x^2' --degree 4 --subdivisions 1 --json
e=$(field "$W/out" e_tot)  # degree 4 integrates the quartic e² exactly
$PY -c "import sys; sys.exit(0 if abs(float('$e') / (1e-4 / 30) - 1) < 1e-10 else 1)" && pass "degree 4: e_tot $e" || fail "degree 4: e_tot $e"

# bad input: exit 2, one line on stderr naming what is wrong (usage errors found by CLI11 add its
# "Run with --help" line: `usage` checks the first line only)
bad() {  # bad TEXT DESCRIPTION ARGS...
  local text=$1 what=$2; shift 2
  expect_rc 2 "$what" "$ANISO" compare "$@" || return
  [ "$(wc -l <"$W/err")" -eq 1 ] || { fail "$what: expected one line, got: $(cat "$W/err")"; return; }
  grep -qi -e "$text" "$W/err" || fail "$what: message lacks '$text': $(cat "$W/err")"
}
usage() {  # usage TEXT DESCRIPTION ARGS...
  local text=$1 what=$2; shift 2
  expect_rc 2 "$what" "$ANISO" compare "$@" || return
  head -1 "$W/err" | grep -qi -e "$text" || fail "$what: first line lacks '$text': $(cat "$W/err")"
}
bad "exactly one" "neither --exact nor --reference" "$W/g10.mesh" "$W/x2.sol"
bad "exactly one" "both --exact and --reference" "$W/g10.mesh" "$W/x2.sol" --exact x --reference "$W/g7.mesh" "$W/lin7.sol"
usage "reference" "--reference with one file" "$W/g10.mesh" "$W/x2.sol" --reference "$W/g7.mesh"
bad "missing.sol" "missing solution file" "$W/g10.mesh" "$W/missing.sol" --exact x
bad "missing.mesh" "missing mesh file" "$W/missing.mesh" "$W/x2.sol" --exact x
bad "lin7.sol" "solution of another mesh" "$W/g10.mesh" "$W/lin7.sol" --exact x
bad "lin.sol" "reference solution of another mesh" "$W/g10.mesh" "$W/x2.sol" --reference "$W/g7.mesh" "$W/lin.sol"
"$ANISO" metric "$W/g10.mesh" --function 'x^2' --target 200 -o "$W/metric.sol" -v -1 >/dev/null 2>&1
bad "scalar" "a metric (tensor) instead of a scalar" "$W/g10.mesh" "$W/metric.sol" --exact x
sed 's/^0$/nan/' "$W/x2.sol" >"$W/nan.sol"
bad "nan.sol" "non-finite value" "$W/g10.mesh" "$W/nan.sol" --exact x
bad "--exact" "expression syntax" "$W/g10.mesh" "$W/x2.sol" --exact 'x +* y'
bad "uses z" "z on a planar mesh" "$W/g10.mesh" "$W/x2.sol" --exact 'x + z'
usage "subdivisions" "--subdivisions 0" "$W/g10.mesh" "$W/x2.sol" --exact x --subdivisions 0
"$ANISO" generate cube 2 -o "$W/c2.mesh" >/dev/null
bad "Dimension 2" "a planar field on a tetrahedral mesh" "$W/c2.mesh" "$W/x2.sol" --exact x
# tetrahedra against an exact solution: u_h = P1 interpolant of x + 2y + 3z is exact
$PY - "$W/c2.mesh" "$W/lin3.sol" <<'PYEOF'
import sys
lines = open(sys.argv[1]).read().split("\n")
i = lines.index("Vertices"); n = int(lines[i + 1])
vals = [sum(c * float(t) for c, t in zip((1, 2, 3), lines[i + 2 + k].split()[:3])) for k in range(n)]
open(sys.argv[2], "w").write("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n%d\n1 1\n%s\nEnd\n" % (n, "\n".join("%.17g" % v for v in vals)))
PYEOF
"$ANISO" compare "$W/c2.mesh" "$W/lin3.sol" --exact 'x + 2*y + 3*z' --json >"$W/out" 2>"$W/err" || fail "compare on tetrahedra: $(head -c 200 "$W/err")"
$PY -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j['elements'] == 48 and float(j['l2']) < 1e-13 else 1)" "$W/out" \
  && pass "tetrahedra: a linear u is exact (L2 < 1e-13, 48 elements)" || fail "tetrahedra: $(cat "$W/out")"
"$ANISO" compare "$W/c2.mesh" "$W/lin3.sol" --exact 'x + 2*y + 3*z + x*y' --json >"$W/out" 2>"$W/err" || fail "compare on tetrahedra, quadratic"
$PY -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if float(j['l2']) > 1e-3 else 1)" "$W/out" \
  && pass "tetrahedra: another u is not" || fail "tetrahedra: $(cat "$W/out")"
# tetrahedra against a P1 reference on another tetrahedral mesh: a linear u is the same on any
# mesh; x y z on the 3^3 cube against its interpolant on 18^3 is within 10% of the exact figure
# (the reference's own error is (1/6)^2 smaller per point); a planar reference is refused
"$ANISO" generate cube 3 -o "$W/c3.mesh" >/dev/null
"$ANISO" generate cube 18 -o "$W/c18.mesh" >/dev/null
for m in c3 c18; do
  for f in lin xyz; do
    $PY - "$W/$m.mesh" "$W/${m}_$f.sol" "$f" <<'PYEOF'
import sys
lines = open(sys.argv[1]).read().split("\n")
i = lines.index("Vertices"); n = int(lines[i + 1])
vals = []
for k in range(n):
    x, y, z = map(float, lines[i + 2 + k].split()[:3])
    vals.append(x + 2 * y + 3 * z if sys.argv[3] == "lin" else x * y * z)
open(sys.argv[2], "w").write("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n%d\n1 1\n%s\nEnd\n" % (n, "\n".join("%.17g" % v for v in vals)))
PYEOF
  done
done
"$ANISO" compare "$W/c3.mesh" "$W/c3_lin.sol" --reference "$W/c18.mesh" "$W/c18_lin.sol" --json >"$W/out" 2>"$W/err" || fail "tetrahedra --reference: $(head -c 200 "$W/err")"
$PY -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if float(j['l2']) < 1e-12 else 1)" "$W/out" \
  && pass "tetrahedra --reference: a linear u agrees on two meshes" || fail "tetrahedra --reference linear: $(cat "$W/out")"
"$ANISO" compare "$W/c3.mesh" "$W/c3_xyz.sol" --reference "$W/c18.mesh" "$W/c18_xyz.sol" --json >"$W/ref" 2>"$W/err" || fail "tetrahedra --reference xyz"
"$ANISO" compare "$W/c3.mesh" "$W/c3_xyz.sol" --exact 'x*y*z' --json >"$W/ex" 2>"$W/err" || fail "tetrahedra --exact xyz"
$PY -c "import json,sys; r=json.load(open(sys.argv[1]))['e_tot']; e=json.load(open(sys.argv[2]))['e_tot']; print(r, e); sys.exit(0 if abs(r / e - 1) < 0.1 else 1)" "$W/ref" "$W/ex" \
  && pass "tetrahedra --reference: x y z within 10% of the exact e_tot" || fail "tetrahedra --reference xyz: $(cat "$W/ref") vs $(cat "$W/ex")"
bad "planar triangle mesh" "a planar reference for a planar mesh is asked" "$W/g10.mesh" "$W/x2.sol" --reference "$W/c3.mesh" "$W/c3_lin.sol"
bad "tetrahedral mesh" "a planar reference for tetrahedra" "$W/c2.mesh" "$W/lin3.sol" --reference "$W/g10.mesh" "$W/x2.sol"
finish
