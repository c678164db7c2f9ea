# The shared preamble of tests/acceptance/*.sh (a subfolder, so that ctest's glob of the
# acceptance scripts does not take it for one): sourced with $1 = aniso, $2 = the source dir.
set -u
ANISO=$1
SRC=${2:-}
TOOLS=""
[ -n "$SRC" ] && TOOLS=$(cd "$SRC/../shared/tools" 2>/dev/null && pwd)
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
finish() { [ $fails -eq 0 ] && echo "all passed" || { echo "$fails failure(s)"; exit 1; }; }
