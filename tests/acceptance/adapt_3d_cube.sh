#!/usr/bin/env bash
# Issue 6 acceptance through the command line, measured by the independent checker
# (../shared/tools/gen.py + meshcheck.py): the unit cube's 10x10x10 Kuhn grid, 5 cycles of
# (aniso adapt; re-sample the analytic metric at the new vertices), the protocol of
# ../shared/tools/protocol.sh, with the last mesh kept for the boundary checks.
#   linear-3d-ugawg: >= 97% of edges in [1/sqrt2, sqrt2], q_min >= 0.35, 0.9-1.5 x the complexity
#   polar1-3d:       >= 90% in band, q_min >= 0.2, 0.9-2.0 x the complexity
# and on both: no inverted or degenerate element, volume 1 to 1e-12, every boundary triangle
# exactly on the cube face its ref names, every boundary face listed once. The thresholds are
# the issue's, with gradation off as in its reference figures; with the default gradation the
# validity and boundary checks alone (the conformity then measures a different field).
# Times are printed, never asserted (bench/adapt_3d.sh measures them).
source "$(dirname "$0")/lib/common.sh"

# Boundary triangles of MESH: on their cube face, listed exactly once, nothing unlisted.
boundary_report() {
  $PY - "$1" "$TOOLS" <<'EOF'
import json, sys
import numpy as np
sys.path.insert(0, sys.argv[2])
import meshcheck
m = meshcheck.read_medit(sys.argv[1])
xyz, tri = m["xyz"], m["Triangles"]
off = 0
for row in tri:
    ref = int(row[3])
    axis, side = (ref - 1) // 2, float((ref - 1) % 2)
    if not (1 <= ref <= 6 and np.all(xyz[row[:3] - 1, axis] == side)):
        off += 1
cells = m["Tetrahedra"][:, :4] - 1
faces = np.sort(np.concatenate([np.delete(cells, j, axis=1) for j in range(4)]), axis=1)
u, c = np.unique(faces, axis=0, return_counts=True)
listed = np.sort(tri[:, :3] - 1, axis=1)
lu, lc = np.unique(listed, axis=0, return_counts=True)
bnd = set(map(tuple, u[c == 1]))
ls = set(map(tuple, lu))
print(json.dumps({"triangles": len(tri), "off_face": off, "listed_twice": int((lc > 1).sum()),
                  "unlisted": len(bnd - ls), "listed_not_boundary": len(ls - bnd)}))
EOF
}

run_protocol() {  # run_protocol CASE TAG [adapt args...]: leaves $W/TAG.mesh
  local case_=$1 tag=$2; shift 2
  $PY "$TOOLS/gen.py" "$case_" 10 "$W/$tag" || return 1
  for i in 1 2 3 4 5; do
    local t0 t1
    t0=$(date +%s.%N)
    "$ANISO" adapt "$W/$tag.mesh" --metric "$W/$tag.sol" -o "$W/$tag.next.mesh" -v 0 "$@" >"$W/$tag.log" 2>&1
    local rc=$?
    t1=$(date +%s.%N)
    [ $rc -le 1 ] && [ -s "$W/$tag.next.mesh" ] || { echo "cycle $i: adapt failed (rc $rc): $(tail -2 "$W/$tag.log")"; return 1; }
    echo "  $tag cycle $i: $(echo "$t1 - $t0" | bc) s"
    mv "$W/$tag.next.mesh" "$W/$tag.mesh"
    $PY "$TOOLS/gen.py" --resample "$case_" "$W/$tag.mesh" "$W/$tag.sol" || return 1
  done
}

for case_ in linear-3d-ugawg polar1-3d; do
  for grad in off default; do
    tag="$case_-$grad"
    extra=(); [ $grad = off ] && extra=(--hgrad -1)
    run_protocol "$case_" "$tag" "${extra[@]}" || { fail "$tag"; continue; }
    json=$($PY "$TOOLS/meshcheck.py" "$case_" "$W/$tag.mesh" --json)
    echo "$tag: $json"
    check_json "$tag" "$json" "r['inverted'] == 0" "r['degenerate'] == 0" "r['nonmanifold_facets'] == 0" \
      "abs(r['measure'] - 1.0) < 1e-12"
    bjson=$(boundary_report "$W/$tag.mesh")
    echo "$tag boundary: $bjson"
    check_json "$tag" "$bjson" "r['off_face'] == 0" "r['listed_twice'] == 0" "r['unlisted'] == 0" \
      "r['listed_not_boundary'] == 0" "r['triangles'] > 0"
    [ $grad = off ] || continue
    if [ "$case_" = linear-3d-ugawg ]; then
      check_json "$tag" "$json" "r['len_in_range'] >= 0.97" "r['q_min'] >= 0.35" "0.9 <= r['elements_over_target'] <= 1.5"
    else
      check_json "$tag" "$json" "r['len_in_range'] >= 0.90" "r['q_min'] >= 0.2" "0.9 <= r['elements_over_target'] <= 2.0"
    fi
  done
done
finish
