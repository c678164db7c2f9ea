#!/usr/bin/env bash
# The 3D command line: `aniso adapt` on a tetrahedral mesh with MMG's spellings
# (mmg3d_O3 in.mesh -sol in.sol -out out.mesh -hgrad -1), --json, the .sol written beside the
# mesh with the 3D tensor order, .vtu, exit codes (2 for bad input, nothing written), and
# `aniso stats` on the result agreeing with the adapt summary.
source "$(dirname "$0")/lib/common.sh"

case_start linear-3d 5 "$W/in" || { echo "start mesh and metric failed"; exit 1; }

# MMG spellings, unchanged
"$ANISO" adapt "$W/in.mesh" -sol "$W/in.sol" -out "$W/out.mesh" -hgrad -1 -hausd 0.01 -v -1 >"$W/log" 2>&1
rc=$?
[ $rc -le 1 ] && ok "mmg spellings (rc $rc)" || fail "mmg spellings: rc $rc $(tail -2 "$W/log")"
[ -s "$W/out.mesh" ] && ok "out.mesh written" || fail "out.mesh missing"
grep -q "^Tetrahedra" "$W/out.mesh" && ok "tetrahedra in out.mesh" || fail "no Tetrahedra block"
if [ -s "$W/out.sol" ]; then
  # 3D tensor solution: Dimension 3, type 3 (symmetric tensor), one per vertex
  $PY - "$W/out.mesh" "$W/out.sol" <<'EOF' && ok "out.sol: one 3D tensor per vertex" || fail "out.sol layout"
import sys
mesh = open(sys.argv[1]).read().split()
nv = int(mesh[mesh.index("Vertices") + 1])
sol = open(sys.argv[2]).read().split()
assert sol[sol.index("Dimension") + 1] == "3"
i = sol.index("SolAtVertices")
assert int(sol[i + 1]) == nv and sol[i + 2] == "1" and sol[i + 3] == "3", sol[i:i + 4]
vals = [float(x) for x in sol[i + 4:i + 4 + 6 * nv]]
assert len(vals) == 6 * nv and all(vals[6 * k] > 0 and vals[6 * k + 2] > 0 and vals[6 * k + 5] > 0 for k in range(nv))
EOF
else
  fail "out.sol missing"
fi

# --json and the checker agree on the element count; stats agrees with adapt's summary
"$ANISO" adapt "$W/in.mesh" --metric "$W/in.sol" -o "$W/j.mesh" --hgrad -1 --json --vtu "$W/j.vtu" >"$W/j.json" 2>"$W/err"
rc=$?
[ $rc -le 1 ] && ok "--json (rc $rc)" || fail "--json: rc $rc $(tail -2 "$W/err")"
[ -s "$W/j.vtu" ] && grep -q "UnstructuredGrid" "$W/j.vtu" && ok "vtu written" || fail "vtu"
$PY - "$W/j.json" "$W/j.mesh" <<'EOF' && ok "json summary matches the mesh" || fail "json summary"
import json, sys
r = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read().split()
nt = int(text[text.index("Tetrahedra") + 1])
assert r["after"]["elements"] == nt, (r["after"]["elements"], nt)
assert r["after"]["quality"]["inverted"] == 0
assert r["operations"]["split"] > 0
EOF
"$ANISO" stats "$W/j.mesh" --metric "$W/j.sol" --json >"$W/s.json" 2>"$W/err" && ok "stats 3D" || fail "stats 3D: $(tail -1 "$W/err")"
$PY - "$W/j.json" "$W/s.json" <<'EOF' && ok "stats agrees with adapt" || fail "stats disagrees with adapt"
import json, sys
a = json.load(open(sys.argv[1]))["after"]
s = json.load(open(sys.argv[2]))
assert a["elements"] == s["elements"] and a["edges"] == s["edges"], (a["elements"], s["elements"])
assert abs(a["length"]["in_band"] - s["length"]["in_band"]) < 1e-9
assert abs(a["quality"]["min"] - s["quality"]["min"]) < 1e-6
EOF

# bad input: exit code 2, nothing written
# the first vertex's m11 made negative: a well-formed file whose metric is not SPD
$PY - "$W/in.sol" "$W/bad.sol" <<'EOF'
import sys
lines = open(sys.argv[1]).read().split("\n")
i = lines.index("1 3") + 1
lines[i] = " ".join(["-1"] + lines[i].split()[1:])
open(sys.argv[2], "w").write("\n".join(lines))
EOF
"$ANISO" adapt "$W/in.mesh" --metric "$W/bad.sol" -o "$W/badout.mesh" -v -1 >/dev/null 2>"$W/err"
rc=$?
[ $rc -eq 2 ] && grep -q "positive definite" "$W/err" && ok "not positive definite: rc 2 ($(head -1 "$W/err"))" \
  || fail "bad metric: rc $rc $(head -1 "$W/err")"
[ ! -e "$W/badout.mesh" ] && ok "nothing written on bad input" || fail "badout.mesh written"
"$ANISO" adapt "$W/in.mesh" --metric "$W/in.sol" -o "$W/p.mesh" --svg "$W/p.svg" -v -1 >/dev/null 2>"$W/err"
rc=$?
[ $rc -eq 2 ] && ok "--svg refused for 3D: rc 2" || fail "--svg: rc $rc"
[ ! -e "$W/p.mesh" ] && ok "nothing written with --svg" || fail "p.mesh written"

finish
