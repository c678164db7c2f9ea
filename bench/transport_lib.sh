# Shared by bench/transport.sh and bench/transport_3d.sh (sourced after $ANISO and $W are set).
# row LABEL PROBLEM [aniso solve options]: one table row of a transport run's report.
row() {
  local label=$1 file=$2; shift 2
  "$ANISO" solve "$file" -o "$W/out" --json -v -1 "$@" >"$W/r.json" || { echo "| $label | failed: exit $? |"; return; }
  /usr/bin/python3 - "$W/r.json" "$label" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print("| %s | %d | %.0f | %d | %d/%d/%d | %.2e | %.4g | %.1f |" % (sys.argv[2], r["steps"], r["vertices_mean"], r["vertices_max"],
      r["remeshes"], r["moves"], r["fallbacks"], r["area_rel_error"], r["shape_error_l1"], r["seconds"]))
PY
}
