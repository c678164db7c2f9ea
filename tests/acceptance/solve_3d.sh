#!/usr/bin/env bash
# Issue 14 acceptance (aniso solve on tetrahedra), examples/boundary_layers_3d.json: three
# boundary layers of width 1e-2 (u = p(x) p(y) p(z)), the metric loop from the 10^3 Kuhn cube.
#  1. at 50 000 tetrahedra: the count within 15%, e_tot = ∫ (u_h − u)² (cross-checked by
#     `aniso compare --exact`) at least 100x below the uniform 20^3 Kuhn cube (48 000 tets) solved
#     in the same run;
#  2. the rate: from 12 500 to 50 000 tetrahedra e_tot falls at least as fast as the optimal
#     N^(-4/3) (L2 squared of P1 in 3D);
#  3. the HDE loop (R^7 lift of the recovered u) at 12 500, 2 cycles (6 took 2 minutes): every
#     cycle solved, e_tot 10x below the uniform 48 000-tet mesh's with at most half its count (the
#     uniform error falls slower than N^(-4/3) here: the layers are unresolved, so no scaling to
#     equal N is assumed).
# (The run time, under a minute at 50k tets here, is recorded by bench/solve_3d.sh.)
source "$(dirname "$0")/lib/common.sh"

BL=$SRC/examples/boundary_layers_3d.json
$PY - "$BL" "$W/uniform.json" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1])); d["mesh"] = {"cube": 20}
json.dump(d, open(sys.argv[2], "w"))
PYEOF
"$ANISO" solve "$W/uniform.json" --cycles 0 -o "$W/u" --json -v -1 >"$W/u.json" 2>"$W/u.err" \
  || fail "uniform 20^3: exit $?: $(head -c 300 "$W/u.err")"
for n in 12500 50000; do
  "$ANISO" solve "$BL" --target $n -o "$W/m$n" --json -v -1 >"$W/m$n.json" 2>"$W/m$n.err" \
    || fail "aniso solve at $n: exit $?: $(head -c 300 "$W/m$n.err")"
done
exact=$($PY -c "import json, sys; print(json.load(open(sys.argv[1]))['exact'])" "$BL")
"$ANISO" compare "$W/m50000/solution.mesh" "$W/m50000/u.sol" --exact "$exact" --json -v -1 >"$W/cmp.json" \
  || fail "aniso compare on the 50k solution: exit $?"
"$ANISO" solve "$BL" --method hde --target 12500 --cycles 2 -o "$W/h" --json -v -1 >"$W/h.json" 2>"$W/h.err"
rc=$?; [ $rc -le 1 ] || fail "HDE loop: exit $rc: $(head -c 300 "$W/h.err")"
$PY - "$W" <<'PYEOF' || fails=$((fails + 1))
import json, math, sys
w = sys.argv[1]
u = json.load(open(w + "/u.json"))
m1, m2 = json.load(open(w + "/m12500.json")), json.load(open(w + "/m50000.json"))
c, h = json.load(open(w + "/cmp.json")), json.load(open(w + "/h.json"))
rate = -math.log(m2["e_tot"] / m1["e_tot"]) / math.log(m2["elements"] / m1["elements"])
print("uniform 20^3: %d tets, e_tot %.3e" % (u["elements"], u["e_tot"]))
print("metric loop: %d tets e_tot %.3e; %d tets e_tot %.3e (compare %.3e), %.1fx below uniform, %.1f s; rate N^-%.2f"
      % (m1["elements"], m1["e_tot"], m2["elements"], m2["e_tot"], c["e_tot"], u["e_tot"] / m2["e_tot"],
         m2["seconds"], rate))
print("HDE loop: %d tets e_tot %.3e, %.1f s" % (h["elements"], h["e_tot"], h["seconds"]))
ok = True
if abs(m2["elements"] / 50000 - 1) > 0.15:
    print("FAIL: %d tets, outside 50000 +- 15%%" % m2["elements"]); ok = False
if not u["e_tot"] >= 100 * m2["e_tot"]:
    print("FAIL: e_tot only %.1fx below the uniform mesh (100x asked)" % (u["e_tot"] / m2["e_tot"])); ok = False
if abs(c["e_tot"] / m2["e_tot"] - 1) > 1e-6:
    print("FAIL: aniso compare's e_tot %.6e differs from the report's %.6e" % (c["e_tot"], m2["e_tot"])); ok = False
if not rate >= 4.0 / 3.0:
    print("FAIL: e_tot falls as N^-%.2f, slower than the optimal N^-4/3" % rate); ok = False
if "unmet" in h and "cycle" in h["unmet"]:
    print("FAIL: the HDE loop stopped: %s" % h["unmet"]); ok = False
if not (h["e_tot"] * 10 <= u["e_tot"] and 2 * h["elements"] <= u["elements"]):
    print("FAIL: HDE %d tets e_tot %.3e: not 10x below the uniform mesh with half its count" % (h["elements"], h["e_tot"])); ok = False
sys.exit(0 if ok else 1)
PYEOF
finish
