#!/usr/bin/env bash
# Issue 2 benchmark: Aniso and BAMG (ffbamg, Debian freefem++) on the same inputs and metrics,
# in one run; writes the "adapt-2d" section of bench/RESULTS.md.
#   1. the reference protocol (20x20 start, 5 cycles of adapt + re-sample), linear-2d and
#      rotated-2d, gradation off as in ../shared/BENCHMARKS.md;
#   2. one pass on linear-2d-x10 (every size / 10, ~107k triangles) from a 60x60 grid: wall time
#      end to end (read, adapt, write; median of 3), peak memory, conformity.
# Usage: bench/adapt_2d.sh [ANISO]   (default build/bin/aniso)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
export ANISO
source "$here/lib.sh"
command -v ffbamg >/dev/null || { echo "installing freefem++ (for ffbamg)"; apt-get install -y freefem++ >/dev/null; }
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
out=$W/table.md

field() { $PY -c "import json,sys; r=json.loads(sys.argv[1]); print($2)" "$1"; }

{
  echo "Written by \`bench/adapt_2d.sh\` on $(date -u +%Y-%m-%d), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), Release build, $(ffbamg 2>&1 | head -0; echo "BAMG = ffbamg of freefem++ $(dpkg-query -W -f='${Version}' freefem++)")."
  echo
  echo "### Reference protocol: 20x20 start, 5 cycles (adapt; re-sample the analytic metric), gradation off; measured by $CHECKER"
  echo
  echo "| case | tool | elements | n/target | in band | q_min | q_mean | s per cycle |"
  echo "|---|---|---|---|---|---|---|---|"
} >"$out"

for case_ in linear-2d rotated-2d; do
  for tool in aniso bamg; do
    if [ $tool = aniso ]; then cmd=("$ANISO"); else cmd=("$here/bamg_adapt.sh"); fi
    json=$(bench_protocol "$case_" 20 5 "${cmd[@]}" --hgrad -1 2>"$W/log")
    spc=$(grep -o 'cycle [0-9]*: [.0-9]* s' "$W/log" | awk '{s+=$3; n++} END {printf "%.3f", s/n}')
    echo "| $case_ | $tool | $(field "$json" "r['elements']") | $(field "$json" "'%.2f' % r['elements_over_target']") | $(field "$json" "'%.2f%%' % (100*r['len_in_range'])") | $(field "$json" "'%.3f' % r['q_min']") | $(field "$json" "'%.3f' % r['q_mean']") | $spc |" >>"$out"
  done
done
cat >>"$out" <<'EOF2'
| linear-2d | MMG2D 5.8 (reference figures of ../shared/BENCHMARKS.md) | 1.0k | | 95.4% | 0.57 | 0.94 | 0.05 |
| linear-2d | refine 3.0 (reference) | 1.2k | | 100% | 0.80 | 0.98 | 0.4 |

On rotated-2d the square's two acute corners measure 13.1° in the metric, which caps any mesh's
q_min at 0.383 (see tests/adapt/acceptance_test.cpp).
EOF2

# --- one pass, 60x60 start, linear-2d-x10 -----------------------------------------------------
bench_gen linear-2d-x10 60 "$W/x10"
{
  echo
  echo "### One pass: linear-2d-x10 (every size / 10) from a 60x60 grid, gradation off"
  echo
  echo "| tool | elements | in band | q_min | q_mean | wall s (median of 3, read+adapt+write) | elements/s | peak MB |"
  echo "|---|---|---|---|---|---|---|---|"
} >>"$out"
run_pass() {  # NAME CMD...
  local name=$1; shift
  local times=()
  for rep in 1 2 3; do
    /usr/bin/time -f "%e %M" -o "$W/time" "$@" >/dev/null 2>"$W/log" || { echo "$name failed: $(tail -2 "$W/log")" >&2; return 1; }
    times+=("$(cat "$W/time")")
  done
  local med; med=$(printf '%s\n' "${times[@]}" | sort -n | sed -n 2p)
  local secs=${med% *} kb=${med#* }
  json=$(bench_check linear-2d-x10 "$W/pass.mesh")
  local n; n=$(field "$json" "r['elements']")
  echo "| $name | $n | $(field "$json" "'%.2f%%' % (100*r['len_in_range'])") | $(field "$json" "'%.3f' % r['q_min']") | $(field "$json" "'%.3f' % r['q_mean']") | $secs | $(awk -v n="$n" -v s="$secs" 'BEGIN{printf "%.0f", n/s}') | $((kb / 1024)) |" >>"$out"
}
run_pass "aniso (default: log-Euclidean interpolation)" "$ANISO" adapt "$W/x10.mesh" --metric "$W/x10.sol" -o "$W/pass.mesh" --hgrad -1 -v -1
run_pass "aniso --interp size" "$ANISO" adapt "$W/x10.mesh" --metric "$W/x10.sol" -o "$W/pass.mesh" --hgrad -1 --interp size -v -1
run_pass "bamg" "$here/bamg_adapt.sh" adapt "$W/x10.mesh" --metric "$W/x10.sol" -o "$W/pass.mesh"
cat >>"$out" <<'EOF2'
| MMG2D 5.8 (reference figures of ../shared/BENCHMARKS.md) | 114k | 98.9% | 0.29 | 0.94 | 3–5 | 25–35k | |

The input metric is known only at the 60x60 grid's vertices: between them Aniso interpolates it
log-Euclidean by default (geometric in sizes) or, with `--interp size`, linearly in sizes. This
field's sizes grow linearly away from the layer, so the size rule reproduces it and the default
underestimates sizes in the background cells next to the layer (edges come out short there).
EOF2
cat "$out"
$PY "$here/update_section.py" adapt-2d "$out"
