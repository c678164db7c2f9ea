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
# a planar mesh written in Dimension 3 (Gmsh's .mesh of a 2D geometry): adapted as planar, written
# back in 3D; also seen from -z (clockwise in xy) and in the plane z = 1.5
$PY - "$W/sq.mesh" "$W/flat.mesh" "$W/flat_cw.mesh" <<'PYEOF' || fail "writing the flat meshes"
import sys
t = open(sys.argv[1]).read().split("\n")
def lift(z, flip):
    out, i = [], 0
    while i < len(t):
        line = t[i].strip()
        if line == "Dimension":
            out += ["Dimension", "3"]; i += 2; continue
        if line.startswith("Dimension "):
            out.append("Dimension 3"); i += 1; continue
        if line in ("Vertices", "Triangles"):
            n = int(t[i + 1]); out += [line, str(n)]
            for k in range(n):
                f = t[i + 2 + k].split()
                if line == "Vertices": out.append("%s %s %r %s" % (f[0], f[1], z, f[2]))
                else: out.append(" ".join([f[0], f[2], f[1], f[3]] if flip else f))
            i += n + 2; continue
        out.append(t[i]); i += 1
    return "\n".join(out)
open(sys.argv[2], "w").write(lift(0.0, False))
open(sys.argv[3], "w").write(lift(1.5, True))
PYEOF
for f in flat flat_cw; do
  expect_rc 0 "adapt a $f planar mesh in Dimension 3" "$ANISO" adapt "$W/$f.mesh" -hmax 0.05 -o "$W/${f}_out.mesh"
  $PY - "$W/$f.mesh" "$W/${f}_out.mesh" <<'PYEOF' && pass "$f: written back in Dimension 3 in its plane, refined" || fail "$f output"
import sys
def read(p):
    t = open(p).read().split()
    i = t.index("Dimension"); d = int(t[i + 1])
    i = t.index("Vertices"); n = int(t[i + 1])
    P = [tuple(float(t[i + 2 + (d + 1) * k + c]) for c in range(3)) for k in range(n)]
    j = t.index("Triangles"); m = int(t[j + 1])
    turn = set()
    for k in range(m):
        a, b, c = (P[int(t[j + 2 + 4 * k + q]) - 1] for q in range(3))
        turn.add((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0)
    return d, n, {p[2] for p in P}, turn
d0, n0, z0, turn0 = read(sys.argv[1]); d1, n1, z1, turn1 = read(sys.argv[2])
assert d1 == 3 and len(z1) == 1 and z1 == z0, (d1, z1, z0)
assert n1 > 2 * n0, (n0, n1)
assert len(turn0) == 1 and turn1 == turn0, (turn0, turn1)  # every triangle turns as the input's
PYEOF
  expect_rc 0 "stats of the $f output" "$ANISO" stats "$W/${f}_out.mesh"
done
finish
