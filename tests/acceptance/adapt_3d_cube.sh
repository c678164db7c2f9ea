#!/usr/bin/env bash
# Issue 6 acceptance through the command line: the unit cube's 10x10x10 Kuhn grid, 5 cycles of
# (aniso adapt; re-sample the analytic metric at the new vertices), the protocol of
# ../shared/tools/protocol.sh run by Aniso alone (lib/common.sh: run_protocol), with the last mesh
# kept for the boundary checks. Measured by `aniso stats`, and when ../shared is beside the clone
# also by the independent checker meshcheck.py with the issue's thresholds:
#   linear-3d-ugawg: >= 97% of edges in [1/sqrt2, sqrt2], q_min >= 0.35, 0.9-1.5 x the complexity
#   polar1-3d:       >= 90% in band, q_min >= 0.2, 0.9-2.0 x the complexity; issue 15's
#                    >= 97% in band, and no fall below q_min 0.35 or above 1.6 x (its q_min
#                    target, 0.45, is not met: 0.38-0.43 over starts 9³-11³)
# and on both: no inverted or degenerate element, volume 1 to 1e-12, every boundary triangle
# exactly on the cube face its ref names, every boundary face listed once. The thresholds are
# the issue's, with gradation off as in its reference figures; with the default gradation the
# validity and boundary checks alone (the conformity then measures a different field).
# Times are printed, never asserted (bench/adapt_3d.sh measures them).
#
# How the two checkers compare (stats / meshcheck, gradation off, measured on these meshes in two
# runs: before and after the start grid became gen.py's bit for bit):
#   linear-3d-ugawg: in band 0.9999 / 0.9989 (1.0000 / 0.9992), q_min 0.5141 / 0.5142
#                    (0.4552 / 0.4552), elements over target 1.153 / 1.168 (1.164 / 1.179)
#   polar1-3d:       in band 0.9989 / 0.9465 (0.9986 / 0.9439), q_min 0.4109 / 0.4057
#                    (0.4085 / 0.3927), over target 1.550 / 1.552 (1.553 / 1.555)
# Since the model's lengths read the log-Euclidean middle metric in space (MetricModel::length):
#   polar1-3d:       in band 0.9988 / 0.9874, q_min 0.4147 / 0.415, over target 1.403 / 1.405
# aniso stats measures in the vertex metrics, log-Euclidean interpolated along an edge: the
# metric the adapter sees. meshcheck integrates the analytic metric at 5 Gauss points and takes
# the quality at the centroid. Where the axes turn from vertex to vertex (polar-1) the two differ
# systematically: stats read 5.2-5.5 points more in band and 0.005-0.016 more q_min (1.1 points
# and 0.000 since the middle metric). So the
# thresholds on the stats figures are raised by the largest measured gap, rounded up to 0.005, to
# be as strict as the issue's on meshcheck's: polar1-3d in band >= 0.955, q_min >= 0.22, since
# the middle metric issue 15's 0.97 + 0.015 = 0.985 (gap 0.0114) and the guard q_min >= 0.36;
# linear-3d-ugawg in band >= 0.975 (gap 0.001), q_min >= 0.35 (no gap). The targets differ the
# other way: stats integrates the vertex metrics on the mesh (linear: 39526 tetrahedra, 0.14% over
# the closed form 39471), meshcheck a midpoint rule on a 160³ grid (39016, 1.2% under it), so the
# element-count windows stay as they are.
source "$(dirname "$0")/lib/common.sh"

# Boundary triangles of MESH (Aniso's ASCII Medit output): on their cube face, listed exactly
# once, nothing unlisted.
boundary_report() {
  $PY - "$1" <<'EOF'
import json, sys
from collections import Counter
tok = open(sys.argv[1]).read().split()
per = {"Vertices": None, "Edges": 3, "Triangles": 4, "Tetrahedra": 5, "Corners": 1, "Ridges": 1,
       "RequiredVertices": 1, "RequiredEdges": 1, "RequiredTriangles": 1}
blocks, i, dim = {}, 0, 3
while i < len(tok) and tok[i] != "End":
    kw = tok[i]
    if kw in ("MeshVersionFormatted", "Dimension"):
        dim = int(tok[i + 1]) if kw == "Dimension" else dim
        i += 2
        continue
    n, k = int(tok[i + 1]), per[kw] or dim + 1
    blocks[kw] = [tok[i + 2 + j * k:i + 2 + (j + 1) * k] for j in range(n)]
    i += 2 + n * k
xyz = [[float(c) for c in row[:3]] for row in blocks["Vertices"]]
tri = [[int(c) for c in row] for row in blocks["Triangles"]]
off = 0
for a, b, c, ref in tri:
    axis, side = (ref - 1) // 2, float((ref - 1) % 2)
    if not (1 <= ref <= 6 and all(xyz[v - 1][axis] == side for v in (a, b, c))):
        off += 1
faces = Counter()
for row in blocks["Tetrahedra"]:
    t = [int(c) for c in row[:4]]
    for j in range(4):
        faces[tuple(sorted(t[:j] + t[j + 1:]))] += 1
bnd = {f for f, c in faces.items() if c == 1}
listed = Counter(tuple(sorted(t[:3])) for t in tri)
print(json.dumps({"triangles": len(tri), "off_face": off, "listed_twice": sum(c > 1 for c in listed.values()),
                  "unlisted": len(bnd - set(listed)), "listed_not_boundary": len(set(listed) - bnd)}))
EOF
}

for case_ in linear-3d-ugawg polar1-3d; do
  for grad in off default; do
    tag="$case_-$grad"
    extra=(); [ $grad = off ] && extra=(--hgrad -1)
    run_protocol "$case_" 10 5 "$tag" "${extra[@]}" || { fail "$tag"; continue; }
    json=$(stats_json "$tag") || { fail "$tag: aniso stats refused the mesh: $json"; continue; }
    echo "$tag (aniso stats): $(stats_brief "$json")"
    check_json "$tag" "$json" "r['quality']['inverted'] == 0" "abs(r['measure'] - 1.0) < 1e-12"
    bjson=$(boundary_report "$W/$tag.mesh")
    echo "$tag boundary: $bjson"
    check_json "$tag" "$bjson" "r['off_face'] == 0" "r['listed_twice'] == 0" "r['unlisted'] == 0" \
      "r['listed_not_boundary'] == 0" "r['triangles'] > 0"
    if [ $grad = off ]; then
      if [ "$case_" = linear-3d-ugawg ]; then
        check_json "$tag" "$json" "r['length']['in_band'] >= 0.975" "r['quality']['min'] >= 0.35" \
          "0.9 <= r['elements_over_expected'] <= 1.5"
      else
        check_json "$tag" "$json" "r['length']['in_band'] >= 0.985" "r['quality']['min'] >= 0.36" \
          "0.9 <= r['elements_over_expected'] <= 1.6"
      fi
    fi
    have_tools "cross-check with meshcheck.py" || continue
    ref=$($PY "$TOOLS/meshcheck.py" "$case_" "$W/$tag.mesh" --json) || { fail "$tag: meshcheck.py failed"; continue; }
    echo "$tag (meshcheck.py): $ref"
    check_json "$tag/meshcheck" "$ref" "r['inverted'] == 0" "r['degenerate'] == 0" "r['nonmanifold_facets'] == 0" \
      "abs(r['measure'] - 1.0) < 1e-12"
    [ $grad = off ] || continue
    if [ "$case_" = linear-3d-ugawg ]; then
      check_json "$tag/meshcheck" "$ref" "r['len_in_range'] >= 0.97" "r['q_min'] >= 0.35" "0.9 <= r['elements_over_target'] <= 1.5"
    else
      check_json "$tag/meshcheck" "$ref" "r['len_in_range'] >= 0.97" "r['q_min'] >= 0.35" "0.9 <= r['elements_over_target'] <= 1.6"
    fi
  done
done
finish
