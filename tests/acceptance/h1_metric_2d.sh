#!/usr/bin/env bash
# Issue 15 acceptance (part 5): the gradient-error metric `--error-norm h1` against the L2 metric,
# `aniso adapt s20.mesh --function F --target N --error-norm h1|l2` (5 cycles, default options),
# measured in the H1 semi-norm ‖∇(f − Πf)‖ by `aniso error`, on the four functions of the function
# bench: f2 = tanh(60x) − tanh(60(x−y)−30), the circular front tanh(50(r − 0.25)), a wave front
# tanh(40(y − 0.5 − 0.2 sin 2πx)) and the corner singularity r^(2/3) — at N = 4000 and 16000:
#   - the h1 metric's H1 error is at most the L2 metric's, as measured and also normalised to
#     equal counts (e·√n, the asymptotic rate: the two runs' counts differ by a few %);
#   - it falls at least like N^(-1/2) (log-log slope ≤ −0.4 between the two counts), and within
#     [−0.6, −0.4] where the Hessian has full rank (f2's layers are straight: its optimal elements
#     are as long as hmax along them, the error is one-dimensional and falls like N⁻¹; printed).
# bench/h1_2d.sh writes the same table to N = 64000 (bench/RESULTS.md "h1-2d").
source "$(dirname "$0")/lib/common.sh"
"$ANISO" generate square 20 -o "$W/s20.mesh" >/dev/null || { echo "aniso generate failed"; exit 1; }
names=(f2 circle wave corner)
fns=('tanh(60*x)-tanh(60*(x-y)-30)' 'tanh(50*(sqrt((x-0.5)^2+(y-0.5)^2)-0.25))'
     'tanh(40*(y-0.5-0.2*sin(2*pi*x)))' '(x^2+y^2)^(1/3)')
# run NAME FUNCTION N NORM: adapt, then $W/NAME_N_NORM.json (aniso error)
run() {
  local name=$1 fn=$2 n=$3 norm=$4 tag=$1_$3_$4
  "$ANISO" adapt "$W/s20.mesh" --function "$fn" --target "$n" --error-norm "$norm" -o "$W/$tag.mesh" -v -1 2>"$W/$tag.err"
  local rc=$?
  [ $rc -le 1 ] || { fail "$tag: exit $rc: $(cat "$W/$tag.err")"; return; }
  "$ANISO" error "$W/$tag.mesh" --function "$fn" --json -v -1 >"$W/$tag.json" || fail "$tag: aniso error"
}
for i in "${!names[@]}"; do
  for n in 4000 16000; do
    for norm in l2 h1; do run "${names[i]}" "${fns[i]}" $n $norm; done
  done
done
$PY - "$W" "${names[@]}" <<'EOF' || fails=$((fails + 1))
import json, math, sys
w, names = sys.argv[1], sys.argv[2:]
bad = 0
def load(tag):
    r = json.load(open(f"{w}/{tag}.json"))
    return r["elements"], r["h1_semi"]
for name in names:
    for n in (4000, 16000):
        (nl, el), (nh, eh) = load(f"{name}_{n}_l2"), load(f"{name}_{n}_h1")
        ok = eh <= el and eh * math.sqrt(nh) <= el * math.sqrt(nl)
        print(f"{'ok' if ok else 'FAIL'}: {name} N={n}: H1 error h1 metric {eh:.4g} ({nh} triangles) <= L2 metric {el:.4g} ({nl})")
        bad += not ok
    (n0, e0), (n1, e1) = load(f"{name}_4000_h1"), load(f"{name}_16000_h1")
    slope = math.log(e1 / e0) / math.log(n1 / n0)
    lo = -math.inf if name == "f2" else -0.6
    ok = lo <= slope <= -0.4
    print(f"{'ok' if ok else 'FAIL'}: {name}: H1 slope of the h1 metric {slope:.3f} in [{lo}, -0.4]")
    bad += not ok
sys.exit(1 if bad else 0)
EOF
finish
