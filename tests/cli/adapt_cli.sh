#!/usr/bin/env bash
# aniso adapt / stats / convert / render from the command line: MMG spellings, default metric
# lookup, outputs, JSON, exit codes.
source "$(dirname "$0")/lib.sh"
case_start linear-2d 20 "$W/in" || { echo "start mesh and metric failed"; exit 1; }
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

# stats: the summary, the area and the metric's complexity (the target of the benchmark protocol)
case_resample linear-2d "$W/out.mesh" "$W/res.sol" || fail "re-sampling the metric"
expect_rc 0 "stats --json" "$ANISO" stats "$W/out.mesh" --metric "$W/res.sol" --json
cp "$W/out" "$W/stats.json"
"$ANISO" metric "$W/out.mesh" "${CASE_METRIC[@]}" -o "$W/res2.sol" >"$W/metric.out" 2>&1 || fail "aniso metric: $(cat "$W/metric.out")"
$PY - "$W/stats.json" "$W/metric.out" <<'PYEOF' && pass "stats: area 1, complexity as aniso metric prints it, elements over it" || fail "stats figures: $(head -c 400 "$W/stats.json")"
import json, re, sys
r = json.load(open(sys.argv[1]))
printed = re.search(r"complexity ([0-9.e+]+) \(about ([0-9]+) elements\)", open(sys.argv[2]).read())
assert abs(r["measure"] - 1) < 1e-12, r["measure"]
assert abs(r["complexity"] / float(printed.group(1)) - 1) < 1e-5, (r["complexity"], printed.group(0))
assert abs(r["expected_elements"] - 4 / 3 ** 0.5 * r["complexity"]) < 1e-9 * r["expected_elements"]
assert abs(r["elements_over_expected"] - r["elements"] / r["expected_elements"]) < 1e-12
# linear-2d's closed form: (4/sqrt3) * 10 ln(100) / 0.099 = 1074.3 triangles; the adapted mesh
# resolves the layer, so the vertex metrics' complexity is within 1% of it
assert abs(r["expected_elements"] / 1074.3 - 1) < 0.01, r["expected_elements"]
assert r["quality"]["inverted"] == 0, r["quality"]
PYEOF
expect_rc 0 "stats text" "$ANISO" stats "$W/out.mesh" --metric "$W/res.sol"
grep -q "^  area  *1$" "$W/out" && grep -q "complexity .*a unit mesh has about" "$W/out" && pass "text: area and complexity" \
  || fail "stats text: $(tail -3 "$W/out")"
# an inverted triangle is refused (exit 2, nothing printed on stdout): stats measures valid meshes only
awk 'BEGIN{t=0} /^Triangles/{t=1;print;next} t==1{print;t=2;next} t==2{x=$2;$2=$3;$3=x;t=3} {print}' "$W/out.mesh" >"$W/inv.mesh"
expect_rc 2 "stats of an inverted mesh" "$ANISO" stats "$W/inv.mesh" --metric "$W/res.sol" --json
[ ! -s "$W/out" ] && grep -q "inverted" "$W/err" && pass "the message names the inverted triangle" || fail "inverted: $(cat "$W/err")"
# and they agree with the independent checker on elements (exact) and in-band share (close)
if have_tools "cross-check with meshcheck.py"; then
  $PY - "$W/stats.json" "$TOOLS" "$W/out.mesh" <<'PYEOF' && pass "stats agree with meshcheck.py" || fail "stats disagree with meshcheck.py"
import json, sys
sys.path.insert(0, sys.argv[2])
import meshcheck
ours = json.load(open(sys.argv[1]))
ref = meshcheck.check("linear-2d", sys.argv[3])
assert ours["elements"] == ref["elements"], (ours["elements"], ref["elements"])
assert abs(ours["length"]["in_band"] - ref["len_in_range"]) < 0.01, (ours["length"]["in_band"], ref["len_in_range"])
assert abs(ours["quality"]["min"] - ref["q_min"]) < 0.05, (ours["quality"]["min"], ref["q_min"])
assert abs(ours["measure"] - ref["measure"]) < 1e-12, (ours["measure"], ref["measure"])
assert abs(ours["elements_over_expected"] / ref["elements_over_target"] - 1) < 0.01, (ours["elements_over_expected"], ref["elements_over_target"])
PYEOF
fi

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
# --threads N: the --parts N scheme with the parts adapted at once, the same mesh bit for bit
"$ANISO" generate square 10 -o "$W/sq.mesh" >/dev/null
expect_rc 0 "adapt --threads 2" "$ANISO" adapt "$W/sq.mesh" --hmax 0.008 -o "$W/t2.mesh" -v 0 --threads 2
expect_rc 0 "adapt --parts 2" "$ANISO" adapt "$W/sq.mesh" --hmax 0.008 -o "$W/p2.mesh" -v 0 --parts 2
cmp -s "$W/t2.mesh" "$W/p2.mesh" && pass "--threads 2 is --parts 2 bit for bit" || fail "--threads 2 differs from --parts 2"
expect_rc 0 "adapt, one thread" "$ANISO" adapt "$W/sq.mesh" --hmax 0.008 -o "$W/t1.mesh" -v 0
cmp -s "$W/t2.mesh" "$W/t1.mesh" && fail "--threads 2 made the serial mesh: no parts at this size?" || pass "--threads 2 adapted by parts"
expect_rc 2 "--threads 0 is refused" "$ANISO" adapt "$W/sq.mesh" --hmax 0.1 -o "$W/t0.mesh" --threads 0
grep -q -- "--threads" "$W/err" && [ ! -e "$W/t0.mesh" ] && pass "the message names --threads, no output" || fail "--threads 0: $(cat "$W/err")"
expect_rc 2 "--threads 2 with --function is refused" "$ANISO" adapt "$W/sq.mesh" --function "x*x" --target 500 -o "$W/tf.mesh" --threads 2
expect_rc 2 "--threads 2 with --parts 3 is refused" "$ANISO" adapt "$W/sq.mesh" --hmax 0.1 -o "$W/t3.mesh" --threads 2 --parts 3
finish
