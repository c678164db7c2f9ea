# Shared by tests/acceptance/transport_2d.sh and transport_3d.sh (sourced after common.sh).
# run NAME PROBLEM-FILE [aniso solve options]: the report in $W/NAME.json and a summary line.
run() {
  local name=$1 file=$2; shift 2
  "$ANISO" solve "$file" -o "$W/$name" --json -v -1 "$@" >"$W/$name.json" 2>"$W/$name.err" \
    || { fail "$name: exit $? $(cat "$W/$name.err")"; return 1; }
  $PY -c "import json,sys; r=json.load(open(sys.argv[1])); print('%s: %.0f vertices on average (max %d), area (volume) error %.2e, L1 %.4g, %.1f s' % (sys.argv[2], r['vertices_mean'], r['vertices_max'], r['area_rel_error'], r['shape_error_l1'], r['seconds']))" "$W/$name.json" "$name"
}
# fixed_problem PROBLEM OUT SHAPE N: the problem on a fixed N-cell grid ("square" or "cube"), no
# remeshing: the uniform mesh the adapted runs are held against.
fixed_problem() {
  $PY - "$1" "$2" "$3" "$4" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["mesh"] = {sys.argv[3]: int(sys.argv[4])}
p["interface"]["every"] = 0
json.dump(p, open(sys.argv[2], "w"))
PY
}
