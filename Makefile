# Aniso: `make` builds Release (CLI at build/bin/aniso); `make test` runs every ctest case;
# `make demo` adapts a built-in example; `make deps` installs missing Debian packages.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all build deps test test-fast demo bench clean

all: build

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

deps:
	@./scripts/install-deps.sh

# The whole suite, slow acceptance cases included; non-zero exit on any failure.
test: deps build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# Everything but the cases labelled slow.
test-fast: deps build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) -LE slow

demo: deps build
	$(BUILD)/bin/aniso demo -o demo-out

bench: deps build
	BUILD=$(abspath $(BUILD)) ./bench/run.sh

clean:
	rm -rf $(BUILD)
