#!/usr/bin/env bash
# aniso metric: Hessian metrics from a function or a field (targets, errors, BAMG spellings), the
# natural and interface metrics, intersection; the .sol it writes feeds aniso adapt.
source "$(dirname "$0")/lib.sh"
F2='tanh(60*x)-tanh(60*(x-y)-30)'
"$ANISO" generate square 20 -o "$W/s.mesh" >/dev/null || { echo "aniso generate failed"; exit 1; }

# sol_info FILE: "<dimension> <count> <type>" of a Medit ASCII .sol
sol_info() { awk '/^Dimension/{getline d; if (d=="") d=$2} /^SolAtVertices/{getline n; getline t; print d, n, t; exit}' "$1"; }
# json_field KEY: KEY of the JSON object in $W/out
json_field() { $PY -c "import json,sys; print(json.load(open('$W/out'))[sys.argv[1]])" "$1"; }

# --function --target: the metric's complexity is the target; adapting to it gives about N triangles
expect_rc 0 "metric --function --target" "$ANISO" metric "$W/s.mesh" --function "$F2" --target 3000 --hmax 0.3 -o "$W/m.sol"
grep -q "about 300[0-9] elements\|about 299[0-9] elements" "$W/out" && pass "complexity matches the target: $(cat "$W/out")" \
  || fail "complexity does not match 3000: $(cat "$W/out")"
[ "$(sol_info "$W/m.sol")" = "2 441 1 3" ] && pass "2D tensor sol, one per vertex" || fail "sol header: $(sol_info "$W/m.sol")"
expect_rc 0 "adapt to the written metric" "$ANISO" adapt "$W/s.mesh" --metric "$W/m.sol" -o "$W/a.mesh" --hmax 0.3 --json
n=$($PY -c "import json; print(json.load(open('$W/out'))['after']['elements'])")
$PY -c "import sys; sys.exit(0 if 0.8 <= $n / 3000 <= 1.3 else 1)" && pass "one adaptation: $n triangles for 3000" || fail "$n triangles for 3000"

# --err: the max-norm metric c/ε|H|; a smaller ε gives a larger metric, by 1/ε on the same mesh
expect_rc 0 "metric --err" "$ANISO" metric "$W/s.mesh" --function 'x^2 + 3*y^2' --err 1e-3 -o "$W/e1.sol" --hgrad -1
expect_rc 0 "metric --err (10x smaller)" "$ANISO" metric "$W/s.mesh" --function 'x^2 + 3*y^2' --err 1e-4 -o "$W/e2.sol" --hgrad -1
$PY - "$W/e1.sol" "$W/e2.sol" <<'PYEOF' && pass "M = (2/9)/ε |H| exactly, scales as 1/ε" || fail "max-norm metric values"
import sys
def rows(p):
    t = open(p).read().split()
    i = t.index("SolAtVertices")
    n = int(t[i + 1]); v = list(map(float, t[i + 4:i + 4 + 3 * n]))
    return [v[3 * k:3 * k + 3] for k in range(n)]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
for r in a:  # |H| = diag(2, 6)
    assert abs(r[0] - 2 / 9 / 1e-3 * 2) < 1e-6 * r[0] and abs(r[1]) < 1e-6 and abs(r[2] - 2 / 9 / 1e-3 * 6) < 1e-6 * r[2], r
for r, s in zip(a, b):
    assert abs(s[0] / r[0] - 10) < 1e-9, (r, s)
PYEOF

# BAMG spellings: --iso gives isotropic tensors, --anisomax bounds the aspect ratio, --ratio = --hgrad
expect_rc 0 "--iso" "$ANISO" metric "$W/s.mesh" --function "$F2" --err 1e-2 --iso -o "$W/iso.sol"
expect_rc 0 "--anisomax --ratio --hmin --hmax" "$ANISO" metric "$W/s.mesh" --function "$F2" --err 1e-2 --anisomax 10 --ratio 1.5 --hmin 1e-3 --hmax 0.2 -o "$W/bamg.sol"
$PY - "$W/iso.sol" "$W/bamg.sol" <<'PYEOF' && pass "iso tensors are isotropic; aspect <= 10 and sizes in [1e-3, 0.2]" || fail "--iso / --anisomax / bounds"
import sys, math
def rows(p):
    t = open(p).read().split()
    i = t.index("SolAtVertices")
    n = int(t[i + 1]); v = list(map(float, t[i + 4:i + 4 + 3 * n]))
    return [v[3 * k:3 * k + 3] for k in range(n)]
for a, b, c in rows(sys.argv[1]):
    assert abs(b) <= 1e-9 * a and abs(a - c) <= 1e-9 * a, (a, b, c)
for a, b, c in rows(sys.argv[2]):
    m = (a + c) / 2; r = math.sqrt(((a - c) / 2) ** 2 + b * b)
    lo, hi = m - r, m + r
    assert hi / lo <= 100 * (1 + 1e-9), (a, b, c)
    assert 1 / math.sqrt(lo) <= 0.2 * (1 + 1e-9) and 1 / math.sqrt(hi) >= 1e-3 * (1 - 1e-9), (a, b, c)
PYEOF
expect_rc 0 "--error-norm h1 --target" "$ANISO" metric "$W/s.mesh" --function "$F2" --error-norm h1 --target 2000 -o "$W/h1.sol"
expect_rc 0 "--error-norm linf --target, exact Hessian" "$ANISO" metric "$W/s.mesh" --function "$F2" --error-norm linf --target 2000 --hessian exact -o "$W/linf.sol"

# --field: the recovered Hessian of a P1 field from a .sol (type 1) is exact for a quadratic
$PY - "$W/s.mesh" "$W/q.sol" <<'PYEOF'
import sys
t = open(sys.argv[1]).read().split()
i = t.index("Vertices"); n = int(t[i + 1])
xy = [(float(t[i + 2 + 3 * k]), float(t[i + 3 + 3 * k])) for k in range(n)]
with open(sys.argv[2], "w") as fh:
    fh.write(f"MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n{n}\n1 1\n")
    for x, y in xy:
        fh.write(f"{x * x + 3 * y * y!r}\n")
    fh.write("End\n")
PYEOF
expect_rc 0 "--field" "$ANISO" metric "$W/s.mesh" --field "$W/q.sol" --err 1e-3 --hgrad -1 -o "$W/f.sol"
$PY - "$W/f.sol" "$W/e1.sol" <<'PYEOF' && pass "--field of x²+3y² gives the metric of --function" || fail "--field metric differs"
import sys
def vals(p):
    t = open(p).read().split(); i = t.index("SolAtVertices"); n = int(t[i + 1])
    return list(map(float, t[i + 4:i + 4 + 3 * n]))
for a, b in zip(vals(sys.argv[1]), vals(sys.argv[2])):
    assert abs(a - b) <= 1e-6 * max(1.0, abs(b)), (a, b)
PYEOF

# natural, interface, intersection
expect_rc 0 "--natural" "$ANISO" metric "$W/s.mesh" --natural -o "$W/nat.sol"
expect_rc 0 "--natural --layers" "$ANISO" metric "$W/s.mesh" --natural --layers 3 -o "$W/nat3.sol"
expect_rc 0 "--interface --function (uniform background)" "$ANISO" metric "$W/s.mesh" --interface --function 'sqrt((x-0.51)^2+(y-0.52)^2)-0.25' \
  --layers 4 --width 0.02 --background uniform 0.1 -o "$W/int.sol"
$PY - "$W/s.mesh" "$W/level.sol" <<'PYEOF'
import sys, math
t = open(sys.argv[1]).read().split()
i = t.index("Vertices"); n = int(t[i + 1])
with open(sys.argv[2], "w") as fh:
    fh.write(f"MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n{n}\n1 1\n")
    for k in range(n):
        x, y = float(t[i + 2 + 3 * k]), float(t[i + 3 + 3 * k])
        fh.write(f"{x - 0.37!r}\n")
    fh.write("End\n")
PYEOF
expect_rc 0 "--interface FIELD.sol (natural background)" "$ANISO" metric "$W/s.mesh" --interface "$W/level.sol" --layers 4 --width 0.02 -o "$W/int2.sol"
expect_rc 0 "--interface FIELD.sol --background FILE" "$ANISO" metric "$W/s.mesh" --interface "$W/level.sol" --layers 4 --width 0.02 --background "$W/nat.sol" -o "$W/int3.sol"
expect_rc 0 "--intersect" "$ANISO" metric --intersect "$W/m.sol" "$W/int.sol" "$W/s.mesh" -o "$W/x.sol"
$PY - "$W/m.sol" "$W/int.sol" "$W/x.sol" <<'PYEOF' && pass "the intersection is larger than both (sizes only shrink)" || fail "intersection"
import sys
def rows(p):
    t = open(p).read().split(); i = t.index("SolAtVertices"); n = int(t[i + 1])
    v = list(map(float, t[i + 4:i + 4 + 3 * n])); return [v[3 * k:3 * k + 3] for k in range(n)]
for a, b, c in zip(rows(sys.argv[1]), rows(sys.argv[2]), rows(sys.argv[3])):
    for m in (a, b):  # c - m must be positive semi-definite
        d = [c[0] - m[0], c[1] - m[1], c[2] - m[2]]
        tol = 1e-9 * (abs(c[0]) + abs(c[2]))
        assert d[0] >= -tol and d[2] >= -tol and d[0] * d[2] - d[1] ** 2 >= -tol * (abs(d[0]) + abs(d[2]) + tol), (a, b, c)
PYEOF

# 3D: a tetrahedral mesh gets 6-component tensors
"$ANISO" generate cube 3 -o "$W/c.mesh" >/dev/null || fail "aniso generate cube"
expect_rc 0 "3D --function --err" "$ANISO" metric "$W/c.mesh" --function 'x^2 + y*z' --err 1e-2 -o "$W/c3.sol"
[ "$(sol_info "$W/c3.sol" | cut -d' ' -f1,3,4)" = "3 1 3" ] && pass "3D tensor sol" || fail "3D sol: $(sol_info "$W/c3.sol")"
expect_rc 0 "3D --natural" "$ANISO" metric "$W/c.mesh" --natural -o "$W/c3n.sol"

# usage errors
expect_rc 2 "two modes" "$ANISO" metric "$W/s.mesh" --natural --function x -o "$W/bad.sol"
expect_rc 2 "no mode" "$ANISO" metric "$W/s.mesh" -o "$W/bad.sol"
expect_rc 2 "output not .sol" "$ANISO" metric "$W/s.mesh" --natural -o "$W/bad.mesh"
expect_rc 2 "interface without width" "$ANISO" metric "$W/s.mesh" --interface --function x --layers 3 -o "$W/bad.sol"
[ ! -e "$W/bad.sol" ] && [ ! -e "$W/bad.mesh" ] && pass "nothing written on usage errors" || fail "output written on error"
finish
