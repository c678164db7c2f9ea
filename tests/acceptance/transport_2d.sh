#!/usr/bin/env bash
# Issue 16 acceptance, level-set transport (the figures of the issue, FreeFEM's in brackets):
#  - Zalesak's slotted disc, one revolution (examples/zalesak.json): <= 10k vertices on average,
#    area error <= 1% and L1 shape error <= 25 [FreeFEM+BAMG at 11.5k vertices: 5.1%, 98];
#  - the single vortex at T = 8 (examples/vortex.json): <= 20k vertices, area <= 2%, L1 <= 1e-2
#    [every FreeFEM run affordable here loses the disc]; at T = 2 (vortex_t2.json) area <= 0.5%,
#    L1 <= 2e-3 [2.8%, 4.4e-3 at 17.6k];
#  - each run under 2 minutes (measured in bench/, not asserted here).
# The area is restored by the mass correction after every step (stated in the report as
# "mass_correction": true); the same runs without it are in bench/RESULTS.md. On two transports no
# issue lists (LeVeque's deformation flow, a square rotated about an off-centre point) the adapted
# run must beat a fixed uniform mesh with at least as many vertices by 4x in L1.
source "$(dirname "$0")/lib/common.sh"

source "$(dirname "$0")/lib/transport.sh"

if run zalesak "$SRC/examples/zalesak.json"; then
  check_json zalesak "$(cat "$W/zalesak.json")" 'r["vertices_mean"] <= 10000' 'r["area_rel_error"] <= 0.01' 'r["shape_error_l1"] <= 25'
fi
if run vortex8 "$SRC/examples/vortex.json"; then
  check_json vortex8 "$(cat "$W/vortex8.json")" 'r["vertices_mean"] <= 20000' 'r["area_rel_error"] <= 0.02' 'r["shape_error_l1"] <= 1e-2'
fi
if run vortex2 "$SRC/examples/vortex_t2.json"; then
  check_json vortex2 "$(cat "$W/vortex2.json")" 'r["vertices_mean"] <= 20000' 'r["area_rel_error"] <= 0.005' 'r["shape_error_l1"] <= 2e-3'
fi

# Transports no issue lists, against a fixed uniform grid of at least as many vertices.
for name in deformation rotating_square; do
  run "$name" "$SRC/examples/$name.json" || continue
  n=$($PY -c "import json,math,sys; print(math.ceil(math.sqrt(json.load(open(sys.argv[1]))['vertices_mean'])))" "$W/$name.json")
  fixed_problem "$SRC/examples/$name.json" "$W/${name}_fixed_problem.json" square "$n"
  run "${name}_fixed" "$W/${name}_fixed_problem.json" || continue
  $PY - "$W/$name.json" "$W/${name}_fixed.json" "$name" <<'PY' && ok "$name: adapted beats the fixed grid by 4x in L1" || fail "$name: adapted against fixed"
import json, sys
a, f = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print("%s: adapted L1 %.3g at %.0f vertices, fixed %.3g at %.0f (%.1fx)" % (sys.argv[3], a["shape_error_l1"], a["vertices_mean"],
      f["shape_error_l1"], f["vertices_mean"], f["shape_error_l1"] / a["shape_error_l1"]))
sys.exit(0 if f["vertices_mean"] >= a["vertices_mean"] and f["shape_error_l1"] >= 4 * a["shape_error_l1"] else 1)
PY
done
[ "$fails" -eq 0 ] && echo "all passed" || { echo "$fails failure(s)"; exit 1; }
