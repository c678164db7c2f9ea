#!/usr/bin/env bash
# `mpirun -np K aniso adapt` (issue 17) on the UGAWG cube cases, K = 1, 2, 4 (--oversubscribe on
# this 2-core machine): every mesh valid (aniso stats: no inverted element, the cube's volume
# kept), its edges in band within 0.5 points of the serial run's (in the case's analytic metric
# re-sampled at its vertices), K = 1 the serial run bit for bit, K = 2 the same mesh as
# `--parts 2` in one process; more ranks than cells (empty parts) ends; bad input ends every rank
# with exit 2 and the message; a distributed run refuses what it does not distribute.
source "$(dirname "$0")/lib.sh"

command -v mpirun >/dev/null || { echo "skipped: no mpirun (OpenMPI: make deps)"; exit 0; }
# (the sanitizer build has no MPI: -DANISO_MPI=OFF, see CMakeLists.txt)
"$ANISO" --version | grep -q MPI || { echo "skipped: aniso built without MPI (-DANISO_MPI=OFF)"; exit 0; }
# OpenMPI refuses to start as root unless told (CI containers run as root)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
MPIRUN=(mpirun --oversubscribe)

# in_band CASE MESH: the share of edges in band in the case's analytic metric
in_band() {
  case_resample "$1" "$2" "$W/band.sol" || return 1
  "$ANISO" stats "$2" --metric "$W/band.sol" --json | $PY -c "import json, sys; print(json.load(sys.stdin)['length']['in_band'])"
}
valid() {  # valid MESH: no inverted element, the unit cube's volume
  "$ANISO" stats "$1" --json | $PY -c "import json, sys; r = json.load(sys.stdin); sys.exit(0 if r['quality']['inverted'] == 0 and abs(r['measure'] - 1) < 1e-12 else 1)"
}

for c in linear-3d-ugawg polar1-3d; do
  case_start "$c" 10 "$W/$c" || { fail "$c: start"; continue; }
  "$ANISO" adapt "$W/$c.mesh" --metric "$W/$c.sol" -o "$W/$c.serial.mesh" --hgrad -1 -v 0 || fail "$c: serial run"
  serial=$(in_band "$c" "$W/$c.serial.mesh")
  for k in 1 2 4; do
    out="$W/$c.np$k.mesh"
    expect_rc 0 "$c: mpirun -np $k" "${MPIRUN[@]}" -np $k "$ANISO" adapt "$W/$c.mesh" --metric "$W/$c.sol" -o "$out" --hgrad -1 -v 0 || continue
    valid "$out" && pass "$c np $k: valid, volume kept" || fail "$c np $k: inverted elements or the volume changed"
    band=$(in_band "$c" "$out")
    echo "$c np $k: in band $band (serial $serial)"
    $PY -c "import sys; sys.exit(0 if $band >= $serial - 0.005 else 1)" && pass "$c np $k: in band within 0.5 points of serial" \
      || fail "$c np $k: in band $band against serial $serial"
  done
  cmp -s "$W/$c.np1.mesh" "$W/$c.serial.mesh" && pass "$c: np 1 is the serial run bit for bit" || fail "$c: np 1 differs from the serial run"
  "$ANISO" adapt "$W/$c.mesh" --metric "$W/$c.sol" -o "$W/$c.parts2.mesh" --hgrad -1 -v 0 --parts 2 || fail "$c: --parts 2"
  cmp -s "$W/$c.np2.mesh" "$W/$c.parts2.mesh" && pass "$c: np 2 is --parts 2 in one process" || fail "$c: np 2 differs from --parts 2"
done

# per-rank files: each rank's part of the result, valid meshes that together are the output
expect_rc 0 "np 2 --rank-files" "${MPIRUN[@]}" -np 2 "$ANISO" adapt "$W/linear-3d-ugawg.mesh" --metric "$W/linear-3d-ugawg.sol" \
  -o "$W/ranks.mesh" --hgrad -1 -v 0 --rank-files
cells() { "$ANISO" stats "$1" --json | $PY -c "import json, sys; print(json.load(sys.stdin)['elements'])"; }
for r in 0 1; do
  [ -s "$W/ranks.$r.mesh" ] && "$ANISO" stats "$W/ranks.$r.mesh" >/dev/null && pass "rank $r wrote its part" || fail "rank $r: no valid ranks.$r.mesh"
done
total=$(cells "$W/ranks.mesh"); n0=$(cells "$W/ranks.0.mesh"); n1=$(cells "$W/ranks.1.mesh")
[ $((n0 + n1)) -eq "$total" ] && [ "$n0" -gt 0 ] && [ "$n1" -gt 0 ] && pass "the rank files hold the output's $total elements between them ($n0 + $n1)" \
  || fail "rank files: $n0 + $n1 elements against the output's $total"

# a mesh expected to make fewer than 10^4 elements a part (--part-cells) is the serial run on
# rank 0, the other ranks idle and end
"$ANISO" generate cube 3 -o "$W/small.mesh" >/dev/null
expect_rc 0 "np 2 on a small mesh" timeout 120 "${MPIRUN[@]}" -np 2 "$ANISO" adapt "$W/small.mesh" --hmax 0.3 -o "$W/small.np2.mesh" -v 0
"$ANISO" adapt "$W/small.mesh" --hmax 0.3 -o "$W/small.serial.mesh" -v 0 || fail "small: serial run"
cmp -s "$W/small.np2.mesh" "$W/small.serial.mesh" && pass "np 2 on a small mesh is the serial run" || fail "np 2 on a small mesh differs from the serial run"

# more ranks than cells: the empty parts end too (no rank waits)
"$ANISO" generate cube 1 -o "$W/one.mesh" >/dev/null
# (six cells cut eight ways are all cut: the run ends with its targets unmet, exit 1, its mesh valid)
timeout 120 "${MPIRUN[@]}" -np 8 "$ANISO" adapt "$W/one.mesh" --hmax 2 -o "$W/one.o.mesh" -v 0 --coarse 1 --part-cells 0 >"$W/out" 2>"$W/err"
rc=$?
[ $rc -le 1 ] && pass "np 8 on 6 tetrahedra ends (exit $rc)" || fail "np 8 on 6 tetrahedra: exit $rc: $(head -c 300 "$W/err")"
valid "$W/one.o.mesh" && pass "np 8: valid" || fail "np 8: invalid mesh"

# bad input: every rank ends, exit 2, the message printed, nothing written
expect_rc 2 "np 2, missing input" timeout 120 "${MPIRUN[@]}" -np 2 "$ANISO" adapt "$W/missing.mesh" --hmax 0.1 -o "$W/bad.mesh" -v 0
grep -q "missing.mesh" "$W/err" && pass "its message names the file" || fail "no message: $(head -c 300 "$W/err")"
[ ! -e "$W/bad.mesh" ] && pass "nothing written" || fail "bad.mesh written"
expect_rc 2 "np 2, a metric asking for too much" timeout 120 "${MPIRUN[@]}" -np 2 "$ANISO" adapt "$W/one.mesh" --hmax 1e-4 -o "$W/bad.mesh" -v 0
expect_rc 2 "np 2 --function refused" timeout 120 "${MPIRUN[@]}" -np 2 "$ANISO" adapt "$W/one.mesh" --function "x*y" --target 100 -o "$W/bad.mesh" -v 0
expect_rc 2 "np 2 with --parts 3 refused" timeout 120 "${MPIRUN[@]}" -np 2 "$ANISO" adapt "$W/one.mesh" --hmax 0.5 --parts 3 -o "$W/bad.mesh" -v 0
finish
