#!/usr/bin/env bash
# Issue 2 acceptance through the command line: the reference protocol of
# ../shared/tools/protocol.sh (20x20 start, 5 cycles of adapt + re-sample the analytic metric) run
# by Aniso alone (lib/common.sh: run_protocol), measured by `aniso stats` and, when ../shared is
# beside the clone, also by the independent checker meshcheck.py with the same thresholds.
# Also the one-pass speed case (linear-2d-x10 from a 60x60 grid, gradation off), whose
# conformity is checked here and whose time is measured by bench/adapt_2d.sh.
#
# How the two checkers compare. aniso stats measures edges and elements in the vertex metrics
# (the log-Euclidean interpolation the adapter sees), meshcheck.py in the analytic metric (edge
# lengths by 5 Gauss points, quality at the centroid); aniso stats' target is the complexity of
# the vertex metrics integrated on the mesh, meshcheck's a midpoint rule on a 1000² grid. The
# start is gen.py's grid bit for bit and the re-sampled metric gen.py's (tests/cli/metric_analytic.sh),
# so the meshes are the old protocol's. Measured on them (stats / meshcheck):
#   linear-2d:     1191 triangles, in band 1.0000 / 0.9989, q_min 0.8504 / 0.8504, elements over
#                  target 1.107 / 1.109 (targets 1076.3 / 1073.9; the closed form is 1074.3)
#   rotated-2d:    identical (a constant metric): 0.9974, q_min 0.3834, 1.110
#   linear-2d-x10: log 0.9797 / 0.9797, q_min 0.7204 / 0.7204; size 0.9987 / 0.9987, 0.6829 / 0.6829
# On linear-2d stats' in-band share reads 0.11 points above meshcheck's, so its threshold is
# raised by that gap rounded up to 0.005: 0.985 where meshcheck's is 0.98, as strict as before;
# elsewhere the two agree and the thresholds are the same. Default gradation and gradation off
# give the same meshes here (these fields grow slower than the 1.3 gradation allows).
source "$(dirname "$0")/lib/common.sh"

# meshcheck_json CASE MESH: the independent checker's report, or "" without ../shared/tools
meshcheck_json() {
  [ -n "$TOOLS" ] && $PY "$TOOLS/meshcheck.py" "$1" "$2" --json
}

for case_ in linear-2d rotated-2d; do
  for grad in default off; do
    tag=$case_-$grad
    extra=(); [ $grad = off ] && extra=(--hgrad -1)
    run_protocol "$case_" 20 5 "$tag" "${extra[@]}" >"$W/log" || { fail "$tag: $(tail -3 "$W/log")"; continue; }
    json=$(stats_json "$tag") || { fail "$tag: aniso stats refused the mesh: $json"; continue; }
    echo "$tag (aniso stats): $(stats_brief "$json")"
    band=0.98; [ "$case_" = linear-2d ] && band=0.985
    check_json "$tag" "$json" "r['quality']['inverted'] == 0" "abs(r['measure'] - 1.0) < 1e-12" \
      "r['length']['in_band'] >= $band" "0.8 <= r['elements_over_expected'] <= 1.4"
    # rotated-2d: the 13.1-degree corners of the square in that metric cap q_min at 0.383
    # (see tests/adapt/acceptance_test.cpp); linear-2d has no such corner.
    if [ "$case_" = linear-2d ]; then check_json "$tag" "$json" "r['quality']['min'] >= 0.6"; fi
    if [ "$case_" = rotated-2d ]; then check_json "$tag" "$json" "r['quality']['min'] >= 0.9 * 0.383"; fi
    have_tools "cross-check with meshcheck.py" || continue
    ref=$(meshcheck_json "$case_" "$W/$tag.mesh") || { fail "$tag: meshcheck.py failed"; continue; }
    echo "$tag (meshcheck.py): $ref"
    check_json "$tag/meshcheck" "$ref" "r['inverted'] == 0" "r['degenerate'] == 0" "r['nonmanifold_facets'] == 0" \
      "abs(r['measure'] - 1.0) < 1e-12" "r['len_in_range'] >= 0.98" "0.8 <= r['elements_over_target'] <= 1.4"
    if [ "$case_" = linear-2d ]; then check_json "$tag/meshcheck" "$ref" "r['q_min'] >= 0.6"; fi
    if [ "$case_" = rotated-2d ]; then check_json "$tag/meshcheck" "$ref" "r['q_min'] >= 0.9 * 0.383"; fi
  done
done

# one pass, 60x60 start, every size divided by 10 (~107k triangles), gradation off
case_start linear-2d-x10 60 "$W/x10" || fail "x10: start mesh"
for interp in log size; do
  tag=x10_$interp
  "$ANISO" adapt "$W/x10.mesh" --metric "$W/x10.sol" -o "$W/$tag.mesh" --hgrad -1 --interp $interp -v 0 >/dev/null 2>"$W/log" \
    || { fail "$tag: $(tail -1 "$W/log")"; continue; }
  case_resample linear-2d-x10 "$W/$tag.mesh" "$W/$tag.sol" || { fail "$tag: re-sampling"; continue; }
  json=$(stats_json "$tag") || { fail "$tag: aniso stats refused the mesh: $json"; continue; }
  echo "linear-2d-x10 one pass (--interp $interp, aniso stats): $(stats_brief "$json")"
  # MMG2D reaches 98.9% here. Interpolating sizes linearly between the 60x60 samples reproduces
  # this field's linear size law; the default log-Euclidean interpolation underestimates sizes
  # by up to 22% in the first background cell around the layer (measured: ~98.0%).
  band=0.97; [ $interp = size ] && band=0.989
  check_json "$tag" "$json" "r['quality']['inverted'] == 0" "abs(r['measure'] - 1.0) < 1e-12" "r['quality']['min'] >= 0.29" \
    "r['length']['in_band'] >= $band"
  have_tools "cross-check with meshcheck.py" || continue
  ref=$(meshcheck_json linear-2d-x10 "$W/$tag.mesh") || { fail "$tag: meshcheck.py failed"; continue; }
  echo "linear-2d-x10 one pass (--interp $interp, meshcheck.py): $ref"
  check_json "$tag/meshcheck" "$ref" "r['inverted'] == 0" "abs(r['measure'] - 1.0) < 1e-12" "r['q_min'] >= 0.29" \
    "r['len_in_range'] >= $band"
done
finish
