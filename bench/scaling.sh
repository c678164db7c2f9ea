#!/usr/bin/env bash
# Cost per element from 10^4 to 10^7 elements (issue 17): one `aniso adapt` per row, in the plane
# and in space, serial, `--threads 2` and `mpirun -np 2` (np 1 is the serial run bit for bit:
# tests/cli/mpi_cli.sh; --threads 2 the same mesh as -np 2),
# input read and output written (.meshb), gradation off. The field is the linear layer of
# bench/memory.sh (sizes 0.1 along it, 0.001 + 2(0.1 − 0.001)|t − 0.5| across), every size divided
# by a factor that sets the count, from a grid that grows with it (50x50 and 20^3 at 10^6).
# Measured: wall seconds and peak resident memory (/usr/bin/time; under mpirun the largest
# process), elements per second and bytes per element, and the edges in band in the analytic
# field re-sampled at the output's vertices (aniso stats).
# Writes a markdown table on stdout and, with PLOT=file.png, a plot (python3-matplotlib, installed
# here when missing). COUNTS="4 5 6 7" chooses the decades (10^k elements).
# Usage: bench/scaling.sh [build/bin/aniso]
set -eu
ANISO=${1:-build/bin/aniso}
COUNTS=${COUNTS:-4 5 6 7}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
if [ -n "${PLOT:-}" ] && ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  echo "installing python3-matplotlib (for the plot)" >&2
  apt-get install -y python3-matplotlib >/dev/null
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
: >"$W/rows"
# the size factors (every metric entry times f²): 2D 840 gave 1.0M triangles, 3D 2.8 gave 1.3M tetrahedra
factor() {  # DIM DECADE
  if [ "$1" = 2 ]; then echo "scale=6; sqrt(840 * 10^($2 - 6))" | bc -l; else echo "scale=6; 2.8 * e(l(10^($2 - 6) / 1.3) / 3)" | bc -l; fi
}
tensor() {  # DIM FACTOR
  local k2; k2=$(echo "$2 * $2" | bc -l)
  if [ "$1" = 2 ]; then
    echo "1/0.1^2*$k2" 0 "1/(0.001+2*(0.1-0.001)*abs(y-0.5))^2*$k2"
  else
    echo "1/0.1^2*$k2" 0 "1/0.1^2*$k2" 0 0 "1/(0.001+2*(0.1-0.001)*abs(z-0.5))^2*$k2"
  fi
}
row() {  # DIM DECADE LABEL CMD...
  local dim=$1 decade=$2 label=$3; shift 3
  # the start grows with the count (50x50 and 20^3 at 10^6), so that every row does the same
  # work per element: a fixed start would make the small rows mostly a coarsening of it
  local n in=$W/start.meshb
  if [ "$dim" = 2 ]; then
    n=$(echo "scale=3; x = 50 * e(l(10) * ($decade - 6) / 2) + 0.5; scale=0; x / 1" | bc -l)
    "$ANISO" generate square "$n" -o "$in" >/dev/null
  else
    n=$(echo "scale=3; x = 20 * e(l(10) * ($decade - 6) / 3) + 0.5; scale=0; x / 1" | bc -l)
    "$ANISO" generate cube "$n" -o "$in" >/dev/null
  fi
  local f; f=$(factor "$dim" "$decade")
  read -r -a t <<<"$(tensor "$dim" "$f")"
  "$ANISO" metric "$in" --tensor "${t[@]}" -o "$W/in.solb" -v -1
  /usr/bin/time -f "%M %e" -o "$W/time" "$@" "$ANISO" adapt "$in" --metric "$W/in.solb" -o "$W/out.meshb" --hgrad -1 -v -1 ${ROW_ARGS:-} || true
  "$ANISO" metric "$W/out.meshb" --tensor "${t[@]}" -o "$W/band.solb" -v -1
  "$ANISO" stats "$W/out.meshb" --metric "$W/band.solb" --json >"$W/s.json"
  /usr/bin/python3 - "$W/s.json" "$W/time" "$dim" "$label" >>"$W/rows" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
kb, wall = open(sys.argv[2]).read().split()[-2:]
print(sys.argv[3], sys.argv[4], r["elements"], r["length"]["in_band"], kb, wall)
PY
  tail -1 "$W/rows" >&2
}
for dim in 2 3; do
  for d in $COUNTS; do
    row "$dim" "$d" serial
    ROW_ARGS="--threads 2" row "$dim" "$d" "--threads 2"
    row "$dim" "$d" "mpirun -np 2" mpirun -np 2
  done
done
/usr/bin/python3 - "$W/rows" "${PLOT:-}" <<'PY'
import sys
rows = [l.split(maxsplit=2) for l in open(sys.argv[1])]
data = []
for dim, rest in ((r[0], r[1] + " " + r[2]) for r in rows):
    *label, n, band, kb, wall = rest.split()
    data.append((int(dim), " ".join(label), int(n), float(band), int(kb), float(wall)))
print("| dim | run | elements | in band | wall s | elements/s | peak MB | bytes/element |")
print("|---|---|---|---|---|---|---|---|")
for dim, label, n, band, kb, wall in data:
    print("| %dD | %s | %d | %.2f%% | %.1f | %.0f | %.0f | %.0f |" % (dim, label, n, 100 * band, wall, n / wall, kb / 1024, kb * 1024 / n))
if sys.argv[2]:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for dim, marker in ((2, "o"), (3, "s")):
        for label, style in (("serial", "-"), ("--threads 2", ":"), ("mpirun -np 2", "--")):
            pts = sorted((n, n / wall, kb * 1024 / n) for d, l, n, band, kb, wall in data if d == dim and l == label)
            if not pts:
                continue
            name = "%dD %s" % (dim, label)
            ax[0].plot([p[0] for p in pts], [p[1] for p in pts], style, marker=marker, label=name)
            ax[1].plot([p[0] for p in pts], [p[2] for p in pts], style, marker=marker, label=name)
    for a, title in ((ax[0], "elements per second (wall)"), (ax[1], "peak bytes per element")):
        a.set_xscale("log")
        a.set_yscale("log")
        a.set_xlabel("output elements")
        a.set_title(title)
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
PY
