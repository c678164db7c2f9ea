# Aniso: `make` builds Release (CLI at build/bin/aniso); `make test` runs every ctest case;
# `make demo` adapts a built-in example; `make deps` installs missing Debian packages.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all build deps python test test-fast sanitize test-index64 fuzz demo bench clean

all: build

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

deps:
	@./scripts/install-deps.sh

# The Python module (also built by `make`): import it with PYTHONPATH=build/python
python: deps build
	@echo "the module: PYTHONPATH=$(abspath $(BUILD))/python python3 -c 'import aniso'"

# The whole suite, slow acceptance cases included; non-zero exit on any failure.
test: deps build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# Everything but the cases labelled slow.
test-fast: deps build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) -LE slow

# The suite but its slow cases, built with AddressSanitizer + UndefinedBehaviorSanitizer in its own
# folder (CI runs it after `make test`).
sanitize: deps
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANISO_SANITIZE=ON -DANISO_BENCH=OFF -DANISO_PYTHON=OFF -DANISO_MPI=OFF
	cmake --build build-sanitize -j$(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j$(JOBS) -LE slow

# The suite but its slow cases with 64-bit indices (-DANISO_INDEX64=ON, meshes over 2^31 - 1
# entities), in its own folder (CI runs it after `make sanitize`).
test-index64: deps
	cmake -S . -B build-index64 -DCMAKE_BUILD_TYPE=Release -DANISO_INDEX64=ON -DANISO_BENCH=OFF
	cmake --build build-index64 -j$(JOBS)
	cd build-index64 && ctest --output-on-failure -j$(JOBS) -LE slow

# The libFuzzer harnesses of the readers (clang), in build-fuzz/bin; run one with its seeds:
#   build-fuzz/bin/fuzz_gmsh -max_total_time=600 tests/fuzz/corpus/msh
fuzz:
	@./scripts/install-deps.sh fuzz
	CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANISO_FUZZ=ON -DANISO_TESTS=OFF -DANISO_PYTHON=OFF \
	  -DANISO_BENCH=OFF -DANISO_WERROR=OFF
	cmake --build build-fuzz -j$(JOBS)

demo: deps build
	$(BUILD)/bin/aniso demo -o demo-out

bench: deps build
	BUILD=$(abspath $(BUILD)) ./bench/run.sh

clean:
	rm -rf $(BUILD)
