#!/usr/bin/env bash
# Interrupting a run (SIGINT, SIGTERM) while it writes leaves no temporary file and no partial
# output; output paths are checked before any work and errors name the file the user gave.
source "$(dirname "$0")/lib.sh"
"$ANISO" generate cube 70 -o "$W/big.meshb" >/dev/null || { echo "generate failed"; exit 1; }
for sig in INT TERM; do
  rm -f "$W"/out* "$W"/.out*
  "$ANISO" convert "$W/big.meshb" "$W/out.vtu" &
  p=$!
  # wait for the temporary to appear (or the run to end), then interrupt
  for _ in $(seq 4000); do ls -a "$W" | grep -q '^\.out\.tmp-' && break; kill -0 $p 2>/dev/null || break; sleep 0.002; done
  seen=$(ls -a "$W" | grep -c '^\.out\.tmp-')
  kill -$sig $p 2>/dev/null
  wait $p
  rc=$?
  left=$(ls -a "$W" | grep -c 'tmp-')
  if [ "$seen" -gt 0 ]; then
    [ "$left" -eq 0 ] && [ ! -e "$W/out.vtu" ] && [ $rc -ne 0 ] && pass "SIG$sig while writing: exit $rc, temporary removed, no output" \
      || fail "SIG$sig while writing: exit $rc, $left temporaries left, output $(ls "$W"/out.vtu 2>/dev/null)"
  else
    [ "$left" -eq 0 ] && pass "SIG$sig: the write was over before the signal (no temporaries either)" || fail "temporaries left"
  fi
done
# paths checked before the work, errors naming the user's file, nothing written
"$ANISO" generate square 8 -o "$W/sq.mesh" >/dev/null
expect_rc 2 "-o into a missing directory" "$ANISO" adapt "$W/sq.mesh" -hmax 0.1 -o "$W/nodir/x.mesh" && grep -q "$W/nodir/x.mesh: the directory" "$W/err" && pass "names the output" || fail "$(cat "$W/err")"
expect_rc 2 "-o without an extension" "$ANISO" adapt "$W/sq.mesh" -hmax 0.1 -o "$W/result" && grep -q "no file extension" "$W/err" && pass "says why" || fail "$(cat "$W/err")"
expect_rc 2 "--vtu with another extension" "$ANISO" adapt "$W/sq.mesh" -hmax 0.1 -o "$W/x.mesh" --vtu "$W/x.txt"
[ ! -e "$W/x.mesh" ] && pass "nothing written" || fail "x.mesh written"
expect_rc 2 "metric -o x.mesh" "$ANISO" metric "$W/sq.mesh" --sizes 0.1 0.1 -o "$W/m.mesh"
grep -q "tmp-" "$W/err" && fail "an error names a temporary: $(cat "$W/err")" || pass "no error names a temporary"
ls -a "$W" | grep -q 'tmp-' && fail "temporaries left in $W" || pass "no temporaries left"
finish
