#!/usr/bin/env bash
# Files for other tools (issue 12): the .msh Aniso writes is read by meshio (Debian's
# python3-meshio, an independent reader) with its physical names and the metric as point data;
# names survive adaptation; the .vtu is read too; FreeFEM's own .msh (savemesh) is read.
source "$(dirname "$0")/lib.sh"
"$ANISO" generate square 10 -o "$W/sq.mesh" >/dev/null || { echo "generate failed"; exit 1; }
"$ANISO" convert "$W/sq.mesh" "$W/sq.msh" >/dev/null || fail "convert to .msh"
# name the four sides as a Gmsh user would
sed -i 's/"ref1"/"bottom"/; s/"ref2"/"right"/; s/"ref3"/"top"/; s/"ref4"/"left wall"/' "$W/sq.msh"
expect_rc 0 "adapt IN.msh -o OUT.msh" "$ANISO" adapt "$W/sq.msh" -hmax 0.05 -o "$W/out.msh" --vtu "$W/out.vtu"
grep -q '"left wall"' "$W/out.msh" && grep -q '"bottom"' "$W/out.msh" && pass "physical names kept through adaptation" || fail "names lost: $(grep -A6 PhysicalNames "$W/out.msh")"
grep -q '\$NodeData' "$W/out.msh" && pass "the metric is written inside (\$NodeData)" || fail "no \$NodeData"
$PY - "$W/out.msh" "$W/out.vtu" <<'PYEOF' && pass "meshio reads the .msh (names, metric) and the .vtu" || fail "meshio"
import sys, meshio
m = meshio.read(sys.argv[1])
assert "metric" in m.point_data, m.point_data.keys()
assert m.point_data["metric"].shape[0] == len(m.points)
for name in ("bottom", "right", "top", "left wall"): assert name in m.field_data, m.field_data
tri = sum(len(c.data) for c in m.cells if c.type == "triangle")
assert tri > 500, tri
v = meshio.read(sys.argv[2])
assert sum(len(c.data) for c in v.cells if c.type == "triangle") == tri
PYEOF
expect_rc 0 "stats OUT.msh takes the metric inside it" "$ANISO" stats "$W/out.msh"
grep -q "^metric  .*out.msh (\$NodeData)" "$W/out" && pass "named as the metric" || fail "$(head -1 "$W/out")"
# FreeFEM's savemesh format: "nv nt nbe", vertices, triangles, boundary edges (labels)
printf '4 2 4\n0 0 1\n1 0 2\n1 1 2\n0 1 1\n1 2 3 0\n1 3 4 0\n1 2 1\n2 3 2\n3 4 3\n4 1 4\n' >"$W/ff.msh"
expect_rc 0 "adapt a FreeFEM .msh" "$ANISO" adapt "$W/ff.msh" -hmax 0.2 -o "$W/ff_out.mesh"
finish
