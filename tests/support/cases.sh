# The analytic benchmark cases of ../shared/tools/cases.py written for Aniso alone: the start mesh
# as `aniso generate` writes it and the metric as `aniso metric --sizes/--angle` samples it, so
# that the CLI and acceptance scripts run in a clone without ../shared. Sourced by
# tests/cli/lib.sh and tests/acceptance/lib/common.sh, which set $ANISO.
# tests/cli/metric_analytic.sh checks, when ../shared is there, that every metric here equals
# cases.py's (to round-off: 0 to 9e-16 of the largest entry) and that case_start writes gen.py's
# start mesh and metric bit for bit.

# case_shape CASE: "square" or "cube", the box of the case.
case_shape() {
  case $1 in
    *-3d*) echo cube ;;
    *) echo square ;;
  esac
}

# case_metric_args CASE: sets the array CASE_METRIC to the `aniso metric` options of the case.
case_metric_args() {
  local lin2='0.001 + 2*(0.1 - 0.001)*abs(y - 0.5)'
  case $1 in
    linear-2d) CASE_METRIC=(--sizes 0.1 "$lin2") ;;
    linear-2d-fine) CASE_METRIC=(--sizes 0.1 '0.0001 + 2*(0.1 - 0.0001)*abs(y - 0.5)') ;;
    # every size / 10: the same metric as --sizes 0.01 "($lin2)/10", but written as cases.py
    # computes it, (1/h²)·10², so that it is gen.py's bit for bit (the sizes form differs in the
    # last bit, and the one-pass run from it differs)
    linear-2d-x10) CASE_METRIC=(--tensor '1/0.1^2*100' 0 "1/($lin2)^2*100") ;;
    rotated-2d) CASE_METRIC=(--sizes 0.05 0.005 --angle 'pi/6') ;;
    linear-3d) CASE_METRIC=(--sizes 0.1 0.1 '0.01 + 2*(0.1 - 0.01)*abs(z - 0.5)') ;;
    linear-3d-ugawg) CASE_METRIC=(--sizes 0.1 0.1 '0.001 + 2*(0.1 - 0.001)*abs(z - 0.5)') ;;
    # every size / 2, written as cases.py computes it ((1/h²)·2², as linear-2d-x10)
    linear-3d-x2) CASE_METRIC=(--tensor '1/0.1^2*4' 0 '1/0.1^2*4' 0 0 '1/(0.001 + 2*(0.1 - 0.001)*abs(z - 0.5))^2*4') ;;
    polar1-3d) CASE_METRIC=(--sizes '0.001 + 2*(0.1 - 0.001)*abs(hypot(x, y) - 0.5)' 0.1 0.1 --angle 'atan2(y, x)') ;;
    *) echo "cases.sh: no analytic metric for case '$1'" >&2; return 1 ;;
  esac
}

# case_start CASE N STEM: STEM.mesh, the N x N (x N) grid of the case's box, and STEM.sol, the
# case's metric at its vertices (what `gen.py CASE N STEM` writes).
case_start() {
  "$ANISO" generate "$(case_shape "$1")" "$2" -o "$3.mesh" >/dev/null || return 1
  case_resample "$1" "$3.mesh" "$3.sol"
}

# case_resample CASE MESH OUT.sol: the case's metric at the vertices of MESH (`gen.py --resample`).
case_resample() {
  case_metric_args "$1" || return 1
  "$ANISO" metric "$2" "${CASE_METRIC[@]}" -o "$3" -v -1
}
