#!/usr/bin/env bash
# Bad input to aniso metric / adapt --function / error: exit code 2, one line naming the option or
# file and the problem, no output written. A Hessian that is zero everywhere is not an error: it
# gives the hmax metric and mesh, finite, with the unmet target reported (exit 1).
source "$(dirname "$0")/lib.sh"
"$ANISO" generate square 8 -o "$W/s.mesh" >/dev/null || { echo "aniso generate failed"; exit 1; }
cp "$W/s.mesh" "$W/s.mesh.orig"

# refused TEXT CMD...: exit 2, one line on stderr containing TEXT, no $W/o.* left behind
refused() {
  local text=$1; shift
  rm -f "$W"/o.*
  "$@" >"$W/out" 2>"$W/err"
  local rc=$?
  local what="$*"; what=${what#"$ANISO "}
  [ $rc -eq 2 ] || { fail "$what: exit $rc, expected 2 ($(head -c 300 "$W/err"))"; return; }
  [ "$(wc -l <"$W/err")" -eq 1 ] || { fail "$what: expected one line, got: $(cat "$W/err")"; return; }
  grep -qF -e "$text" "$W/err" || { fail "$what: message lacks '$text': $(cat "$W/err")"; return; }
  ls "$W" | grep -q "^o\." && { fail "$what: output written"; return; }
  pass "$what: $(cat "$W/err")"
}

for cmd in "metric -o $W/o.sol --target 100" "adapt -o $W/o.mesh --target 100" "error"; do
  set -- $cmd
  sub=$1; shift
  # syntax error: the message shows the expression and the position
  refused "position 8 in 'x + (y*'" "$ANISO" $sub "$W/s.mesh" "$@" --function 'x + (y*'
  refused "unknown variable 'q'" "$ANISO" $sub "$W/s.mesh" "$@" --function 'x + q*y'
  refused "unknown function 'foo'" "$ANISO" $sub "$W/s.mesh" "$@" --function 'foo(x)'
  # not finite at a vertex (x = 0.5 is a grid line of the 8x8 mesh)
  refused "not finite" "$ANISO" $sub "$W/s.mesh" "$@" --function '1/(x-0.5)'
done

for sub in "metric -o $W/o.sol" "adapt -o $W/o.mesh"; do
  set -- $sub
  c=$1; shift
  refused "--target" "$ANISO" $c "$W/s.mesh" "$@" --function 'x*y' --target 0
  refused "--target" "$ANISO" $c "$W/s.mesh" "$@" --function 'x*y' --target -5
  refused "--norm" "$ANISO" $c "$W/s.mesh" "$@" --function 'x*y' --target 100 --norm 0
  refused "--norm" "$ANISO" $c "$W/s.mesh" "$@" --function 'x*y' --target 100 --norm -2
  refused "--target" "$ANISO" $c "$W/s.mesh" "$@" --function 'x*y'
done
refused "--err" "$ANISO" metric "$W/s.mesh" -o "$W/o.sol" --function 'x*y' --err -1
refused "--cycles" "$ANISO" adapt "$W/s.mesh" -o "$W/o.mesh" --function 'x*y' --target 100 --cycles 0
refused "--metric or --function" "$ANISO" adapt "$W/s.mesh" -o "$W/o.mesh" --function 'x*y' --target 100 --metric "$W/s.mesh"

# NaN in a field: names the file and the vertex
$PY - "$W/s.mesh" "$W/nan.sol" <<'PYEOF'
import sys
t = open(sys.argv[1]).read().split()
n = int(t[t.index("Vertices") + 1])
with open(sys.argv[2], "w") as fh:
    fh.write(f"MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n{n}\n1 1\n")
    for k in range(n):
        fh.write("nan\n" if k == 6 else f"{k * 0.1}\n")
    fh.write("End\n")
PYEOF
refused "nan.sol" "$ANISO" metric "$W/s.mesh" --field "$W/nan.sol" --target 100 -o "$W/o.sol"
grep -q "entry 7\|vertex 7" "$W/err" && pass "NaN field: names vertex 7" || fail "NaN field message: $(cat "$W/err")"
refused "nan.sol" "$ANISO" metric "$W/s.mesh" --interface "$W/nan.sol" --layers 2 --width 0.1 -o "$W/o.sol"

# A Hessian zero everywhere: the hmax metric (finite), and with a target the count is reported unmet.
expect_rc 0 "zero Hessian with --err: hmax metric" "$ANISO" metric "$W/s.mesh" --function '2*x - y + 1' --err 1e-3 --hmax 0.2 -o "$W/z.sol"
$PY - "$W/z.sol" <<'PYEOF' && pass "every tensor is 1/hmax² I" || fail "zero-Hessian metric is not the hmax metric"
import sys
t = open(sys.argv[1]).read().split(); i = t.index("SolAtVertices"); n = int(t[i + 1])
v = list(map(float, t[i + 4:i + 4 + 3 * n]))
for k in range(n):
    a, b, c = v[3 * k:3 * k + 3]
    assert abs(a - 25) < 1e-12 and b == 0 and abs(c - 25) < 1e-12, (a, b, c)
PYEOF
expect_rc 1 "zero Hessian with --target: written, target unmet" "$ANISO" metric "$W/s.mesh" --function '2*x - y + 1' --target 1000 --hmax 0.2 -o "$W/z2.sol"
grep -q "zero everywhere" "$W/err" && [ -s "$W/z2.sol" ] && pass "reason printed, metric written" || fail "zero Hessian --target: $(cat "$W/err")"
expect_rc 1 "adapt --function with a zero Hessian: the hmax mesh" "$ANISO" adapt "$W/s.mesh" --function '2*x - y + 1' --target 1000 --hmax 0.2 -o "$W/z.mesh" --json
$PY -c "
import json; r = json.load(open('$W/out'))
n = r['after']['elements']
assert 40 <= n <= 120, n          # a unit mesh of size 0.2 on the unit square: (4/sqrt3)/0.04 = 58 triangles
assert r['cycles'][-1]['error_max'] < 1e-12
" && pass "hmax mesh of a linear function" || fail "zero-Hessian mesh: $(head -c 300 "$W/out")"
cmp -s "$W/s.mesh" "$W/s.mesh.orig" && pass "input unchanged" || fail "input modified"
finish
