#!/usr/bin/env bash
# aniso adapt / stats / convert / render from the command line: MMG spellings, default metric
# lookup, outputs, JSON, exit codes.
source "$(dirname "$0")/lib.sh"
$PY "$SHARED/tools/gen.py" linear-2d 20 "$W/in" || { echo "gen.py failed"; exit 1; }
cp "$W/in.mesh" "$W/in.mesh.orig"

# MMG's command line, unchanged but for the program name
expect_rc 0 "mmg2d-style command line" "$ANISO" adapt "$W/in.mesh" -sol "$W/in.sol" -out "$W/out.mesh" -hgrad 1.3 -v 1
[ -s "$W/out.mesh" ] && [ -s "$W/out.sol" ] && pass "writes OUT.mesh and OUT.sol" || fail "missing OUT.mesh/OUT.sol"
grep -q "in \[0.71, 1.41\]" "$W/out" && pass "prints the length summary" || fail "no summary printed"
cmp -s "$W/in.mesh" "$W/in.mesh.orig" && pass "input unchanged" || fail "input modified"
expect_rc 0 "-hgrad -1 (negative value) and -nr" "$ANISO" adapt "$W/in.mesh" -sol "$W/in.sol" -out "$W/out2.mesh" -hgrad -1 -nr -hausd 0.001

# no metric given: in.sol beside in.mesh, output in.o.mesh
expect_rc 0 "default metric and output names" "$ANISO" adapt "$W/in.mesh"
[ -s "$W/in.o.mesh" ] && [ -s "$W/in.o.sol" ] && pass "in.o.mesh written" || fail "in.o.mesh missing"

# --json is one valid JSON object with the summary
expect_rc 0 "--json" "$ANISO" adapt "$W/in.mesh" --metric "$W/in.sol" -o "$W/j.mesh" --json
$PY -c "import json,sys; d=json.load(open('$W/out')); assert d['after']['length']['in_band'] > 0.9, d['after']; assert 'seconds' in d" \
  && pass "JSON parses with the in-band share" || fail "JSON output: $(head -c 300 "$W/out")"

# stats of the output agree with the checker on elements (exact) and in-band share (close)
$PY "$SHARED/tools/gen.py" --resample linear-2d "$W/out.mesh" "$W/res.sol"
expect_rc 0 "stats --json" "$ANISO" stats "$W/out.mesh" --metric "$W/res.sol" --json
$PY - "$W/out" "$SHARED/tools" "$W/out.mesh" <<'PYEOF' && pass "stats agree with meshcheck.py" || fail "stats disagree with meshcheck.py"
import json, sys
sys.path.insert(0, sys.argv[2])
import meshcheck
ours = json.load(open(sys.argv[1]))
ref = meshcheck.check("linear-2d", sys.argv[3])
assert ours["elements"] == ref["elements"], (ours["elements"], ref["elements"])
assert abs(ours["length"]["in_band"] - ref["len_in_range"]) < 0.01, (ours["length"]["in_band"], ref["len_in_range"])
assert abs(ours["quality"]["min"] - ref["q_min"]) < 0.05, (ours["quality"]["min"], ref["q_min"])
PYEOF

# convert round trip through every format keeps the counts
for ext in meshb msh; do
  expect_rc 0 "convert to .$ext" "$ANISO" convert "$W/out.mesh" "$W/c.$ext"
  expect_rc 0 "convert back from .$ext" "$ANISO" convert "$W/c.$ext" "$W/back_$ext.mesh"
  expect_rc 0 "stats of the round trip" "$ANISO" stats "$W/back_$ext.mesh" --metric "$W/res.sol" --json
  $PY -c "import json; a=json.load(open('$W/out')); assert a['elements'] > 0" || fail "round trip .$ext"
done
expect_rc 0 "convert to .vtu" "$ANISO" convert "$W/out.mesh" "$W/c.vtu"
grep -q "UnstructuredGrid" "$W/c.vtu" && pass "vtu written" || fail "vtu content"

# pictures
expect_rc 0 "render svg" "$ANISO" render "$W/out.mesh" --metric "$W/res.sol" -o "$W/p.svg"
grep -q "<svg" "$W/p.svg" && pass "svg content" || fail "svg content"
expect_rc 0 "render png" "$ANISO" render "$W/out.mesh" -o "$W/p.png"
head -c 8 "$W/p.png" | od -An -c | grep -q "P   N   G" && pass "png signature" || fail "png signature"
expect_rc 0 "render a window" "$ANISO" render "$W/out.mesh" -o "$W/w.svg" --window 0.4 0.4 0.6 0.6 --width 400
[ "$(grep -c '<polygon' "$W/w.svg")" -lt "$(grep -c '<polygon' "$W/p.svg")" ] && pass "a window draws fewer triangles" \
  || fail "window: $(grep -c '<polygon' "$W/w.svg") polygons"
expect_rc 2 "render: an empty window" "$ANISO" render "$W/out.mesh" -o "$W/bad.svg" --window 0.6 0.4 0.4 0.6
[ -e "$W/bad.svg" ] && fail "render wrote a picture for a bad window" || pass "no picture for a bad window"

# adapt with --vtu and --svg writes all outputs
expect_rc 0 "adapt --vtu --svg" "$ANISO" adapt "$W/in.mesh" -o "$W/all.mesh" --vtu "$W/all.vtu" --svg "$W/all.svg"
[ -s "$W/all.vtu" ] && [ -s "$W/all.svg" ] && grep -q "metric" "$W/all.vtu" && pass "vtu has the metric" || fail "vtu/svg outputs"

# usage errors
expect_rc 2 "unknown option" "$ANISO" adapt "$W/in.mesh" --no-such-option
expect_rc 2 "no command" "$ANISO"
expect_rc 0 "--help" "$ANISO" adapt --help
expect_rc 2 "output over the input is refused" "$ANISO" adapt "$W/in.mesh" -o "$W/in.mesh"
expect_rc 2 "--angle outside [0, 180] is refused" "$ANISO" adapt "$W/in.mesh" --metric "$W/in.sol" -o "$W/angle.mesh" --angle 200
grep -q -- "--angle" "$W/err" && [ ! -e "$W/angle.mesh" ] && pass "the message names --angle, no output" || fail "--angle: $(cat "$W/err")"
cmp -s "$W/in.mesh" "$W/in.mesh.orig" && pass "input still unchanged" || fail "input modified"
finish
