#!/usr/bin/env bash
# Issue 5 acceptance (aniso solve), independent of FreeFEM:
#  1. the two-boundary-layer problem (examples/boundary_layers.json), metric method, 8 cycles from
#     20x20 at 4400 elements: the final count within 4400 ± 5% and e_tot = ∫ (u_h − u)² (measured by
#     `aniso compare` against the exact solution) no larger than 1.9e-7, the figure of FreeFEM's
#     adaptmesh loop in the issue (4363 elements; bench/solve_2d.sh measures BAMG in the same run);
#  2. smoke: examples/convection_diffusion.json with --cycles 2 --target 1000 exits 0 and every
#     adapted count is within 15% of 1000.
source "$(dirname "$0")/lib/common.sh"

BL=$SRC/examples/boundary_layers.json
if "$ANISO" solve "$BL" --method metric --target 4400 --cycles 8 -o "$W/bl" --json -v -1 >"$W/bl.json" 2>"$W/bl.err"; then
  exact=$($PY -c "import json, sys; print(json.load(open(sys.argv[1]))['exact'])" "$BL")
  "$ANISO" compare "$W/bl/solution.mesh" "$W/bl/u.sol" --exact "$exact" --json -v -1 >"$W/cmp.json" \
    || fail "aniso compare on the boundary-layer solution: exit $?"
  $PY - "$W/bl.json" "$W/cmp.json" <<'PYEOF' || fails=$((fails + 1))
import json, sys
r, c = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
n, e = c["elements"], c["e_tot"]
print("boundary layers, metric: %d elements, e_tot %.3e (report %.3e), sigma_max %.4g, %.2f s"
      % (n, e, r["e_tot"], c["sigma_max"], r["seconds"]))
ok = True
if abs(n / 4400 - 1) > 0.05:
    print("FAIL: %d elements, outside 4400 +- 5%%" % n); ok = False
if not e <= 1.9e-7:
    print("FAIL: e_tot %.3e above BAMG's 1.9e-7 (issue 5)" % e); ok = False
if abs(e / r["e_tot"] - 1) > 1e-6:
    print("FAIL: aniso compare's e_tot %.6e differs from the solve report's %.6e" % (e, r["e_tot"])); ok = False
sys.exit(0 if ok else 1)
PYEOF
else
  fail "aniso solve boundary layers: exit $?: $(head -c 300 "$W/bl.err")"
fi

CD=$SRC/examples/convection_diffusion.json
if "$ANISO" solve "$CD" --cycles 2 --target 1000 -o "$W/cd" --json -v -1 >"$W/cd.json" 2>"$W/cd.err"; then
  $PY - "$W/cd.json" <<'PYEOF' || fails=$((fails + 1))
import json, sys
r = json.load(open(sys.argv[1]))
counts = [c["elements"] for c in r["cycles"][1:]]  # cycle 1 is the 20x20 start grid
print("convection-diffusion smoke: counts after each adaptation %s, final %d" % (counts, r["elements"]))
bad = [n for n in counts + [r["elements"]] if abs(n / 1000 - 1) > 0.15]
if bad or not counts:
    print("FAIL: counts %s outside 1000 +- 15%%" % bad)
    sys.exit(1)
PYEOF
else
  fail "aniso solve convection-diffusion --cycles 2 --target 1000: exit $?: $(head -c 300 "$W/cd.err")"
fi
finish
