#!/usr/bin/env bash
# Bad input: one line naming the file and line or entity and the problem, exit code 2, no output
# file, the input never modified.
source "$(dirname "$0")/lib.sh"
case_start linear-2d 3 "$W/good" || { echo "start mesh and metric failed"; exit 1; }

# bad_case NAME EXPECTED_TEXT: $W/NAME.mesh (+ $W/NAME.sol) must be refused
bad_case() {
  local name=$1 text=$2
  local sum_before; sum_before=$(md5sum "$W/$name".* | md5sum)
  rm -f "$W/o_$name.mesh" "$W/o_$name.sol"
  "$ANISO" adapt "$W/$name.mesh" --metric "$W/$name.sol" -o "$W/o_$name.mesh" >"$W/out" 2>"$W/err"
  local rc=$?
  [ $rc -eq 2 ] || { fail "$name: exit $rc, expected 2 ($(head -c 300 "$W/err"))"; return; }
  [ "$(wc -l <"$W/err")" -eq 1 ] || { fail "$name: expected one line, got: $(cat "$W/err")"; return; }
  grep -q "$name" "$W/err" || { fail "$name: message does not name the file: $(cat "$W/err")"; return; }
  grep -qi -e "$text" "$W/err" || { fail "$name: message lacks '$text': $(cat "$W/err")"; return; }
  ls "$W" | grep -q "o_$name" && { fail "$name: output written"; return; }
  ls -a "$W" | grep -q "\.tmp" && { fail "$name: temporary left behind"; return; }
  [ "$(md5sum "$W/$name".* | md5sum)" = "$sum_before" ] || { fail "$name: input modified"; return; }
  pass "$name: $(cat "$W/err")"
}
# mk NAME: copy the good mesh and metric under NAME, then edit with the given sed script on the mesh
mk() { cp "$W/good.mesh" "$W/$1.mesh"; cp "$W/good.sol" "$W/$1.sol"; }

mk missing_file; rm "$W/missing_file.mesh"; touch "$W/missing_file.mesh.keep"
"$ANISO" adapt "$W/missing_file.mesh" -o "$W/o.mesh" >"$W/out" 2>"$W/err"; rc=$?
[ $rc -eq 2 ] && grep -q "missing_file" "$W/err" && [ ! -e "$W/o.mesh" ] && pass "missing file: $(cat "$W/err")" || fail "missing file ($rc): $(cat "$W/err")"

mk truncated; head -c 300 "$W/good.mesh" >"$W/truncated.mesh"; bad_case truncated ":[0-9][0-9]*:"
mk wrong_count
awk 'BEGIN{t=0} /^Triangles/{t=1;print;next} t==1{print 99;t=2;next} {print}' "$W/good.mesh" >"$W/wrong_count.mesh"
bad_case wrong_count ":[0-9][0-9]*:"
mk garbled_keyword; sed -i 's/^Triangles/Tri@ngles/' "$W/garbled_keyword.mesh"; bad_case garbled_keyword "Tri@ngles"
mk index_range
awk 'BEGIN{t=0} /^Triangles/{t=1;print;next} t==1{print;t=2;next} t==2{$1=999;t=3} {print}' "$W/good.mesh" >"$W/index_range.mesh"
bad_case index_range "range"
mk nan_coordinate
awk 'BEGIN{v=0} /^Vertices/{v=1;print;next} v==1{print;v=2;next} v==2{$1="nan";v=3} {print}' "$W/good.mesh" >"$W/nan_coordinate.mesh"
bad_case nan_coordinate "finite"
mk inverted
awk 'BEGIN{t=0} /^Triangles/{t=1;print;next} t==1{print;t=2;next} t==2{x=$2;$2=$3;$3=x;t=3} {print}' "$W/good.mesh" >"$W/inverted.mesh"
bad_case inverted "inverted"
mk degenerate
# vertex 2 (a neighbour of vertex 1 along the bottom) moved onto vertex 1: zero-area triangles
awk 'BEGIN{v=0} /^Vertices/{v=1;print;next} v==1{print;v=2;next} v==2{print;v=3;next} v==3{$2="0";v=4} {print}' "$W/good.mesh" >"$W/degenerate.mesh"
bad_case degenerate "degenerate\|zero"
mk nonmanifold
# a third triangle on the first triangle's first edge
awk 'BEGIN{t=0} /^Triangles/{t=1;print;next} t==1{n=$1+1;print n;t=2;next} t==2{print; print $1, $2, 16, 0; t=3; next} {print}' "$W/good.mesh" >"$W/nonmanifold.mesh"
bad_case nonmanifold "manifold"
mk metric_count
awk 'BEGIN{s=0} /^SolAtVertices/{s=1;print;next} s==1{print $1-1;s=2;next} {print}' "$W/good.sol" | sed '$d' | sed '$d' >"$W/metric_count.sol"; echo "End" >>"$W/metric_count.sol"
bad_case metric_count "vert"
mk not_spd
awk 'BEGIN{s=0} /^SolAtVertices/{s=1;print;next} s==1{print;s=2;next} s==2{print;s=3;next} s==3{print "1 0 -1";s=4;next} {print}' "$W/good.sol" >"$W/not_spd.sol"
bad_case not_spd "positive definite"
mk not_finite
awk 'BEGIN{s=0} /^SolAtVertices/{s=1;print;next} s==1{print;s=2;next} s==2{print;s=3;next} s==3{print "inf 0 1";s=4;next} {print}' "$W/good.sol" >"$W/not_finite.sol"
bad_case not_finite "finite"
finish
