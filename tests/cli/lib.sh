# Shared helpers of the CLI tests: sourced by each tests/cli/*.sh with $1 = aniso, $2 = source dir.
set -u
ANISO=$1
SRC=$2
# The benchmark protocol's own tools (gen.py, meshcheck.py, cases.py), when ../shared is beside
# the clone: the scripts run without them, and use them for cross-checks when they are there.
TOOLS=$(cd "$SRC/../shared/tools" 2>/dev/null && pwd)
PY=/usr/bin/python3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
FAILS=0
fail() { echo "FAIL: $*"; FAILS=$((FAILS + 1)); }
pass() { echo "ok: $*"; }
# expect_rc CODE DESCRIPTION CMD...: runs CMD, checks its exit code, keeps stderr in $W/err
expect_rc() {
  local want=$1 what=$2; shift 2
  "$@" >"$W/out" 2>"$W/err"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then fail "$what: exit $rc, expected $want; stderr: $(head -c 400 "$W/err")"; return 1; fi
  pass "$what"
}
# have_tools WHAT: true when ../shared/tools is there; otherwise prints that WHAT is skipped.
have_tools() {
  [ -n "$TOOLS" ] && return 0
  echo "skipped: ../shared/tools not found ($1)"
  return 1
}
finish() { [ "$FAILS" -eq 0 ] && { echo "all passed"; exit 0; }; echo "$FAILS failure(s)"; exit 1; }
# case_start, case_resample, case_metric_args: the benchmark cases with Aniso alone
source "$SRC/tests/support/cases.sh"
