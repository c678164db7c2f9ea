#!/usr/bin/env bash
# Robustness figures (issue 15), writing the "robustness" section of bench/RESULTS.md:
#  - every libFuzzer harness of tests/fuzz for SECONDS each (default 600), two at a time, from the
#    seeds of tests/fuzz/corpus: executions, CPU seconds, new inputs, findings (crash, leak,
#    timeout, out-of-memory: an artifact written); needs `make fuzz` first;
#  - the randomized stress driver (tests/stress) with 1000 cases.
# Usage: bench/robustness.sh [SECONDS] [PARALLEL]   (PARALLEL harnesses at a time: 1 or 2, default 2;
#        1 gives each harness a whole core, so its CPU time is its wall time)
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
SECONDS_EACH=${1:-600}
PARALLEL=${2:-2}
FUZZ=$root/build-fuzz/bin
[ -x "$FUZZ/fuzz_gmsh" ] || { echo "bench/robustness.sh: run make fuzz first" >&2; exit 2; }
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
one() {  # one HARNESS CORPUS
  mkdir -p "$W/$1" "$W/art_$1"
  /usr/bin/time -f "%U %S" -o "$W/$1.cpu" "$FUZZ/$1" "$W/$1" "$root/tests/fuzz/corpus/$2" -max_total_time="$SECONDS_EACH" \
    -rss_limit_mb=4096 -timeout=25 -artifact_prefix="$W/art_$1/" -print_final_stats=1 >"$W/$1.log" 2>&1
}
pairs=("fuzz_medit_ascii mesh" "fuzz_gmsh msh" "fuzz_medit_binary meshb" "fuzz_problem problem"
       "fuzz_sol sol" "fuzz_solb solb" "fuzz_stl stl" "fuzz_expression expression")
if [ "$PARALLEL" = 1 ]; then
  for p in "${pairs[@]}"; do one $p; done
else
  for ((i = 0; i < ${#pairs[@]}; i += 2)); do
    one ${pairs[i]} & one ${pairs[i + 1]} & wait
  done
fi
out=$W/section.md
{
  echo "## Robustness (issue 15): fuzzing and randomized stress"
  echo
  echo "\`bench/robustness.sh $SECONDS_EACH $PARALLEL\` on $(date +%F), 2 cores (AMD EPYC), $PARALLEL harness(es) at a time: libFuzzer (clang 14, ASan +"
  echo "UBSan, RelWithDebInfo) on each reader for ${SECONDS_EACH} s of wall time from tests/fuzz/corpus."
  echo
  echo "| harness | executions | CPU s | new inputs | findings |"
  echo "|---|---|---|---|---|"
  for p in "${pairs[@]}"; do
    h=${p%% *}
    ex=$(grep -o "number_of_executed_units: *[0-9]*" "$W/$h.log" | grep -o "[0-9]*$")
    nu=$(grep -o "new_units_added: *[0-9]*" "$W/$h.log" | grep -o "[0-9]*$")
    cpu=$(awk '{printf "%.0f", $1 + $2}' "$W/$h.cpu")
    found=$(ls "$W/art_$h" | wc -l)
    echo "| $h | ${ex:-?} | $cpu | ${nu:-?} | $found |"
  done
  echo
  echo "Stress (\`ANISO_STRESS_CASES=1000 build/bin/test_stress\`): $(ANISO_STRESS_CASES=1000 "$root/build/bin/test_stress" 2>&1 | grep '^\[ stress' | sed 's/^\[ stress   \] //')."
} >"$out"
cat "$out"
/usr/bin/python3 "$here/update_section.py" robustness "$out"
