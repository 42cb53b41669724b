# Lucent: thin wrapper over CMake. `make demo` and `make test` work on a fresh Debian 12 machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build python demo test bench compare install package sanitize fuzz clean
PREFIX ?= /usr/local

all: build

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The Python module alone, into $(BUILD)/python (docs/python.md).
python: configure
	cmake --build $(BUILD) -j $(JOBS) --target lucent_python

# Only the program: the tests and benchmarks are built by `make test` and `make bench`.
demo: configure
	cmake --build $(BUILD) -j $(JOBS) --target lucent
	$(BUILD)/lucent render scenes/whitted.yaml -o whitted.png
	@echo
	@echo "The image is $(CURDIR)/whitted.png. Look at it with any image viewer:"
	@echo "  xdg-open whitted.png    (a desktop), or copy it off a remote machine: scp HOST:$(CURDIR)/whitted.png ."
	@echo "Every ray of one pixel: $(BUILD)/lucent explain scenes/whitted.yaml --pixel 640 360"
	@echo "The tutorial, one step at a time: docs/tutorial.md"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	./bench/run.sh $(BUILD)

# This checkout against another revision, runs alternated, images compared: make compare BASE=main
BASE ?= main
compare: build
	python3 bench/compare.py $(BASE) --build $(BUILD)

# bin/lucent, share/lucent/scenes, share/doc/lucent, the man page and bash completion under
# PREFIX (DESTDIR=/tmp/root puts them under /tmp/root$(PREFIX)).
install: configure
	cmake --build $(BUILD) -j $(JOBS) --target lucent
	cmake --install $(BUILD) --prefix $(PREFIX)

# A .deb of the same files under /usr, whose Depends are the libraries lucent links.
package: configure
	cmake --build $(BUILD) -j $(JOBS) --target lucent
	cd $(BUILD) && cpack -G DEB
	./tests/install_test.sh $(BUILD) $$(ls -t $(BUILD)/lucent_*.deb | head -1)

# The test suite once more under AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: deps
	cmake -S . -B $(BUILD)-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLUCENT_SANITIZE=ON -DLUCENT_NATIVE=OFF
	cmake --build $(BUILD)-asan -j $(JOBS)
	cd $(BUILD)-asan && ctest --output-on-failure -j $(JOBS)

# The readers' libFuzzer targets, built by clang with AddressSanitizer and UBSan (fuzz/README.md).
fuzz:
	./scripts/install-deps.sh --fuzz
	CC=clang CXX=clang++ cmake -S . -B $(BUILD)-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
		-DLUCENT_FUZZ=ON -DLUCENT_BUILD_TESTS=OFF -DLUCENT_WITH_EMBREE=OFF -DLUCENT_NATIVE=OFF
	cmake --build $(BUILD)-fuzz -j $(JOBS) --target nff_fuzz yaml_fuzz obj_fuzz ply_fuzz exr_fuzz

clean:
	rm -rf $(BUILD) $(BUILD)-asan $(BUILD)-fuzz
