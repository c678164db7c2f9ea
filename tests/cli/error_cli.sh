#!/usr/bin/env bash
# aniso error: the P1 interpolation error against closed forms and, when ../shared is beside the
# clone, against the independent checker (../shared/tools/meshcheck.py samples 16 points per
# element: our max must be at least its max, our L2 close to its estimate).
source "$(dirname "$0")/lib.sh"
F2='tanh(60*x)-tanh(60*(x-y)-30)'
CIRCLE='tanh(50*(sqrt((x-0.5)^2+(y-0.5)^2)-0.25))'

# x² on the 10x10 grid: e = x(x − h) per column: max h²/4, L2 h²/√30, H1 semi h/√3 (h = 0.1)
"$ANISO" generate square 10 -o "$W/g10.mesh" >/dev/null || { echo "aniso generate failed"; exit 1; }
expect_rc 0 "error --json on x^2" "$ANISO" error "$W/g10.mesh" --function 'x^2' --json
$PY - "$W/out" <<'PYEOF' && pass "closed forms of x^2 on the 10x10 grid" || fail "x^2 errors: $(cat "$W/out")"
import json, math, sys
r = json.load(open(sys.argv[1])); h = 0.1
assert abs(r["max"] - h * h / 4) < 1e-15, r["max"]
assert abs(r["l2"] - h * h / math.sqrt(30)) < 1e-13, r["l2"]
assert abs(r["h1_semi"] - h / math.sqrt(3)) < 1e-12, r["h1_semi"]
assert r["elements"] == 200 and r["vertices"] == 121 and abs(r["sigma_max"] - 2) < 1e-12
PYEOF
expect_rc 0 "text output" "$ANISO" error "$W/g10.mesh" --function 'x^2'
grep -q "H1 semi" "$W/out" && grep -q "L2" "$W/out" && pass "text lists max, L2, H1 semi" || fail "text output: $(cat "$W/out")"

# against meshcheck.py on adapted meshes of two functions it knows (tanh-2d and circle-2d)
compare() {  # compare CASE FUNCTION MESH
  "$ANISO" error "$3" --function "$2" --json -v -1 >"$W/ours.json" || { fail "$1: aniso error failed"; return; }
  have_tools "cross-check of $1 with meshcheck.py" || return 0
  $PY "$TOOLS/meshcheck.py" "$1" "$3" --json >"$W/ref.json" || { fail "$1: meshcheck failed"; return; }
  $PY - "$W/ours.json" "$W/ref.json" <<'PYEOF' && pass "$1: $(cat "$W/cmp")" || fail "$1: $(cat "$W/cmp")"
import json, sys
ours, ref = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
msg = "max %.4g (meshcheck %.4g), L2 %.4g (meshcheck %.4g)" % (ours["max"], ref["interp_err_max"], ours["l2"], ref["interp_err_l2"])
open(sys.argv[1].rsplit("/", 1)[0] + "/cmp", "w").write(msg)
assert ours["elements"] == ref["elements"]
# ours samples at least meshcheck's points: its max is at least theirs, up to the round-off of
# f − Πf where |f| ~ 1 (a few ulps of 1: 1e-14 absolute; a max of 7.5e-6 found by both at the
# same boundary point differed by 5.6e-17, 7e-12 of it)
assert ours["max"] >= ref["interp_err_max"] - 1e-14, msg
assert abs(ours["l2"] / ref["interp_err_l2"] - 1) < 0.15, msg
PYEOF
}
"$ANISO" generate square 40 -o "$W/s40.mesh" >/dev/null || fail "aniso generate"
compare tanh-2d "$F2" "$W/s40.mesh"
"$ANISO" adapt "$W/s40.mesh" --function "$F2" --target 3000 -o "$W/f2.mesh" -v -1 || fail "adapt f2"
compare tanh-2d "$F2" "$W/f2.mesh"
"$ANISO" adapt "$W/s40.mesh" --function "$CIRCLE" --target 3000 -o "$W/c.mesh" -v -1 || fail "adapt circle"
compare circle-2d "$CIRCLE" "$W/c.mesh"

# options
expect_rc 0 "--order 2 --refine 0 --subdivisions 1" "$ANISO" error "$W/g10.mesh" --function 'x^2' --order 2 --refine 0 --subdivisions 1 --json
expect_rc 2 "--order 0" "$ANISO" error "$W/g10.mesh" --function 'x^2' --order 0
expect_rc 2 "no --function" "$ANISO" error "$W/g10.mesh"
expect_rc 2 "z on a planar mesh" "$ANISO" error "$W/g10.mesh" --function 'x + z'
finish
