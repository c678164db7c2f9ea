# The shared preamble of tests/acceptance/*.sh (a subfolder, so that ctest's glob of the
# acceptance scripts does not take it for one): sourced with $1 = aniso, $2 = the source dir.
set -u
ANISO=$1
SRC=${2:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)}
# The benchmark protocol's own tools (gen.py, meshcheck.py), when ../shared is beside the clone:
# the scripts run without them, and use them for cross-checks when they are there.
TOOLS=$(cd "$SRC/../shared/tools" 2>/dev/null && pwd)
PY=/usr/bin/python3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
fails=0
ok() { echo "ok: $*"; }
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# check_json NAME JSON PYTHON-CONDITION...: each condition on r = the parsed JSON
check_json() {
  local name=$1 json=$2; shift 2
  for cond in "$@"; do
    if $PY -c "import json,sys; r=json.loads(sys.argv[1]); sys.exit(0 if ($cond) else 1)" "$json"; then
      ok "$name: $cond"
    else
      fail "$name: $cond"
    fi
  done
}
# have_tools WHAT: true when ../shared/tools is there; otherwise prints that WHAT is skipped.
have_tools() {
  [ -n "$TOOLS" ] && return 0
  echo "skipped: ../shared/tools not found ($1)"
  return 1
}
finish() { [ $fails -eq 0 ] && echo "all passed" || { echo "$fails failure(s)"; exit 1; }; }

source "$SRC/tests/support/cases.sh"

# run_protocol CASE N CYCLES TAG [adapt args...]: the reference protocol of
# ../shared/tools/protocol.sh with Aniso alone: the N x N (x N) grid of the case with its metric,
# then CYCLES x (aniso adapt; the case's metric re-sampled at the new vertices by aniso metric).
# Leaves $W/TAG.mesh and $W/TAG.sol (the analytic metric at its vertices); prints each cycle's
# time (informational: bench/ measures speed).
run_protocol() {
  local case_=$1 n=$2 cycles=$3 tag=$4; shift 4
  case_start "$case_" "$n" "$W/$tag" || { echo "$tag: start mesh or metric failed"; return 1; }
  local i t0 rc
  for i in $(seq 1 "$cycles"); do
    t0=$(date +%s.%N)
    "$ANISO" adapt "$W/$tag.mesh" --metric "$W/$tag.sol" -o "$W/$tag.next.mesh" -v 0 "$@" >"$W/$tag.log" 2>&1
    rc=$?
    [ $rc -le 1 ] && [ -s "$W/$tag.next.mesh" ] || { echo "$tag cycle $i: adapt failed (rc $rc): $(tail -2 "$W/$tag.log")"; return 1; }
    echo "  $tag cycle $i: $(echo "$(date +%s.%N) - $t0" | bc) s"
    mv "$W/$tag.next.mesh" "$W/$tag.mesh"
    case_resample "$case_" "$W/$tag.mesh" "$W/$tag.sol" || { echo "$tag cycle $i: re-sampling failed"; return 1; }
  done
}

# stats_brief JSON: the figures of an aniso stats JSON that the assertions read, on one line.
stats_brief() {
  $PY -c "import json, sys; r = json.loads(sys.argv[1]); l, q = r['length'], r['quality']
print('%d elements (%.3f x the target %.1f), %.2f%% in band, q_min %.4f, q_mean %.4f, %d inverted, measure %.15g'
      % (r['elements'], r['elements_over_expected'], r['expected_elements'], 100 * l['in_band'], q['min'], q['mean'],
         q['inverted'], r['measure']))" "$1"
}

# stats_json TAG: `aniso stats --json` of $W/TAG.mesh in $W/TAG.sol. aniso stats validates the
# mesh first (check_mesh: exact orientation predicates, at most two cells per facet) and exits 2
# on an inverted, degenerate or non-manifold element, so a JSON at all means a valid mesh.
stats_json() {
  "$ANISO" stats "$W/$1.mesh" --metric "$W/$1.sol" --json 2>"$W/$1.stats.err" || {
    echo "{\"refused\": \"$(head -c 300 "$W/$1.stats.err" | tr '"' "'")\"}"
    return 1
  }
}
