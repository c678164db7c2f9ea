#!/usr/bin/env bash
# Issue 3 benchmark: the a priori loop (adapt to a known function) at equal element counts —
# uniform grid, Aniso (`aniso adapt --function`, 5 cycles from 20x20 and from 100x100) and
# FreeFEM/BAMG (`adaptmesh` with its own Hessian metric, bench/metric_2d.edp, 5 cycles, its `err`
# tuned until its count is within 5% of Aniso's). Errors of the P1 interpolant measured by
# `aniso error` (max over a dense lattice, L2 by quadrature) and by ../shared/tools/meshcheck.py;
# σmax = max over the triangles of (longest edge)/(height on it). Writes the "metric-2d" section
# of bench/RESULTS.md.
# Usage: bench/metric_2d.sh [ANISO]   (default build/bin/aniso)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
source "$here/lib.sh"  # meshcheck.py's columns only when ../shared/tools is there
command -v FreeFem++ >/dev/null || { echo "FreeFem++ not found (Debian package freefem++)"; exit 1; }
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
out=$W/table.md
F2='tanh(60*x)-tanh(60*(x-y)-30)'
CIRCLE='tanh(50*(sqrt((x-0.5)^2+(y-0.5)^2)-0.25))'
"$ANISO" generate square 20 -o "$W/s20.mesh" >/dev/null   # gen.py's grids
"$ANISO" generate square 100 -o "$W/s100.mesh" >/dev/null

# row TOOL FUNCTION CASE MESH SECONDS: one table row measured on MESH
row() {
  local tool=$1 fn=$2 case_=$3 mesh=$4 secs=$5
  "$ANISO" error "$mesh" --function "$fn" --json -v -1 >"$W/e.json"
  if [ -n "$TOOLS" ]; then $PY "$TOOLS/meshcheck.py" "$case_" "$mesh" --json >"$W/m.json"; else echo '{}' >"$W/m.json"; fi
  $PY - "$W/e.json" "$W/m.json" "$tool" "$secs" <<'PYEOF' >>"$out"
import json, sys
e, m = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
secs = "" if sys.argv[4] == "-" else "%.2f" % float(sys.argv[4])
g = lambda k: "%.2e" % m[k] if k in m else "—"  # no meshcheck.py: no cross-check
print("| %s | %d | %.2e | %s | %.2e | %s | %.3g | %s |" % (sys.argv[3], e["elements"], e["l2"], g("interp_err_l2"),
      e["max"], g("interp_err_max"), e["sigma_max"], secs))
PYEOF
}

# aniso_run START N FUNCTION OUT.mesh [OPTIONS...]: prints "elements seconds"
aniso_run() {
  local start=$1 n=$2 fn=$3 mesh=$4; shift 4
  "$ANISO" adapt "$W/$start.mesh" --function "$fn" --target "$n" -o "$mesh" --json -v -1 "$@" >"$W/a.json" 2>"$W/a.err" || [ $? -eq 1 ]
  $PY -c "import json; r=json.load(open('$W/a.json')); print(r['after']['elements'], r['seconds_total'])"
}

# hde_run START N FUNCTION OUT.mesh [OPTIONS...]: aniso hde (4 cycles); prints "elements seconds"
hde_run() {
  local start=$1 n=$2 fn=$3 mesh=$4; shift 4
  "$ANISO" hde "$W/$start.mesh" --function "$fn" --target "$n" -o "$mesh" --json -v -1 "$@" >"$W/h.json" 2>"$W/h.err" || [ $? -eq 1 ]
  $PY -c "import json; r=json.load(open('$W/h.json')); print(r['after']['elements'], r['seconds_total'])"
}

# bamg_run WHICH START TARGET OUT.mesh: tunes err until the count is within 5% of TARGET (at most 18
# runs; the closest run is kept); prints "elements seconds err runs"
bamg_run() {
  local which=$1 start=$2 target=$3 mesh=$4
  $PY - "$here/metric_2d.edp" "$which" "$W/$start.mesh" "$target" "$mesh" <<'PYEOF'
import math, re, subprocess, sys
edp, which, start, target, mesh = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5]
def run(err):
    o = subprocess.run(["FreeFem++", "-nw", "-v", "0", edp, which, repr(err), "5", start, mesh],
                       capture_output=True, text=True).stdout
    return int(re.search(r"ELEMENTS (\d+)", o).group(1)), float(re.search(r"SECONDS ([-.0-9e]+)", o).group(1))
# BAMG's count after 5 cycles is far from monotone in err (on f2: 2.4e-4 → 6957, 2.8e-4 → 1350,
# 3.4e-4 → 2414 triangles; two values of err equal to 15 digits gave 1109 and 1444), so: factor-3
# steps until the target is bracketed, then points inside the bracket of the closest samples below
# and above, keeping the closest run.
samples, err = [], 0.01
for k in range(18):
    n, s = run(err)
    print(f"  bamg err {err:.4g}: {n} triangles", file=sys.stderr)
    samples.append((n, s, err))
    if abs(n / target - 1) <= 0.05:
        break
    below = [x for x in samples if x[0] < target]
    above = [x for x in samples if x[0] > target]
    if below and above:
        lo = min(below, key=lambda x: target - x[0])
        hi = min(above, key=lambda x: x[0] - target)
        t = 0.5 + 0.3 * math.sin(2.4 * k)  # a fresh point of the bracket each time (no repeats)
        err = math.exp(t * math.log(lo[2]) + (1 - t) * math.log(hi[2]))
    else:
        err = err / 3 if n < target else err * 3
n, s, err = min(samples, key=lambda x: abs(math.log(x[0] / target)))
if samples[-1][2] != err:
    n, s = run(err)  # the mesh file holds the last run: run the best err again
print(n, s, err, len(samples))
PYEOF
}

{
  echo "Written by \`bench/metric_2d.sh\` on $(date -u +%Y-%m-%d): $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), Release build (\`-O3 -DNDEBUG\`), FreeFEM $(dpkg-query -W -f='${Version}' freefem++ 2>/dev/null || echo '?')."
  echo
  echo "A priori loop: adapt to a known function, 5 cycles of (metric from f at the current vertices; adapt), default options"
  echo "(Aniso: \`aniso adapt START --function F --target N\`: recovered Hessian + element sampling, L2-optimal metric, hgrad 1.5 (its default with --function);"
  echo "BAMG: \`adaptmesh(Th, f, err=ε)\` with its defaults, ε tuned until its count is within 5% of Aniso's from 20x20)."
  echo "L2 and max of f − Πf: \`aniso error\` (lattice of order 8 + refinement, degree-8 quadrature on 4 sub-triangles) and meshcheck.py (16 points per element)."
  echo "σmax = max over triangles of longest edge / height on it. Seconds: Aniso's whole command (5 cycles, read, write, per-cycle error);"
  echo "BAMG's CPU seconds of its 5 adaptmesh calls (FreeFEM \`clock()\`), excluding its err tuning runs."
  echo "BAMG's defaults include a gradation ratio 1.8 and a metric of the *relative* error |H|/max(cutoff, |f|) of f rescaled to [0, 1];"
  echo "on f2 its count after 5 cycles is neither monotone nor smooth in err (err = 3.7037037037037035e-4 gives 1109 triangles,"
  echo "3.703703703703702e-4 gives 1444), so the row keeps the closest of up to 18 tuning runs, which may miss the 5% window."
  echo "Aniso's default gradation with --function is 1.5 (1.3, MMG's, for metric adaptation); rows with BAMG's 1.8 are given too. HDE rows: \`aniso hde START --function F --target N\`"
  echo "(4 cycles; the lift's strength chosen so that the lifted area is 4 times the planar one, or fixed by \`--strength\`), no metric."
} >"$out"

for spec in "f2|$F2|tanh-2d|1" "circle front tanh(50(r − 0.25))|$CIRCLE|circle-2d|2"; do
  IFS='|' read -r title fn case_ which <<<"$spec"
  for n in 4000 16000; do
    {
      echo
      echo "### $title, N = $n"
      echo
      echo "| mesh | elements | L2 (aniso error) | L2 (meshcheck) | max (aniso error) | max (meshcheck) | σmax | seconds |"
      echo "|---|---|---|---|---|---|---|---|"
    } >>"$out"
    read -r na sa <<<"$(aniso_run s20 $n "$fn" "$W/a20.mesh")"
    read -r nb sb <<<"$(aniso_run s100 $n "$fn" "$W/a100.mesh")"
    k=$($PY -c "print(round(($na / 2) ** 0.5))")
    "$ANISO" generate square "$k" -o "$W/u.mesh" >/dev/null
    row "uniform ${k}x$k" "$fn" "$case_" "$W/u.mesh" -
    row "Aniso from 20x20" "$fn" "$case_" "$W/a20.mesh" "$sa"
    row "Aniso from 100x100" "$fn" "$case_" "$W/a100.mesh" "$sb"
    read -r ng sg <<<"$(aniso_run s20 $n "$fn" "$W/ag.mesh" --hgrad 1.8)"
    row "Aniso from 20x20, \`--hgrad 1.8\` (BAMG's default ratio)" "$fn" "$case_" "$W/ag.mesh" "$sg"
    read -r nl sl <<<"$(aniso_run s20 $n "$fn" "$W/al.mesh" --hgrad 1.8 --error-norm linf)"
    row "Aniso from 20x20, \`--hgrad 1.8 --error-norm linf\`" "$fn" "$case_" "$W/al.mesh" "$sl"
    read -r nh sh <<<"$(hde_run s20 $n "$fn" "$W/h20.mesh")"
    row "Aniso HDE from 20x20 (\`aniso hde --target $n\`, area ratio 4)" "$fn" "$case_" "$W/h20.mesh" "$sh"
    for s0 in 0.05 0.5; do
      read -r nh sh <<<"$(hde_run s20 $n "$fn" "$W/h20.mesh" --strength $s0)"
      row "Aniso HDE from 20x20, \`--strength $s0\`" "$fn" "$case_" "$W/h20.mesh" "$sh"
    done
    read -r nc sc ec rc <<<"$(bamg_run "$which" s20 "$na" "$W/b20.mesh")"
    row "BAMG from 20x20 (err $(printf %.3g "$ec"), $rc tuning runs)" "$fn" "$case_" "$W/b20.mesh" "$sc"
    read -r nd sd ed rd <<<"$(bamg_run "$which" s100 "$na" "$W/b100.mesh")"
    row "BAMG from 100x100 (err $(printf %.3g "$ed"), $rd tuning runs)" "$fn" "$case_" "$W/b100.mesh" "$sd"
  done
done

# the largest count of the acceptance test, Aniso only (its run time)
{
  echo
  echo "### Aniso at N = 64000 from 20x20 (the acceptance test's largest count)"
  echo
  echo "| function | elements | L2 (aniso error) | L2 (meshcheck) | max (aniso error) | max (meshcheck) | σmax | seconds |"
  echo "|---|---|---|---|---|---|---|---|"
} >>"$out"
for spec in "f2|$F2|tanh-2d" "circle front|$CIRCLE|circle-2d"; do
  IFS='|' read -r title fn case_ <<<"$spec"
  read -r na sa <<<"$(aniso_run s20 64000 "$fn" "$W/a64.mesh")"
  note=""; [ -s "$W/a.err" ] && note=" ($(sed 's/^aniso: //' "$W/a.err" | tr -d '\n'))"
  row "$title$note" "$fn" "$case_" "$W/a64.mesh" "$sa"
done
cat "$out"
$PY "$here/update_section.py" metric-2d "$out"
