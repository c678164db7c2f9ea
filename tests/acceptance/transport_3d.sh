#!/usr/bin/env bash
# Issue 16 acceptance, level-set transport on tetrahedra ("3D on the same code"): Enright's
# deformation test at T = 1.5 (examples/enright.json; no issue figure): the adapted run keeps the
# volume (the mass correction), every mesh valid (checked in the unit tests), and beats a fixed
# uniform grid with at least as many vertices by 3x in L1 (measured 4.7x, bench/RESULTS.md) —
# and on moving nodes stays within 2x of the remeshed run's L1 (measured 0.43x).
source "$(dirname "$0")/lib/common.sh"

source "$(dirname "$0")/lib/transport.sh"

if run enright "$SRC/examples/enright.json"; then
  check_json enright "$(cat "$W/enright.json")" 'r["area_rel_error"] < 1e-9' 'r["vertices_mean"] <= 30000' 'r["shape_error_l1"] > 0'
  n=$($PY -c "import json,math,sys; print(math.ceil(json.load(open(sys.argv[1]))['vertices_mean'] ** (1 / 3)) - 1)" "$W/enright.json")
  fixed_problem "$SRC/examples/enright.json" "$W/fixed_problem.json" cube "$n"
  if run fixed "$W/fixed_problem.json"; then
    $PY - "$W/enright.json" "$W/fixed.json" <<'PY' && ok "adapted beats the fixed grid by 3x in L1" || fail "adapted against fixed"
import json, sys
a, f = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print("adapted L1 %.3g at %.0f vertices, fixed %.3g at %.0f (%.1fx)" % (a["shape_error_l1"], a["vertices_mean"],
      f["shape_error_l1"], f["vertices_mean"], f["shape_error_l1"] / a["shape_error_l1"]))
sys.exit(0 if f["vertices_mean"] >= a["vertices_mean"] and f["shape_error_l1"] >= 3 * a["shape_error_l1"] else 1)
PY
  fi
  if run moving "$SRC/examples/enright.json" --moving-nodes --remesh-every 5; then
    $PY - "$W/enright.json" "$W/moving.json" <<'PY' && ok "moving nodes within 2x of the remeshed L1" || fail "moving nodes against remeshing"
import json, sys
a, m = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print("moving nodes: %d moves, %d fallbacks, L1 %.3g (remeshed %.3g)" % (m["moves"], m["fallbacks"], m["shape_error_l1"], a["shape_error_l1"]))
sys.exit(0 if m["moves"] > 0 and m["shape_error_l1"] <= 2 * a["shape_error_l1"] else 1)
PY
  fi
fi
finish
