#!/usr/bin/env bash
# Issue 14 acceptance, functions on tetrahedra (start: `aniso generate cube 10`, defaults):
#  1. the HDE talk's f = tanh(10(sin 2πx cos 2πy + sin 2πy cos 2πz + sin 2πz cos 2πx)) by
#     `aniso adapt --function --target 44000`: count within 15%, L2 of the P1 interpolant (`aniso
#     error`, sampled in every tet) scaled to 44 000 as N^(-2/3) at most 2.4e-2 (half of MMG3D's
#     with the exact max-norm metric, scaled the same way, in the issue);
#  2. the same f by `aniso hde --target 44000`: valid, count within 15%, L2 4x below the uniform
#     20³ Kuhn cube's (48 000 tets; its count is within 10% of the HDE mesh's, and more);
#  3. a field no issue lists, a spherical layer tanh(20(r − 0.3)) at 20 000: L2 3x below the
#     uniform 15³ cube's (20 250 tets).
source "$(dirname "$0")/lib/common.sh"

TALK='tanh(10*(sin(2*pi*x)*cos(2*pi*y)+sin(2*pi*y)*cos(2*pi*z)+sin(2*pi*z)*cos(2*pi*x)))'
SPH='tanh(20*(sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.3))'
"$ANISO" generate cube 10 -o "$W/c10.mesh" >/dev/null || fail "generate cube 10"
"$ANISO" generate cube 20 -o "$W/c20.mesh" >/dev/null || fail "generate cube 20"
"$ANISO" generate cube 15 -o "$W/c15.mesh" >/dev/null || fail "generate cube 15"
err() { "$ANISO" error "$1" --function "$2" --json -v -1 >"$3" || fail "aniso error $1: exit $?"; }
"$ANISO" adapt "$W/c10.mesh" --function "$TALK" --target 44000 -o "$W/a.mesh" -v -1 || fail "adapt --function talk: exit $?"
err "$W/a.mesh" "$TALK" "$W/a.json"
"$ANISO" hde "$W/c10.mesh" --function "$TALK" --target 44000 -o "$W/h.mesh" -v -1
rc=$?; [ $rc -le 1 ] || fail "hde talk: exit $rc"  # 1: written, the passes did not settle
"$ANISO" stats "$W/h.mesh" --json -v -1 >"$W/hs.json" || fail "aniso stats of the HDE mesh: exit $?"
check_json "HDE mesh valid" "$(cat "$W/hs.json")" 'r["quality"]["inverted"] == 0' 'abs(r["measure"] - 1) < 1e-9'
err "$W/h.mesh" "$TALK" "$W/h.json"
err "$W/c20.mesh" "$TALK" "$W/u20.json"
"$ANISO" adapt "$W/c10.mesh" --function "$SPH" --target 20000 -o "$W/s.mesh" -v -1 || fail "adapt --function sphere: exit $?"
err "$W/s.mesh" "$SPH" "$W/s.json"
err "$W/c15.mesh" "$SPH" "$W/u15.json"
$PY - "$W" <<'PYEOF' || fails=$((fails + 1))
import json, sys
w = sys.argv[1]
a, h, u20, s, u15 = (json.load(open("%s/%s.json" % (w, k))) for k in ("a", "h", "u20", "s", "u15"))
scaled = a["l2"] * (a["elements"] / 44000.0) ** (2.0 / 3.0)
print("talk, adapt --function: %d tets, L2 %.4f (%.4f at 44k), max %.3f" % (a["elements"], a["l2"], scaled, a["max"]))
print("talk, hde: %d tets, L2 %.4f; uniform 20^3: %d tets, L2 %.4f (%.1fx)" % (h["elements"], h["l2"], u20["elements"], u20["l2"], u20["l2"] / h["l2"]))
print("sphere layer, adapt --function: %d tets, L2 %.4f; uniform 15^3 %.4f (%.1fx)" % (s["elements"], s["l2"], u15["l2"], u15["l2"] / s["l2"]))
ok = True
for name, r, n in (("adapt --function", a, 44000), ("hde", h, 44000), ("sphere", s, 20000)):
    if abs(r["elements"] / n - 1) > 0.15:
        print("FAIL: %s: %d tets, outside %d +- 15%%" % (name, r["elements"], n)); ok = False
if not scaled <= 0.024:
    print("FAIL: talk L2 %.4f at 44k above 0.024" % scaled); ok = False
if not (h["l2"] * 4 <= u20["l2"] and h["elements"] <= u20["elements"] * 1.1):
    print("FAIL: HDE L2 %.4f not 4x below the uniform mesh's %.4f" % (h["l2"], u20["l2"])); ok = False
if not s["l2"] * 3 <= u15["l2"]:
    print("FAIL: sphere L2 %.4f not 3x below the uniform mesh's %.4f" % (s["l2"], u15["l2"])); ok = False
sys.exit(0 if ok else 1)
PYEOF
finish
