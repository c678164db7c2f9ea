#!/usr/bin/env bash
# Functions on tetrahedral meshes (issue 14, first part): aniso adapt --function, aniso hde (R7) and
# aniso error on a cube from `aniso generate`; z is still refused on a planar mesh.
source "$(dirname "$0")/lib.sh"
F='tanh(20*(sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.3))'  # a spherical layer
"$ANISO" generate cube 6 -o "$W/c.mesh" >/dev/null || fail "generate cube"
expect_rc 0 "adapt --function on tetrahedra" "$ANISO" adapt "$W/c.mesh" --function "$F" --target 5000 --cycles 3 -o "$W/f.mesh" --json
n=$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['after']['elements'])" "$W/out")
[ "$n" -ge 4250 ] && [ "$n" -le 5750 ] && pass "count $n within 15% of 5000" || fail "count $n"
expect_rc 0 "error on tetrahedra" "$ANISO" error "$W/f.mesh" --function "$F" --json
a=$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['l2'])" "$W/out")
"$ANISO" generate cube 9 -o "$W/u.mesh" >/dev/null  # 4374 tetrahedra, uniform
expect_rc 0 "error of the uniform cube" "$ANISO" error "$W/u.mesh" --function "$F" --json
u=$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['l2'])" "$W/out")
$PY -c "import sys; sys.exit(0 if float(sys.argv[1]) < 0.6 * float(sys.argv[2]) else 1)" "$a" "$u" \
  && pass "adapted L2 $a below 0.6 x uniform $u" || fail "adapted L2 $a vs uniform $u"
expect_rc 0 "hde on tetrahedra (R7)" "$ANISO" hde "$W/c.mesh" --function "$F" --target 4000 --cycles 3 -o "$W/h.mesh" --json
n=$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['after']['elements'])" "$W/out")
[ "$n" -ge 3400 ] && [ "$n" -le 4600 ] && pass "hde count $n within 15% of 4000" || fail "hde count $n"
# the same layer as a P1 field at the vertices (recovered gradient and Hessian)
$PY - "$W/c.mesh" "$W/c.sol" <<'PYEOF'
import math, sys
lines = open(sys.argv[1]).read().split("\n")
i = lines.index("Vertices"); n = int(lines[i + 1])
vals = []
for k in range(n):
    x, y, z = map(float, lines[i + 2 + k].split()[:3])
    vals.append(math.tanh(20 * (math.sqrt((x - .5) ** 2 + (y - .5) ** 2 + (z - .5) ** 2) - 0.3)))
open(sys.argv[2], "w").write("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n%d\n1 1\n%s\nEnd\n" % (n, "\n".join("%.17g" % v for v in vals)))
PYEOF
expect_rc 0 "hde --field on tetrahedra" "$ANISO" hde "$W/c.mesh" --field "$W/c.sol" --target 4000 --cycles 3 -o "$W/h2.mesh" --json
n=$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['after']['elements'])" "$W/out")
[ "$n" -ge 3400 ] && [ "$n" -le 4600 ] && pass "hde --field count $n within 15% of 4000" || fail "hde --field count $n"
expect_rc 2 "hde with both --function and --field refused" "$ANISO" hde "$W/c.mesh" --field "$W/c.sol" --function x --target 4000 -o "$W/h3.mesh"
"$ANISO" generate square 4 -o "$W/s.mesh" >/dev/null
expect_rc 2 "z on a planar mesh refused" "$ANISO" adapt "$W/s.mesh" --function "x + z" --target 100 -o "$W/z.mesh"
grep -q "uses z on a planar mesh" "$W/err" && pass "z named" || fail "z: $(head -c 200 "$W/err")"
finish
