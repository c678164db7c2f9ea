#!/usr/bin/env bash
# aniso hde: the expression and the field sources, the area rule and the fixed strength, bad
# options. The accuracy figures are in tests/acceptance/hde_2d.sh.
source "$(dirname "$0")/lib.sh"
F2='tanh(60*x)-tanh(60*(x-y)-30)'
expect_rc 0 "generate a 20x20 grid" "$ANISO" generate square 20 -o "$W/g.mesh"

expect_rc 0 "hde --function --target 1500 --json" "$ANISO" hde "$W/g.mesh" --function "$F2" --target 1500 -o "$W/h.mesh" --json
$PY - "$W/out" <<'PYEOF' && pass "count, band and the per-cycle s_f of the area rule" || fail "hde --json: $(head -c 600 "$W/out")"
import json, sys
r = json.load(open(sys.argv[1]))
n = r["after"]["elements"]
assert abs(n / 1500 - 1) < 0.15, n
assert r["after"]["length"]["in_band"] >= 0.95, r["after"]["length"]
assert all(c["s_f"] > 0 for c in r["cycles"]) and r["targets_met"]
PYEOF

# the field source: f2 sampled at the vertices of a 60x60 grid, derivatives recovered
expect_rc 0 "generate a 60x60 grid" "$ANISO" generate square 60 -o "$W/g60.mesh"
$PY - "$W/g60.mesh" "$W/f2.sol" <<'PYEOF' || fail "writing the field"
import math, sys
tok = open(sys.argv[1]).read().split()
i = tok.index("Vertices"); n = int(tok[i + 1])
with open(sys.argv[2], "w") as o:
    o.write("MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n%d\n1 1\n" % n)
    for k in range(n):
        x, y = float(tok[i + 2 + 3 * k]), float(tok[i + 3 + 3 * k])
        o.write("%.17g\n" % (math.tanh(60 * x) - math.tanh(60 * (x - y) - 30)))
    o.write("End\n")
PYEOF
cp "$W/f2.sol" "$W/f2.copy"
expect_rc 0 "hde --field --target 1500" "$ANISO" hde "$W/g60.mesh" --field "$W/f2.sol" --target 1500 -o "$W/hf.mesh" --json
cmp -s "$W/f2.sol" "$W/f2.copy" && pass "the field file is untouched" || fail "the field file changed"
$PY -c "import json,sys; r=json.load(open('$W/out')); n=r['after']['elements']; assert abs(n/1500-1) < 0.15 and r['sigma']['max'] > 10, r" \
  && pass "field source: count within 15% and stretched elements" || fail "field source: $(head -c 600 "$W/out")"

expect_rc 0 "hde --strength fixes s0" "$ANISO" hde "$W/g.mesh" --function "$F2" --strength 0.05 --target 1500 -o "$W/h2.mesh" --json
$PY -c "import json; c=json.load(open('$W/out'))['cycles']; assert len({round(x['s_f'], 12) for x in c}) == 1 and abs(c[0]['s_f'] - 0.05 / 2) < 1e-6, c" \
  && pass "--strength 0.05 gives s_f = 0.05 D / R on every cycle" || fail "--strength: $(head -c 600 "$W/out")"

expect_rc 2 "--strength with --area-ratio is refused" "$ANISO" hde "$W/g.mesh" --function "$F2" --strength 0.1 --area-ratio 4 --target 100 -o "$W/bad.mesh"
expect_rc 2 "--area-ratio 0.5 is refused" "$ANISO" hde "$W/g.mesh" --function "$F2" --area-ratio 0.5 --target 100 -o "$W/bad.mesh"
grep -q "area-ratio" "$W/err" && [ ! -e "$W/bad.mesh" ] && pass "the message names --area-ratio, no output" || fail "area-ratio message: $(cat "$W/err")"
finish
