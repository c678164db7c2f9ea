#!/usr/bin/env bash
# The README's demo caption is the demo's own output: triangles, share of edges in band, worst
# quality of `aniso demo`, as printed.
source "$(dirname "$0")/lib.sh"
expect_rc 0 "aniso demo" "$ANISO" demo -o "$W/demo" || finish
n=$(awk '/^output .*demo.mesh:/ {print $5; exit}' "$W/out")
band=$(awk '/^output .*demo.mesh:/ {f=1} f && /in \[0.71, 1.41\]:/ {print $NF; exit}' "$W/out")
worst=$(awk '/^output .*demo.mesh:/ {f=1} f && /quality +worst/ {print $3; exit}' "$W/out")
echo "demo: $n triangles, $band in band, worst $worst"
caption=$(tr '\n' ' ' <"$SRC/README.md" | grep -o '`make demo`: the unit square adapted[^*]*')
for part in "$n triangles" "$band of the edges" "worst quality $worst"; do
  case "$caption" in *"$part"*) pass "README says '$part'" ;; *) fail "README's demo caption lacks '$part': $caption" ;; esac
done
finish
