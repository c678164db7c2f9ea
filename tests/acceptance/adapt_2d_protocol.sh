#!/usr/bin/env bash
# Issue 2 acceptance through the command line, measured by the independent checker
# (../shared/tools/protocol.sh + meshcheck.py): 20x20 start, 5 cycles of (adapt; re-sample).
# Also the one-pass speed case (linear-2d-x10 from a 60x60 grid, gradation off), whose
# conformity is checked here and whose time is measured by bench/adapt_2d.sh.
source "$(dirname "$0")/lib/common.sh"

for case_ in linear-2d rotated-2d; do
  for grad in default off; do
    extra=(); [ $grad = off ] && extra=(--hgrad -1)
    json=$("$TOOLS/protocol.sh" "$case_" 20 5 "$ANISO" "${extra[@]}" 2>"$W/log") || { fail "$case_: $(tail -3 "$W/log")"; continue; }
    echo "$case_ (gradation $grad): $json"
    check_json "$case_/$grad" "$json" "r['inverted'] == 0" "r['degenerate'] == 0" "r['nonmanifold_facets'] == 0" \
      "abs(r['measure'] - 1.0) < 1e-12" "r['len_in_range'] >= 0.98" \
      "0.8 <= r['elements_over_target'] <= 1.4"
    # rotated-2d: the 13.1-degree corners of the square in that metric cap q_min at 0.383
    # (see tests/adapt/acceptance_test.cpp); linear-2d has no such corner.
    if [ "$case_" = linear-2d ]; then check_json "$case_/$grad" "$json" "r['q_min'] >= 0.6"; fi
    if [ "$case_" = rotated-2d ]; then check_json "$case_/$grad" "$json" "r['q_min'] >= 0.9 * 0.383"; fi
  done
done

# one pass, 60x60 start, every size divided by 10 (~107k triangles), gradation off
$PY "$TOOLS/gen.py" linear-2d-x10 60 "$W/x10"
for interp in log size; do
  "$ANISO" adapt "$W/x10.mesh" --metric "$W/x10.sol" -o "$W/x10_$interp.mesh" --hgrad -1 --interp $interp -v 0 >/dev/null 2>"$W/log" \
    || { fail "x10 $interp: $(tail -1 "$W/log")"; continue; }
  json=$($PY "$TOOLS/meshcheck.py" linear-2d-x10 "$W/x10_$interp.mesh" --json)
  echo "linear-2d-x10 one pass (--interp $interp): $json"
  check_json "x10/$interp" "$json" "r['inverted'] == 0" "abs(r['measure'] - 1.0) < 1e-12" "r['q_min'] >= 0.29"
  # MMG2D reaches 98.9% here. Interpolating sizes linearly between the 60x60 samples reproduces
  # this field's linear size law; the default log-Euclidean interpolation underestimates sizes
  # by up to 22% in the first background cell around the layer (measured: ~98.1%).
  if [ $interp = size ]; then check_json "x10/$interp" "$json" "r['len_in_range'] >= 0.989"; fi
  if [ $interp = log ]; then check_json "x10/$interp" "$json" "r['len_in_range'] >= 0.97"; fi
done
finish
