#!/usr/bin/env bash
# aniso adapt --function: the a priori loop from the command line — one stats line per cycle, the
# target count, outputs, JSON; the metric path is unchanged when --function is absent.
source "$(dirname "$0")/lib.sh"
CIRCLE='tanh(50*(sqrt((x-0.5)^2+(y-0.5)^2)-0.25))'
"$ANISO" generate square 20 -o "$W/s.mesh" >/dev/null || { echo "aniso generate failed"; exit 1; }
# the metric of case circle-2d of ../shared/tools/cases.py: (2/9)/ε |H| for ε = 1e-3, sizes clipped
# to [1e-4, 0.25], here with the Hessian recovered at the vertices (the exact one is singular at
# the centre vertex)
"$ANISO" metric "$W/s.mesh" --function "$CIRCLE" --err 1e-3 --hmin 1e-4 --hmax 0.25 --hgrad -1 -o "$W/analytic.sol" -v -1 \
  || { echo "aniso metric failed"; exit 1; }

expect_rc 0 "adapt --function --target 3000 --cycles 4" "$ANISO" adapt "$W/s.mesh" --function "$CIRCLE" --target 3000 --cycles 4 -o "$W/a.mesh"
[ "$(grep -c '^cycle [1-4]:' "$W/err")" -eq 4 ] && pass "four stats lines (progress, on stderr)" || fail "stats lines: $(cat "$W/err")"
grep '^cycle 4:' "$W/err" | grep -q "in band" && grep '^cycle 4:' "$W/err" | grep -q "error max" && pass "a line has elements, band, quality, error, time" \
  || fail "cycle line content: $(grep '^cycle 4' "$W/err")"
[ -s "$W/a.mesh" ] && [ -s "$W/a.sol" ] && pass "mesh and metric written" || fail "outputs missing"
# aniso stats refuses an inverted, degenerate or non-manifold mesh (check_mesh, exact predicates)
expect_rc 0 "stats of the result" "$ANISO" stats "$W/a.mesh" --metric "$W/a.sol" --json
$PY - "$W/out" <<'PYEOF' && pass "valid, area 1, 3000 ± 15% triangles (aniso stats)" || fail "stats: $(head -c 400 "$W/out")"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["quality"]["inverted"] == 0, r["quality"]
assert abs(r["measure"] - 1) < 1e-12, r["measure"]
assert 0.85 <= r["elements"] / 3000 <= 1.15, r["elements"]
PYEOF
if have_tools "cross-check with meshcheck.py"; then
  $PY "$TOOLS/meshcheck.py" circle-2d "$W/a.mesh" --json >"$W/check.json"
  $PY - "$W/check.json" <<'PYEOF' && pass "valid, 3000 ± 15% triangles (meshcheck)" || fail "meshcheck: $(cat "$W/check.json")"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["inverted"] == 0 and r["degenerate"] == 0 and r["nonmanifold_facets"] == 0, r
assert abs(r["measure"] - 1) < 1e-12, r["measure"]
assert 0.85 <= r["elements"] / 3000 <= 1.15, r["elements"]
PYEOF
fi

expect_rc 0 "--json" "$ANISO" adapt "$W/s.mesh" --function "$CIRCLE" --target 2000 --cycles 2 --hessian exact --norm 1 -o "$W/j.mesh" --json
$PY - "$W/out" <<'PYEOF' && pass "JSON: cycles, after, targets_met" || fail "JSON: $(head -c 400 "$W/out")"
import json, sys
r = json.load(open(sys.argv[1]))
assert len(r["cycles"]) == 2 and r["cycles"][1]["cycle"] == 2, r["cycles"]
assert r["targets_met"] and 0.85 <= r["after"]["elements"] / 2000 <= 1.15, r["after"]["elements"]
assert r["cycles"][1]["error_l2"] > 0 and r["cycles"][1]["seconds"] > 0
PYEOF
expect_rc 0 "--error-norm linf" "$ANISO" adapt "$W/s.mesh" --function "$CIRCLE" --target 1500 --cycles 2 --error-norm linf -o "$W/l.mesh" -v -1
expect_rc 0 "--error-norm h1 with bounds and MMG spellings" "$ANISO" adapt "$W/s.mesh" --function "$CIRCLE" --target 1500 --cycles 2 --error-norm h1 -hmin 1e-3 -hmax 0.2 -hgrad 1.5 -o "$W/h.mesh" -v -1

# without --function the metric path is as before: the analytic metric file drives the engine
# the gradation of the function path: 1.5 unless --hgrad says otherwise, and --hgrad-space reaches it
g() { "$ANISO" adapt "$W/s.mesh" --function "$CIRCLE" --target 1500 --cycles 2 -o "$W/$1.mesh" -v -1 "${@:2}"; }
g g_default; g g15 --hgrad 1.5; g g13 --hgrad 1.3; g g_mixed --hgrad-space mixed
cmp -s "$W/g_default.mesh" "$W/g15.mesh" && pass "--function grades at 1.5 by default" || fail "default gradation is not 1.5"
cmp -s "$W/g_default.mesh" "$W/g13.mesh" && fail "--hgrad 1.3 changed nothing" || pass "--hgrad overrides the function default"
cmp -s "$W/g_default.mesh" "$W/g_mixed.mesh" && fail "--hgrad-space ignored by --function" || pass "--hgrad-space reaches the function path"
expect_rc 0 "metric path unchanged" "$ANISO" adapt "$W/s.mesh" --metric "$W/analytic.sol" -o "$W/m.mesh" -v -1
[ -s "$W/m.mesh" ] && pass "metric path output" || fail "metric path output missing"
finish
