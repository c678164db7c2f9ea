#!/usr/bin/env bash
# Issue 6 benchmark: the UGAWG cube cases of ../shared/BENCHMARKS.md through `aniso adapt`, with
# the reference protocol (10x10x10 Kuhn start, 5 cycles of adapt + re-sample the analytic metric
# at the new vertices), gradation off (as the reference figures) and default (hgrad 1.3); plus
# the 8x larger linear-3d-x2 (20^3 start, 3 cycles) for the scaling. Measured by the independent
# checker ../shared/tools/meshcheck.py on the last mesh; wall and user seconds and peak memory by
# /usr/bin/time per cycle (the aniso process alone: read, adapt, write). Writes the "adapt-3d"
# section of bench/RESULTS.md.
# Usage: bench/adapt_3d.sh [ANISO]   (default build/bin/aniso)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
source "$here/lib.sh"
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
out=$W/table.md

field() { $PY -c "import json,sys; r=json.loads(sys.argv[1]); print($2)" "$1"; }
build_type=$(grep -m1 '^CMAKE_BUILD_TYPE' "$(dirname "$(dirname "$ANISO")")/CMakeCache.txt" 2>/dev/null | cut -d= -f2 || true)

{
  echo "Written by \`bench/adapt_3d.sh\` on $(date -u +%Y-%m-%d), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), ${build_type:-unknown} build, load average at start $(cut -d' ' -f1 /proc/loadavg)."
  echo
  echo "### Reference protocol: 10x10x10 Kuhn start, 5 cycles (adapt; re-sample the analytic metric); measured by $CHECKER"
  echo
  echo "s per cycle: wall seconds of one \`aniso adapt\` run (read, adapt, write), mean of the cycles (first cycle in brackets);"
  echo "tets/s: output tetrahedra per wall second, over all cycles; bytes/tet: peak resident memory / largest output."
  echo
  echo "| case | gradation | tool | elements | n/target | in band | q_min | q_mean | s per cycle | tets/s | peak MB | bytes/tet |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
} >"$out"

run_case() {  # run_case CASE N CYCLES GRAD
  local case_=$1 n=$2 cycles=$3 grad=$4
  local extra=(); [ "$grad" = off ] && extra=(--hgrad -1)
  bench_gen "$case_" "$n" "$W/cur"
  local walls=() tets=0 wall_sum=0 peak=0 maxn=0
  for i in $(seq 1 "$cycles"); do
    /usr/bin/time -f "%e %U %M" -o "$W/time" "$ANISO" adapt "$W/cur.mesh" --metric "$W/cur.sol" -o "$W/next.mesh" \
      "${extra[@]}" -v -1 >"$W/log" 2>&1 || [ $? -eq 1 ] || { echo "$case_ cycle $i failed: $(tail -2 "$W/log")" >&2; return 1; }
    read -r wall user kb <"$W/time"
    mv "$W/next.mesh" "$W/cur.mesh"
    local nt; nt=$(awk '/^Tetrahedra/ {getline; print; exit}' "$W/cur.mesh")
    walls+=("$wall")
    wall_sum=$(echo "$wall_sum + $wall" | bc)
    tets=$((tets + nt))
    [ "$kb" -gt "$peak" ] && peak=$kb
    [ "$nt" -gt "$maxn" ] && maxn=$nt
    echo "  $case_ ($grad) cycle $i: $wall s wall, $user s user, $nt tetrahedra, $((kb / 1024)) MB" >&2
    bench_resample "$case_" "$W/cur.mesh" "$W/cur.sol"
  done
  local json; json=$(bench_check "$case_" "$W/cur.mesh")
  local spc; spc=$(awk -v s="$wall_sum" -v c="$cycles" 'BEGIN{printf "%.2f", s/c}')
  echo "| $case_ ($n^3, $cycles cycles) | $grad | aniso | $(field "$json" "r['elements']") | $(field "$json" "'%.2f' % r['elements_over_target']") | $(field "$json" "'%.2f%%' % (100*r['len_in_range'])") | $(field "$json" "'%.3f' % r['q_min']") | $(field "$json" "'%.3f' % r['q_mean']") | $spc (${walls[0]}) | $(awk -v n="$tets" -v s="$wall_sum" 'BEGIN{printf "%.0f", n/s}') | $((peak / 1024)) | $(awk -v b="$peak" -v n="$maxn" 'BEGIN{printf "%.0f", 1024*b/n}') |" >>"$out"
}

for case_ in linear-3d-ugawg polar1-3d; do
  for grad in off default; do
    run_case "$case_" 10 5 "$grad"
  done
  if [ "$case_" = linear-3d-ugawg ]; then
    echo "| linear-3d-ugawg | off | MMG3D 5.8 (reference figures) | 49k | 1.25 | 94.7% | 0.44 | 0.86 | ≈4 | ≈12k | | |" >>"$out"
    echo "| linear-3d-ugawg | default | MMG3D 5.8 (reference) | 49k | 1.25 | 93.9% | ≈0 | 0.85 | ≈4 | ≈12k | | |" >>"$out"
    echo "| linear-3d-ugawg | its own | refine 3.0 (reference) | 49k | 1.25 | 99.5% | 0.42 | 0.90 | ≈5 | ≈10k | | |" >>"$out"
  else
    echo "| polar1-3d | off | MMG3D 5.8 (reference figures) | 51k | ≈1.8 | 83% | 0.08 | 0.73 | ≈6.6 | ≈8k | | |" >>"$out"
    echo "| polar1-3d | default | MMG3D 5.8 (reference) | 60k | ≈1.9 | 83% | 0.17 | 0.72 | ≈6.6 | ≈9k | | |" >>"$out"
    echo "| polar1-3d | its own | refine 3.0 (reference) | 63k | ≈1.95 | 84% | 0.20 | 0.74 | ≈120 | ≈0.5k | | |" >>"$out"
  fi
done
run_case linear-3d-x2 20 3 off

cat >>"$out" <<'EOF2'

The reference rows are the figures of ../shared/BENCHMARKS.md (same machine type, same protocol),
not runs of this script; their tets/s are elements / s per cycle. Published for cube/linear
(UGAWG 2016): Feflo.a 98.3% in band, q_min 0.49.

With the default gradation (hgrad 1.3) the metric is first graded on the input mesh
(src/metric/gradation.cpp) and the measure is still the ungraded analytic field, so the
conformity figures of those rows measure the mesh against a field it was not asked to follow.
EOF2
cat "$out"
$PY "$here/update_section.py" adapt-3d "$out"
