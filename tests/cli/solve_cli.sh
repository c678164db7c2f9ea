#!/usr/bin/env bash
# aniso solve on small versions of the examples, and bad problem files.
source "$(dirname "$0")/lib.sh"
expect_rc 0 "boundary layers, 3 cycles to 1500" "$ANISO" solve "$SRC/examples/boundary_layers.json" -o "$W/bl" --cycles 3 --target 1500 --json
$PY - "$W/out" <<'PY' && pass "report: count within 15%, e_tot below the start's" || fail "report: $(head -c 400 "$W/out")"
import json, sys
r = json.load(open(sys.argv[1]))
assert abs(r["elements"] / 1500 - 1) < 0.15, r["elements"]
assert r["e_tot"] < 0.1 * r["cycles"][0]["e_tot"], (r["e_tot"], r["cycles"][0]["e_tot"])
PY
for f in solution.mesh u.sol solution.vtu report.json; do [ -s "$W/bl/$f" ] || fail "missing $f"; done
grep -q "SolAtVertices" "$W/bl/u.sol" && pass "u written as a .sol" || fail "u.sol content"
[ ! -e "$W/bl/solution.sol" ] && pass "no solution.sol beside solution.mesh (it would be read as a metric)" || fail "solution.sol written"
# solution.sol beside solution.mesh is u, not a metric: render draws the mesh uncoloured
expect_rc 0 "render the solution mesh" "$ANISO" render "$W/bl/solution.mesh" -o "$W/bl.svg" -v 0
grep -q "linearGradient" "$W/bl.svg" && fail "render coloured the mesh by u taken as a metric" || pass "rendered uncoloured"
expect_rc 0 "render --field u.sol" "$ANISO" render "$W/bl/solution.mesh" --field "$W/bl/u.sol" -o "$W/u.svg" -v 0
grep -q "u.sol" "$W/u.svg" && pass "coloured by u, the bar named after it" || fail "render --field: no legend"
expect_rc 0 "adapt solution.mesh with -hmax: no metric picked up beside it" "$ANISO" adapt "$W/bl/solution.mesh" -hmax 0.1 -o "$W/re.mesh"
grep -q "^metric  --hmax 0.1" "$W/out" && pass "the summary says the metric is --hmax" || fail "metric line: $(head -1 "$W/out")"
expect_rc 0 "convection-diffusion, 2 cycles to 1000" "$ANISO" solve "$SRC/examples/convection_diffusion.json" -o "$W/cd" --cycles 2 --target 1000 -v 0

# HDE in the loop. The convection-diffusion data jump at the corner (0, 1): the recovered
# derivatives grow there with every refinement. The loop must neither crash, nor meet a singular
# system, nor let the count run away (it made 125 000 triangles for a target of 4400 before the
# lifted area of a P1 lift was taken from its own triangles). The HDE loop's final count on the
# convection-diffusion problem scatters from one target to the next: 0.78-1.34 x the target
# (measured at 1000, 1500, 2500, 4400 with 4 and 8 cycles; boundary layers 0.99-1.03), so the
# count is checked for runaway, not for the metric loop's 15%.
for spec in "cd|convection_diffusion" "bl|boundary_layers"; do
  name=${spec%%|*}; file=${spec#*|}
  # exit 1 (a count outside 15%) is allowed here; a solver failure is not (the report's "unmet")
  "$ANISO" solve "$SRC/examples/$file.json" --method hde -o "$W/hde_$name" --cycles 4 --target 1500 --json >"$W/out" 2>"$W/err"
  rc=$?; [ $rc -le 1 ] || fail "$name by HDE: exit $rc: $(cat "$W/err")"
  $PY - "$W/out" <<'PY' && pass "$name by HDE: every cycle solved, no runaway count, sane elements" || fail "$name by HDE: $(head -c 600 "$W/out")"
import json, sys
r = json.load(open(sys.argv[1]))
assert "unmet" not in r, r["unmet"]
assert abs(r["elements"] / 1500 - 1) < 0.5, r["elements"]
assert r["sigma_max"] < 1e6, r["sigma_max"]
assert all(c["elements"] < 2 * 1500 for c in r["cycles"]), [c["elements"] for c in r["cycles"]]
PY
done

# tetrahedra: the 3D example, small, both methods; the solution files are 3D
expect_rc 0 "3D boundary layers, 2 cycles to 3000 tets" "$ANISO" solve "$SRC/examples/boundary_layers_3d.json" -o "$W/bl3" --cycles 2 --target 3000 --json
$PY - "$W/out" "$W/bl3/solution.mesh" <<'PY' && pass "3D report: count within 15%, half the start's tets at a third of its e_tot, a tetrahedral mesh written" || fail "3D report: $(head -c 400 "$W/out")"
import json, sys
r = json.load(open(sys.argv[1]))
assert abs(r["elements"] / 3000 - 1) < 0.15, r["elements"]
assert r["e_tot"] < r["cycles"][0]["e_tot"] / 3, (r["e_tot"], r["cycles"][0]["e_tot"])
text = open(sys.argv[2]).read()
import re
assert "Tetrahedra" in text and re.search(r"Dimension\s+3", text), "not a 3D tetrahedral mesh"
PY
expect_rc 0 "the 3D solution by aniso compare --exact" "$ANISO" compare "$W/bl3/solution.mesh" "$W/bl3/u.sol" --json \
  --exact "$($PY -c "import json, sys; print(json.load(open(sys.argv[1]))['exact'])" "$SRC/examples/boundary_layers_3d.json")"
"$ANISO" solve "$SRC/examples/boundary_layers_3d.json" --method hde -o "$W/bl3h" --cycles 1 --target 3000 --json >"$W/out" 2>"$W/err"
rc=$?; [ $rc -le 1 ] && grep -q '"e_tot"' "$W/out" && ! grep -q '"unmet"' "$W/out" && pass "3D by HDE: one cycle solved (exit $rc)" || fail "3D by HDE: exit $rc: $(cat "$W/err")"
printf '%s\n' '{"mesh": {"box": [0, 0, 0, 2, 1, 1], "n": [4, 2, 2]}, "equation": {"f": 1}, "boundary": [{"ref": 1, "dirichlet": 0}, {"ref": 6, "neumann": "x"}], "adapt": {"target": 2000, "cycles": 2}}' >"$W/box3.json"
expect_rc 0 "a 3D box with Dirichlet and Neumann faces" "$ANISO" solve "$W/box3.json" -o "$W/box3" -v 0

# bad problem files: exit 2, one line naming the file and the key, nothing written
bad() {  # NAME EXPECTED-TEXT JSON
  printf '%s\n' "$3" >"$W/$1.json"
  "$ANISO" solve "$W/$1.json" -o "$W/out_$1" >"$W/out" 2>"$W/err"; rc=$?
  if [ $rc -ne 2 ]; then fail "$1: exit $rc ($(cat "$W/err"))"; return; fi
  grep -q "$1.json" "$W/err" && grep -q -- "$2" "$W/err" || { fail "$1: message: $(cat "$W/err")"; return; }
  [ "$(wc -l <"$W/err")" -eq 1 ] || { fail "$1: more than one line: $(cat "$W/err")"; return; }
  [ -e "$W/out_$1" ] && { fail "$1: output written"; return; }
  pass "$1: $(cat "$W/err")"
}
bad not_json "JSON" '{"mesh": {"square": 4}, "boundary": [}'
bad unknown_key "unknown key" '{"mesh": {"square": 4}, "boundary": [], "equaton": {}}'
bad no_boundary "boundary" '{"mesh": {"square": 4}}'
bad strength_and_area_ratio "not both" '{"mesh": {"square": 4}, "boundary": [], "adapt": {"method": "hde", "strength": 0.1, "area_ratio": 4}}'
bad bad_expression "equation.f" '{"mesh": {"square": 4}, "boundary": [{"ref": 1, "dirichlet": 0}], "equation": {"f": "sin(x"}}'
bad bad_method "adapt.method" '{"mesh": {"square": 4}, "boundary": [{"ref": 1, "dirichlet": 0}], "adapt": {"method": "magic"}}'
bad both_conditions "dirichlet" '{"mesh": {"square": 4}, "boundary": [{"ref": 1, "dirichlet": 0, "neumann": 1}]}'
bad bad_target "adapt.target" '{"mesh": {"square": 4}, "boundary": [{"ref": 1, "dirichlet": 0}], "adapt": {"target": -3}}'
bad number_overflow "number overflow" '{"mesh": {"square": 4}, "boundary": [], "adapt": {"target": 4e400}}'  # found by tests/fuzz
bad huge_ref "boundary\[0\].ref" '{"mesh": {"square": 4}, "boundary": [{"ref": 1.3e62, "dirichlet": 0}]}'  # found by tests/fuzz (UB cast)
bad huge_cycles "adapt.cycles" '{"mesh": {"square": 4}, "boundary": [{"ref": 1, "dirichlet": 0}], "adapt": {"cycles": 1e20}}'
bad fractional_ref "boundary\[0\].ref" '{"mesh": {"square": 4}, "boundary": [{"ref": 1.5, "dirichlet": 0}]}'
bad beta_2d_on_tets "bx, by, bz" '{"mesh": {"cube": 2}, "boundary": [{"ref": 1, "dirichlet": 0}], "equation": {"beta": [1, 1]}}'
bad beta_3d_on_plane "bx, by]" '{"mesh": {"square": 2}, "boundary": [{"ref": 1, "dirichlet": 0}], "equation": {"beta": [1, 1, 1]}}'
bad box_sizes "mesh.n" '{"mesh": {"box": [0, 0, 0, 1, 1, 1], "n": [2, 2]}, "boundary": []}'
bad cube_too_fine "mesh.cube" '{"mesh": {"cube": 1000}, "boundary": []}'
bad ref_missing_3d "no boundary triangle of the mesh has ref 9" '{"mesh": {"cube": 2}, "boundary": [{"ref": 9, "dirichlet": 0}]}'
expect_rc 2 "missing problem file" "$ANISO" solve "$W/nope.json"

# level-set transport (issue 16): a disc carried across the square in 8 steps, the report's keys,
# the outputs, and bad transport sections
printf '%s\n' '{"name": "disc", "mesh": {"square": 10},
  "transport": {"phi": "sqrt((x-0.3)^2+(y-0.5)^2)-0.2", "velocity": ["0.5", "0"], "dt": 0.1, "t_end": 0.8,
                "exact": "sqrt((x-0.7)^2+(y-0.5)^2)-0.2"},
  "interface": {"width": 0.005, "layers": 4, "hmax": 0.1, "curvature_error": 2e-5, "initial_cycles": 3},
  "output": {"save_every": 4}}' >"$W/disc.json"
expect_rc 0 "transport of a disc, 8 steps" "$ANISO" solve "$W/disc.json" -o "$W/disc" --json
$PY - "$W/out" "$W/disc" <<'PY' && pass "transport report: keys, shape error, area, outputs" || fail "transport report: $(head -c 600 "$W/out")"
import json, os, sys
r = json.load(open(sys.argv[1]))
for k in ["vertices_mean", "vertices_max", "area_start", "area_end", "area_rel_error", "shape_error_l1", "seconds", "steps"]:
    assert k in r, k
assert r["steps"] == 8 and r["remeshes"] == 8, r
assert r["shape_error_l1"] < 1e-4, r["shape_error_l1"]
assert r["area_rel_error"] < 1e-10, r["area_rel_error"]
d = sys.argv[2]
for f in ["solution.mesh", "phi.sol", "solution.vtu", "history.csv", "report.json", "series.pvd",
          "series/step_000000.vtu", "series/step_000004.vtu", "series/step_000008.vtu"]:
    assert os.path.getsize(os.path.join(d, f)) > 0, f
rows = open(os.path.join(d, "history.csv")).read().split()
assert rows[0].startswith("step,t,vertices") and len(rows) == 10, rows[:2]
assert open(os.path.join(d, "series.pvd")).read().count("<DataSet") == 3
PY
expect_rc 0 "transport with --frames" "$ANISO" solve "$W/disc.json" -o "$W/disc_frames" --frames "$W/frames" -v 0
[ "$(ls "$W/frames" | grep -c '^frame_0000[0-9][0-9].png$')" -eq 3 ] && pass "a PNG per saved step (0, 4, 8)" || fail "frames: $(ls "$W/frames")"
# the same loop on tetrahedra: a ball carried across the cube in 4 steps
printf '%s\n' '{"name": "ball", "mesh": {"cube": 5},
  "transport": {"phi": "sqrt((x-0.35)^2+(y-0.5)^2+(z-0.5)^2)-0.2", "velocity": ["0.75", "0", "0"], "dt": 0.1,
                "t_end": 0.4, "exact": "sqrt((x-0.65)^2+(y-0.5)^2+(z-0.5)^2)-0.2"},
  "interface": {"every": 2, "width": 0.02, "layers": 3, "hmax": 0.2, "curvature_error": 2e-3, "initial_cycles": 2},
  "output": {"save_every": 2}}' >"$W/ball.json"
expect_rc 0 "transport of a ball, 4 steps on tetrahedra" "$ANISO" solve "$W/ball.json" -o "$W/ball" --json
$PY - "$W/out" "$W/ball" <<'PY' && pass "3D transport report: volume kept, shape error, tetrahedral outputs" || fail "3D transport: $(head -c 600 "$W/out")"
import json, os, sys
r = json.load(open(sys.argv[1]))
assert r["steps"] == 4 and r["remeshes"] == 2, r
assert abs(r["area_start"] - 4 / 3 * 3.14159265 * 0.008) < 0.05 * 0.0335, r["area_start"]  # the ball's volume
assert r["area_rel_error"] < 1e-10 and 0 < r["shape_error_l1"] < 2e-3, r
d = sys.argv[2]
words = open(os.path.join(d, "solution.mesh")).read().split()
assert "Tetrahedra" in words, "no tetrahedra"
sol = open(os.path.join(d, "phi.sol")).read().split()
assert sol[sol.index("Dimension") + 1] == "3", sol[:6]
assert open(os.path.join(d, "series.pvd")).read().count("<DataSet") == 3
PY
"$ANISO" solve "$W/ball.json" -o "$W/ball_frames" --frames "$W/ball_png" >"$W/out" 2>"$W/err"; rc=$?
[ $rc -eq 2 ] && grep -q "frames" "$W/err" && [ ! -e "$W/ball_frames" ] && [ ! -e "$W/ball_png" ] &&
  pass "--frames on tetrahedra refused, nothing written: $(cat "$W/err")" || fail "--frames on tetrahedra: rc $rc $(cat "$W/err")"
printf '%s\n' '{"name": "two discs", "mesh": {"square": 10},
  "transport": {"phi": ["sqrt((x-0.3)^2+(y-0.5)^2)-0.2", "sqrt((x-0.25)^2+(y-0.85)^2)-0.08"], "velocity": ["0.5", "0"],
                "dt": 0.1, "t_end": 0.8, "exact": [null, "sqrt((x-0.65)^2+(y-0.85)^2)-0.08"]},
  "interface": {"width": 0.005, "layers": 4, "hmax": 0.1, "curvature_error": 2e-5, "initial_cycles": 3}}' >"$W/discs.json"
expect_rc 0 "transport of two level sets" "$ANISO" solve "$W/discs.json" -o "$W/discs" --json
$PY - "$W/out" "$W/discs/phi.sol" <<'PY' && pass "two level sets: per-set areas and errors, two fields in phi.sol" || fail "two level sets: $(head -c 600 "$W/out")"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["level_sets"] == 2 and len(r["areas_start"]) == 2, r
assert r["shape_errors_l1"][0] is None and r["shape_errors_l1"][1] < 1e-4, r["shape_errors_l1"]
assert abs(r["shape_error_l1"] - r["shape_errors_l1"][1]) < 1e-15
words = open(sys.argv[2]).read().split()
i = words.index("SolAtVertices")
assert words[i + 2] == "2", words[i:i + 5]  # two scalar fields
PY
bad transport_exact_count "transport.exact" '{"mesh": {"square": 4}, "transport": {"phi": ["x", "y"], "velocity": ["1", "0"], "dt": 0.1, "t_end": 1, "exact": ["x"]}, "interface": {"width": 0.1}}'
bad transport_no_interface "interface" '{"mesh": {"square": 4}, "transport": {"phi": "x", "velocity": ["1", "0"], "dt": 0.1, "t_end": 1}}'
bad transport_velocity_size "transport.velocity" '{"mesh": {"square": 4}, "transport": {"phi": "x", "velocity": ["1"], "dt": 0.1, "t_end": 1}, "interface": {"width": 0.1}}'
bad transport_velocity_variable "transport.velocity\[1\]" '{"mesh": {"square": 4}, "transport": {"phi": "x", "velocity": ["1", "s"], "dt": 0.1, "t_end": 1}, "interface": {"width": 0.1}}'
bad transport_dt "transport.dt" '{"mesh": {"square": 4}, "transport": {"phi": "x", "velocity": ["1", "0"], "dt": 0, "t_end": 1}, "interface": {"width": 0.1}}'
bad transport_too_many_steps "million" '{"mesh": {"square": 4}, "transport": {"phi": "x", "velocity": ["1", "0"], "dt": 1e-9, "t_end": 1}, "interface": {"width": 0.1}}'
bad transport_with_boundary "unknown key" '{"mesh": {"square": 4}, "transport": {"phi": "x", "velocity": ["1", "0"], "dt": 0.1, "t_end": 1}, "interface": {"width": 0.1}, "boundary": []}'
bad transport_width "interface.width" '{"mesh": {"square": 4}, "transport": {"phi": "x", "velocity": ["1", "0"], "dt": 0.1, "t_end": 1}, "interface": {"width": -1}}'
bad transport_planar_velocity_on_tets "transport.velocity" '{"mesh": {"cube": 2}, "transport": {"phi": "x", "velocity": ["1", "0"], "dt": 0.1, "t_end": 1}, "interface": {"width": 0.1}}'
bad transport_space_velocity_on_a_plane "transport.velocity" '{"mesh": {"square": 2}, "transport": {"phi": "x", "velocity": ["1", "0", "0"], "dt": 0.1, "t_end": 1}, "interface": {"width": 0.1}}'

# the wave equation: a short run with windows and a fixed reference, its report and outputs
printf '%s\n' '{"name": "pulse", "mesh": {"square": 10},
  "wave": {"f": "(t < 0.05 ? 1 : 0) * exp(-((x-0.5)^2+(y-0.5)^2)/0.01)", "dt": 0.01, "t_end": 0.2},
  "adapt": {"every": 5, "target": 800, "hmax": 0.1}, "reference": {"square": 40}, "output": {"save_every": 10}}' >"$W/pulse.json"
expect_rc 0 "wave, 20 steps in windows of 5" "$ANISO" solve "$W/pulse.json" -o "$W/pulse" --json
$PY - "$W/out" "$W/pulse" <<'PY' && pass "wave report: keys, remeshes, a small L2 difference, outputs" || fail "wave report: $(head -c 600 "$W/out")"
import json, os, sys
r = json.load(open(sys.argv[1]))
for k in ["vertices_mean", "vertices_max", "l2_rel_error", "energy_end", "energy_lost_total", "seconds", "steps"]:
    assert k in r, k
assert r["steps"] == 20 and r["remeshes"] == 4, r
assert 0 < r["l2_rel_error"] < 0.2, r["l2_rel_error"]
assert r["energy_end"] > 0
for f in ["solution.mesh", "u.sol", "solution.vtu", "history.csv", "report.json", "series.pvd", "series/step_000020.vtu"]:
    assert os.path.getsize(os.path.join(sys.argv[2], f)) > 0, f
PY
printf '%s\n' '{"mesh": {"square": 10}, "heat": {"mu": 0.01, "f": "exp(-((x-0.3-t)^2+(y-0.5)^2)/0.001)", "dt": 0.02, "t_end": 0.2},
  "adapt": {"every": 5, "target": 800, "hmax": 0.1}}' >"$W/heat.json"
expect_rc 0 "heat, 10 steps in windows of 5" "$ANISO" solve "$W/heat.json" -o "$W/heat" --json
$PY - "$W/out" <<'PY' && pass "heat report: the heat equation, remeshed twice, energy reported" || fail "heat report: $(head -c 600 "$W/out")"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["equation"] == "heat" and r["steps"] == 10 and r["remeshes"] == 2, r
assert r["energy_end"] > 0 and r["l2_rel_error"] is None
PY
bad heat_theta "heat.theta" '{"mesh": {"square": 4}, "heat": {"f": "0", "dt": 0.1, "t_end": 1, "theta": 0.2}}'
bad heat_and_wave "not both" '{"mesh": {"square": 4}, "heat": {"f": "0", "dt": 0.1, "t_end": 1}, "wave": {"f": "0", "dt": 0.1, "t_end": 1}}'
bad heat_with_c "heat.c" '{"mesh": {"square": 4}, "heat": {"f": "0", "dt": 0.1, "t_end": 1, "c": 1}}'
bad wave_no_f "wave.f" '{"mesh": {"square": 4}, "wave": {"dt": 0.1, "t_end": 1}}'
bad wave_and_transport "not both" '{"mesh": {"square": 4}, "wave": {"f": "0", "dt": 0.1, "t_end": 1}, "transport": {}}'
bad wave_bad_adapt_key "adapt.cycles" '{"mesh": {"square": 4}, "wave": {"f": "0", "dt": 0.1, "t_end": 1}, "adapt": {"cycles": 3}}'
bad wave_speed "wave.c" '{"mesh": {"square": 4}, "wave": {"f": "0", "dt": 0.1, "t_end": 1, "c": 0}}'
finish
