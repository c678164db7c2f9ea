#!/usr/bin/env bash
# Installs the Debian packages Aniso needs that are missing; does nothing when all are present.
# Every dependency of the build, the tests and the demo is listed here and only here.
#   build:    cmake, g++ (build-essential), Eigen (sparse solves, small dense algebra),
#             CLI11 (command line), nlohmann-json (problem files, reports), zlib (deflate and
#             CRC-32 of the PNG pictures; stored deflate blocks made them 19-31x larger).
#             Expressions are compiled by src/expr (exact derivatives), so muparser is not needed.
#   tests:    GoogleTest/GoogleMock; bc (the scripts' informational timings); python3-numpy for
#             the benchmark protocol's own checker ../shared/tools/meshcheck.py, which the CLI
#             and acceptance scripts use for cross-checks when ../shared is beside the clone;
#             python3-meshio (an independent reader of the .msh and .vtu files Aniso writes);
#             python3-scipy for ../shared/tools/surfcheck.py (its k-d tree), the same way
#   python:   pybind11-dev and python3-dev (the `aniso` module, python/), python3-numpy (its
#             arrays), python3-pytest (its tests, run by `make test`), python3-setuptools
#             (`pip install .` builds through CMake with it, no download; pyproject.toml)
#   scale:    libmetis-dev (the partitions of distributed adaptation), libopenmpi-dev and
#             openmpi-bin (`mpirun -np K aniso adapt`; tests/cli/mpi_cli.sh runs K = 1, 2, 4)
#   bench:    Google Benchmark (kernels); freefem++ (BAMG side by side) is installed by bench/ itself
#   fuzz:     (`install-deps.sh fuzz`, by `make fuzz` only) clang and libclang-rt-14-dev (libFuzzer
#             and the sanitizer runtimes for clang): libFuzzer is clang's, GCC has none
set -eu
pkgs="cmake g++ make libgtest-dev libgmock-dev libbenchmark-dev libeigen3-dev libcli11-dev \
nlohmann-json3-dev zlib1g-dev python3-numpy python3-meshio python3-scipy bc \
pybind11-dev python3-dev python3-pytest python3-setuptools python3-pip python3-venv \
libmetis-dev libopenmpi-dev openmpi-bin"
[ "${1:-}" = fuzz ] && pkgs="$pkgs clang libclang-rt-14-dev"
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "installing:$missing"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get install -y --no-install-recommends $missing >/dev/null || {
  $sudo apt-get update >/dev/null && $sudo apt-get install -y --no-install-recommends $missing >/dev/null
}
