#!/usr/bin/env bash
# The Google Benchmark kernels (bench/*_bench.cpp): runs each executable once and writes the
# "kernels" section of bench/RESULTS.md (median of 3 repetitions, CPU time per iteration).
# Usage: bench/kernels.sh [BUILD_DIR]   (default build; a Release build)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
BUILD=${1:-$root/build}
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
for exe in "$BUILD"/bin/*_bench; do
  name=$(basename "$exe")
  echo "running $name" >&2
  "$exe" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_out="$W/$name.json" --benchmark_out_format=json >/dev/null
done
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD/CMakeCache.txt")
/usr/bin/python3 - "$W" "$build_type" >"$W/table.md" <<'PY'
import glob, json, os, sys
files = sorted(glob.glob(os.path.join(sys.argv[1], "*.json")))
ctx = json.load(open(files[0]))["context"]
# The "library build" Google Benchmark reports is that of Debian's libbenchmark, not Aniso's.
print(f"Written by `bench/kernels.sh` on {ctx['date'][:10]}, {ctx['num_cpus']} cores, "
      f"{sys.argv[2] or 'unknown'} build of Aniso; median of 3 repetitions. Compare rows of one "
      "run only (the machine is noisy).")
print()
print("| executable | kernel | CPU time | items/s |")
print("|---|---|---|---|")
for f in files:
    exe = os.path.basename(f)[:-5]
    for b in json.load(open(f))["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        ips = b.get("items_per_second")
        print(f"| {exe} | {b['run_name']} | {b['cpu_time']:.4g} {b['time_unit']} | "
              f"{'%.3g' % ips if ips else ''} |")
PY
/usr/bin/python3 "$here/update_section.py" kernels "$W/table.md"
