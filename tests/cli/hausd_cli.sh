#!/usr/bin/env bash
# -hausd on curved boundaries (issue 12): a square with a circular hole given by 26 vertices,
# read as a Gmsh file, adapted as MMG users write it (-hmax 0.05 -hausd 1e-4): every hole edge
# within 1e-4 of the circle on 11 points per edge; the summary reports the deviation.
source "$(dirname "$0")/lib.sh"
$PY - "$W/hole.mesh" <<'PYEOF' || { echo "hole mesh"; exit 1; }
# the square [-1, 1]² around a hole of radius 0.3: rings blended from the circle to the square
import math, sys
N, M, r = 26, 6, 0.3
pts = []
for j in range(M + 1):
    s = j / M
    for i in range(N):
        a = 2 * math.pi * i / N
        m = max(abs(math.cos(a)), abs(math.sin(a)))
        pts.append(((1 - s) * r * math.cos(a) + s * math.cos(a) / m, (1 - s) * r * math.sin(a) + s * math.sin(a) / m))
vid = lambda i, j: j * N + (i % N) + 1
tris = []
for j in range(M):
    for i in range(N):
        tris += [(vid(i, j), vid(i + 1, j + 1), vid(i + 1, j)), (vid(i, j), vid(i, j + 1), vid(i + 1, j + 1))]
edges = [(vid(i + 1, 0), vid(i, 0), 2) for i in range(N)] + [(vid(i, M), vid(i + 1, M), 1) for i in range(N)]
with open(sys.argv[1], "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 2\nVertices\n%d\n" % len(pts))
    f.writelines("%.17g %.17g 0\n" % p for p in pts)
    f.write("Triangles\n%d\n" % len(tris)); f.writelines("%d %d %d 0\n" % t for t in tris)
    f.write("Edges\n%d\n" % len(edges)); f.writelines("%d %d %d\n" % e for e in edges)
    f.write("End\n")
PYEOF
"$ANISO" convert "$W/hole.mesh" "$W/hole.msh" >/dev/null || fail "convert to .msh"
# distance of the hole's edges (ref 2) to the circle, 11 points per edge
hole_distance() {
  $PY - "$1" <<'PYEOF'
import math, sys
t = open(sys.argv[1]).read().split()
i = t.index("Vertices"); n = int(t[i + 1]); P = [(float(t[i + 2 + 3 * k]), float(t[i + 3 + 3 * k])) for k in range(n)]
i = t.index("Edges"); n = int(t[i + 1]); E = [tuple(int(t[i + 2 + 3 * k + d]) for d in range(3)) for k in range(n)]
hole = [(a - 1, b - 1) for a, b, r in E if r == 2]
d = max(abs(math.hypot(P[a][0] + s / 10 * (P[b][0] - P[a][0]), P[a][1] + s / 10 * (P[b][1] - P[a][1])) - 0.3) for a, b in hole for s in range(11))
print("%d %.3e" % (len(hole), d))
PYEOF
}
read -r n0 d0 <<<"$(hole_distance "$W/hole.mesh")"
echo "input: $n0 hole edges, $d0 from the circle"
for hd in 1e-3 1e-4; do
  expect_rc 0 "-hmax 0.05 -hausd $hd" "$ANISO" adapt "$W/hole.msh" -hmax 0.05 -hausd $hd -out "$W/out.mesh" || continue
  read -r n d <<<"$(hole_distance "$W/out.mesh")"
  awk -v d="$d" -v h="$hd" 'BEGIN { exit !(d < h) }' && pass "hausd $hd: $n hole edges, all within $d of the circle" \
    || fail "hausd $hd: $n hole edges, $d from the circle"
  grep -q "edges within .* of the curved boundary (--hausd" "$W/out" && pass "the summary reports the deviation" || fail "no deviation line"
done
finish
