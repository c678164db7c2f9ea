#!/usr/bin/env bash
# Functions on tetrahedra (issue 14, first part), writing the "function-3d" section of
# bench/RESULTS.md: the HDE talk's f = tanh(10(sin 2πx cos 2πy + sin 2πy cos 2πz + sin 2πz cos 2πx))
# and a spherical layer, from `aniso generate cube 10`, by the a priori loop (`adapt --function`,
# exact Hessians, 5 cycles) and by HDE in R7 (`hde`, 3 cycles), against the uniform Kuhn cube of
# about the same count; L2 of the P1 interpolant by `aniso error` (the tetrahedral rule).
# Usage: bench/function_3d.sh [ANISO]
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
ANISO=${1:-$root/build/bin/aniso}
PY=/usr/bin/python3
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
"$ANISO" generate cube 10 -o "$W/c10.mesh" >/dev/null
l2() { "$ANISO" error "$1" --function "$2" --json -v -1 | $PY -c "import json,sys; j=json.load(sys.stdin); print('%d | %.3g' % (j['elements'], j['l2']))"; }
timed() {  # timed CMD...: seconds, and the exit code in brackets when not 0
  local t0 t1 rc; t0=$(date +%s.%N); "$@" -v -1 >/dev/null 2>&1; rc=$?; t1=$(date +%s.%N)
  printf "%.1f%s" "$(echo "$t1 - $t0" | bc -l)" "$([ $rc -ne 0 ] && echo " (exit $rc)")"
}
out=$W/section.md
{
  echo "## Functions on tetrahedra (issue 14): the a priori loop and HDE in R7"
  echo
  echo "\`bench/function_3d.sh\` on $(date +%F), Release build, 2 cores (AMD EPYC). Start: \`aniso generate cube 10\`"
  echo "(6000 tetrahedra). L2 of the P1 interpolant by \`aniso error\`. Exit 1: written, targets not met"
  echo "(the engine's passes did not settle, or under 95% of the edges in band)."
  echo
  echo "| function | method | tetrahedra | L2 | s |"
  echo "|---|---|---|---|---|"
  for spec in "talk|tanh(10*(sin(2*pi*x)*cos(2*pi*y)+sin(2*pi*y)*cos(2*pi*z)+sin(2*pi*z)*cos(2*pi*x)))|44000|20" \
              "sphere layer|tanh(20*(sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.3))|20000|15"; do
    IFS='|' read -r name f n u <<<"$spec"
    "$ANISO" generate cube "$u" -o "$W/u.mesh" >/dev/null
    echo "| $name | uniform ${u}³ | $(l2 "$W/u.mesh" "$f") | |"
    s=$(timed "$ANISO" adapt "$W/c10.mesh" --function "$f" --target "$n" -o "$W/a.mesh")
    echo "| $name | adapt --function, N $n | $(l2 "$W/a.mesh" "$f") | $s |"
    s=$(timed "$ANISO" hde "$W/c10.mesh" --function "$f" --target "$n" --cycles 3 -o "$W/h.mesh")
    echo "| $name | hde (R7), N $n | $(l2 "$W/h.mesh" "$f") | $s |"
  done
  echo
  echo "For reference (the issue's figures, not run here: no MMG in Debian): MMG 5.8, 5 cycles of"
  echo "adapt + re-sample of the exact max-norm metric from a 20³ cube, 63,127 tetrahedra, L2 3.8e-2, 98 s."
} >"$out"
cat "$out"
$PY "$here/update_section.py" function-3d "$out"
