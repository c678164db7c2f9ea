# Shared by the bench/ scripts: the benchmark cases' start meshes, re-sampling and checking, with
# the protocol's own tools (../shared/tools: gen.py, meshcheck.py) when they are beside the clone,
# and with Aniso alone otherwise (tests/support/cases.sh writes the same meshes and metrics;
# `aniso stats` measures, which agrees with meshcheck.py: tests/cli/adapt_cli.sh). Sourced after
# $root and $ANISO are set; CHECKER names what measured, for the tables.
PY=/usr/bin/python3
TOOLS=$(cd "$root/../shared/tools" 2>/dev/null && pwd || true)
source "$root/tests/support/cases.sh"
if [ -n "$TOOLS" ]; then
  CHECKER="../shared/tools/meshcheck.py"
  bench_gen() { $PY "$TOOLS/gen.py" "$1" "$2" "$3" >/dev/null; }
  bench_resample() { $PY "$TOOLS/gen.py" --resample "$1" "$2" "$3" >/dev/null; }
  bench_check() { $PY "$TOOLS/meshcheck.py" "$1" "$2" --json; }
else
  CHECKER="aniso stats (../shared/tools not found)"
  echo "bench: ../shared/tools not found: cases from tests/support/cases.sh, figures by aniso stats" >&2
  bench_gen() { case_start "$1" "$2" "$3"; }
  bench_resample() { case_resample "$1" "$2" "$3"; }
  # bench_check CASE MESH: the checker's JSON keys from aniso stats against the case's metric
  bench_check() {
    local sol; sol=$(mktemp --suffix=.sol)
    case_resample "$1" "$2" "$sol" || return 1
    "$ANISO" stats "$2" --metric "$sol" --json -v -1 | $PY -c "
import json, sys
d = json.load(sys.stdin)
print(json.dumps({'elements': d['elements'], 'elements_over_target': d['elements_over_expected'],
                  'len_in_range': d['length']['in_band'], 'q_min': d['quality']['min'], 'q_mean': d['quality']['mean']}))"
    rm -f "$sol"
  }
fi
# bench_protocol CASE N CYCLES CMD [args...]: the reference protocol (start; CYCLES x (adapt with
# the sampled metric; re-sample)); the last mesh's check JSON on stdout, "cycle i: S s" on stderr
bench_protocol() {
  local case_=$1 n=$2 cycles=$3; shift 3
  local cmd=$1; shift
  local w; w=$(mktemp -d)
  bench_gen "$case_" "$n" "$w/cur" || { rm -rf "$w"; return 1; }
  for i in $(seq 1 "$cycles"); do
    local start; start=$(date +%s.%N)
    "$cmd" adapt "$w/cur.mesh" --metric "$w/cur.sol" -o "$w/next.mesh" "$@" >"$w/log" 2>&1
    local rc=$?
    [ $rc -le 1 ] && [ -s "$w/next.mesh" ] || { echo "cycle $i: adapt failed (rc $rc): $(tail -1 "$w/log")" >&2; rm -rf "$w"; return 1; }
    echo "cycle $i: $(echo "$(date +%s.%N) - $start" | bc) s" >&2
    mv "$w/next.mesh" "$w/cur.mesh"
    bench_resample "$case_" "$w/cur.mesh" "$w/cur.sol" || { rm -rf "$w"; return 1; }
  done
  bench_check "$case_" "$w/cur.mesh"
  rm -rf "$w"
}
