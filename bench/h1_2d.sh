#!/usr/bin/env bash
# Issue 15 (part 5) benchmark: the gradient-error metric against the L2 metric in the H1
# semi-norm. `aniso adapt s20.mesh --function F --target N --error-norm l2|h1` (5 cycles, default
# options) on the four functions of the function bench at N = 4000, 16000, 64000; `aniso error`
# gives the count, the H1 semi-norm ‖∇(f − Πf)‖ and the L2 error of each mesh; the slopes are
# log-log between consecutive rows (realised counts). Writes the "h1-2d" section of
# bench/RESULTS.md. tests/acceptance/h1_metric_2d.sh checks the 4000 and 16000 rows.
# Usage: bench/h1_2d.sh [ANISO]   (default build/bin/aniso)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
PY=/usr/bin/python3
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
"$ANISO" generate square 20 -o "$W/s20.mesh" >/dev/null
names=("f2" "circle front" "wave front" "corner r^(2/3)")
fns=('tanh(60*x)-tanh(60*(x-y)-30)' 'tanh(50*(sqrt((x-0.5)^2+(y-0.5)^2)-0.25))'
     'tanh(40*(y-0.5-0.2*sin(2*pi*x)))' '(x^2+y^2)^(1/3)')
: >"$W/rows"
for i in "${!names[@]}"; do
  for n in 4000 16000 64000; do
    for norm in l2 h1; do
      start=$(date +%s.%N)
      "$ANISO" adapt "$W/s20.mesh" --function "${fns[i]}" --target $n --error-norm $norm -o "$W/o.mesh" -v -1 2>/dev/null || [ $? -eq 1 ]
      secs=$($PY -c "print($(date +%s.%N) - $start)")
      "$ANISO" error "$W/o.mesh" --function "${fns[i]}" --json -v -1 >"$W/e.json"
      $PY -c "import json; r=json.load(open('$W/e.json')); print('${names[i]}|$n|$norm|%d|%.6g|%.6g|%.1f' % (r['elements'], r['h1_semi'], r['l2'], $secs))" >>"$W/rows"
    done
  done
done
$PY - "$W/rows" >"$W/section.md" <<'EOF'
import math, sys, subprocess, datetime
rows = [l.rstrip("\n").split("|") for l in open(sys.argv[1])]
cpu = subprocess.run(["sh", "-c", "grep -m1 'model name' /proc/cpuinfo | cut -d: -f2"], capture_output=True, text=True).stdout.strip()
print("## H1 metric (issue 15): `--error-norm h1` against the L2 metric in the H1 semi-norm")
print()
print(f"`bench/h1_2d.sh` on {datetime.date.today()}, Release build, 2 cores ({cpu}). `aniso adapt s20.mesh --function F --target N")
print("--error-norm l2|h1` (5 cycles from the 20x20 grid, default options); errors by `aniso error`. Slope: log-log between")
print("this row and the previous N of the same metric (realised counts). Same N asked for both metrics.")
print()
print("| function | N | metric | triangles | H1 semi | L2 | H1 slope | seconds |")
print("|---|---|---|---|---|---|---|---|")
prev = {}
for f, n, norm, el, h1, l2, s in rows:
    el, h1 = int(el), float(h1)
    key = (f, norm)
    slope = "" if key not in prev else "%.3f" % (math.log(h1 / prev[key][1]) / math.log(el / prev[key][0]))
    prev[key] = (el, h1)
    print(f"| {f} | {n} | {norm} | {el} | {h1:.4g} | {float(l2):.3g} | {slope} | {s} |")
print()
print("The h1 metric keeps |H|'s shape (aspect √(λ₂/λ₁)) and weights the density by tr|H| (src/metric/hessian_metric.hpp);")
print("the H² form it replaced (aspect λ₂/λ₁) measured 0.82 on the circle front at 4000 and 0.74 on the wave front, above the")
print("L2 metric's 0.60 and 0.42. f2's layers are straight: its elements grow to hmax along them and its error is one-dimensional,")
print("hence its faster rate (the L2 error of the L2 metric falls like N⁻² there for the same reason).")
EOF
cat "$W/section.md"
$PY "$here/update_section.py" h1-2d "$W/section.md"
