#!/usr/bin/env bash
# MMG command lines (mmg2d_O3, mmg3d_O3, mmgs_O3 5.x, from their -h and documentation) after
# `aniso adapt`: each one runs (exit 0, or 1 when targets are not met, with the output written)
# or is refused by name with exit 2 and nothing written. None may print the help and exit 0.
source "$(dirname "$0")/lib.sh"
"$ANISO" generate square 10 -o "$W/sq.mesh" >/dev/null || { echo "generate square failed"; exit 1; }
"$ANISO" generate cube 3 -o "$W/cube.mesh" >/dev/null || { echo "generate cube failed"; exit 1; }
"$ANISO" metric "$W/sq.mesh" --sizes 0.2 0.05 --angle 30 -o "$W/sq_met.sol" >/dev/null 2>&1 || fail "metric for the square"
N=0
# runs LABEL ARGS...: accepted; writes $W/o.mesh
runs() {
  local what=$1; shift; N=$((N + 1)); rm -f "$W/o.mesh"
  "$ANISO" adapt "$@" >"$W/out" 2>"$W/err"
  local rc=$?
  if [ $rc -gt 1 ]; then fail "$what: exit $rc: $(head -c 300 "$W/err")"; return 1; fi
  if grep -q "^Usage:" "$W/out"; then fail "$what: printed the help"; return 1; fi
  [ -s "$W/o.mesh" ] || { fail "$what: no output written"; return 1; }
  pass "$what (exit $rc)"
}
# refused LABEL OPTION ARGS...: exit 2 naming OPTION, nothing written
refused() {
  local what=$1 opt=$2; shift 2; N=$((N + 1)); rm -f "$W/o.mesh" "$W/o.sol"
  "$ANISO" adapt "$@" >"$W/out" 2>"$W/err"
  local rc=$?
  if [ $rc -ne 2 ]; then fail "$what: exit $rc, expected 2"; return 1; fi
  grep -q -- "$opt" "$W/err" || { fail "$what: the error does not name $opt: $(head -c 300 "$W/err")"; return 1; }
  [ -e "$W/o.mesh" ] && { fail "$what: wrote an output"; return 1; }
  pass "$what: $(head -c 160 "$W/err")"
}
S=$W/sq.mesh C=$W/cube.mesh O=$W/o.mesh
runs "mmg2d -in -out -hmax" -in "$S" -out "$O" -hmax 0.1
runs "mmg2d -hsiz" "$S" -hsiz 0.05 -out "$O"
runs "mmg2d -sol -hgrad" -in "$S" -sol "$W/sq_met.sol" -hgrad 1.3 -out "$O"
runs "mmg2d -met -hgrad -1" "$S" -met "$W/sq_met.sol" -hgrad -1 -out "$O"
runs "mmg2d -hausd -hmax" "$S" -hausd 0.001 -hmax 0.05 -out "$O"
runs "mmg2d -optim" "$S" -optim -out "$O"
runs "mmg2d -optim -hmin -hmax" "$S" -optim -hmin 0.01 -hmax 0.2 -out "$O"
runs "mmg2d -noinsert -noswap" "$S" -noinsert -noswap -hmax 0.1 -out "$O"
runs "mmg2d -nomove" "$S" -nomove -hmax 0.1 -out "$O"
runs "mmg2d -nosurf" "$S" -nosurf -hmax 0.05 -out "$O"
runs "mmg2d -ar -v" "$S" -ar 30 -v 5 -hmax 0.1 -out "$O"
runs "mmg2d -nr -v -1" "$S" -nr -v -1 -hmax 0.1 -out "$O"
runs "mmg2d -d" "$S" -d -hmax 0.2 -out "$O"
runs "mmg2d -A -nofem" "$S" -A -nofem -hmax 0.1 -out "$O"
runs "mmg2d -opnbdy" "$S" -opnbdy -hmax 0.1 -out "$O"
runs "mmg2d -hsiz -hgrad -1" "$S" -hsiz 0.1 -hgrad -1 -out "$O"
runs "mmg3d -in -out -hmax -hgrad" -in "$C" -out "$O" -hmax 0.25 -hgrad 1.5
runs "mmg3d -ar -hausd" "$C" -ar 60 -hausd 0.01 -hmax 0.3 -out "$O"
runs "mmg3d -nr" "$C" -nr -hmax 0.3 -out "$O"
runs "mmg3d -hsiz -v -1" "$C" -hsiz 0.3 -v -1 -out "$O"
runs "mmg3d -octree" "$C" -octree 64 -hmax 0.3 -out "$O"
runs "mmg3d -nosurf" "$C" -nosurf -hmax 0.2 -out "$O"
runs "mmg3d -noinsert -noswap -nomove" "$C" -noinsert -noswap -nomove -out "$O" -hmax 0.3
runs "mmg3d -optim" "$C" -optim -out "$O"
refused "mmg2d -ls" -ls "$S" -ls 0 -sol "$W/sq_met.sol" -out "$O"
refused "mmg2d -ls without a value" -ls "$S" -ls -out "$O"
refused "mmg2d -lag" -lag "$S" -lag 1 -out "$O"
refused "mmg2d -3dMedit" -3dMedit "$S" -3dMedit 2 -out "$O"
refused "mmg2d -msh" -msh "$S" -msh 1 -out "$O"
runs "mmg3d -m" "$C" -m 1000 -hmax 0.3 -out "$O"
refused "mmg3d -m 1 (MB) with a metric needing gigabytes" "max-elements" "$C" -m 1 -hmax 0.005 -out "$O"
refused "mmg3d -rn 0" -rn "$C" -rn 0 -out "$O"
refused "mmg3d -lssurf" -lssurf "$C" -lssurf -out "$O"
refused "mmg3d -rmc" -rmc "$C" -rmc 1e-3 -out "$O"
refused "mmg3d -optimLES" -optimLES "$C" -optimLES -out "$O"
refused "mmg3d -default" -default "$C" -default -out "$O"
refused "mmg3d -nsd" -nsd "$C" -nsd 2 -out "$O"
refused "mmg3d -hgradreq" -hgradreq "$C" -hgradreq 2 -out "$O"
refused "mmgs -nreg" -nreg "$C" -nreg -out "$O"
refused "mmgs -xreg" -xreg "$C" -xreg -out "$O"
refused "a misspelt option" -hmx "$S" -hmx 0.1 -out "$O"
refused "-hsiz with a metric" hsiz "$S" -hsiz 0.1 -sol "$W/sq_met.sol" -out "$O"
refused "-hmax 0" hmax "$S" -hmax 0 -out "$O"
refused "-hmax 1e-9: more than --max-elements, refused before any work" max-elements "$S" -hmax 1e-9 -out "$O"
echo "$N MMG command lines"
[ "$N" -ge 30 ] || fail "fewer than 30 command lines"

# -val: the defaults, exit 0, with or without a mesh
expect_rc 0 "-val" "$ANISO" adapt -val && grep -q -- "--hgrad 1.3" "$W/out" && pass "-val prints the defaults" || fail "-val: $(head -c 200 "$W/out")"
# what the options do
count() { awk -v s="$2" '$1 == s {getline; print $1; exit}' "$1"; }
"$ANISO" adapt "$S" -nosurf -hmax 0.05 -out "$O" -v -1 >/dev/null 2>&1
[ "$(count "$O" Edges)" = "$(count "$S" Edges)" ] && ! grep -q Required "$O" && [ "$(count "$O" Corners)" = "$(count "$S" Corners)" ] \
  && pass "-nosurf keeps the 40 boundary edges, none marked required, the corners the input's" \
  || fail "-nosurf: $(count "$O" Edges) boundary edges (input $(count "$S" Edges))"
"$ANISO" adapt "$S" -noinsert -hmax 0.05 -out "$O" -v -1 >/dev/null 2>&1
[ "$(count "$O" Vertices)" = "$(count "$S" Vertices)" ] && pass "-noinsert keeps the vertex count" || fail "-noinsert: $(count "$O" Vertices) vertices"
"$ANISO" adapt "$S" -hsiz 0.05 -out "$O" --json -v -1 >"$W/j" 2>/dev/null
$PY -c "import json; d=json.load(open('$W/j')); assert d['after']['length']['in_band'] > 0.9 and 'hsiz' in d['metric']['source'], d['metric']" \
  && pass "-hsiz: a unit mesh of size 0.05, the source named" || fail "-hsiz: $(head -c 300 "$W/j")"
finish
