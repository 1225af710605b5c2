# The two set-up commands of the README. Each installs what is missing
# (deploy/install-deps.sh, apt-get only) and builds first.
#   make demo   the main job: the paper's experiment in lost-sim, Table I on stdout
#   make test   every test, under the default preset and under asan, and every fuzz target (FUZZ_SECONDS each)
JOBS ?= 2
DEMO_OUT ?= lost-out

.PHONY: deps build build-asan build-fuzz demo test test-quick fuzz bench package clean
FUZZ_SECONDS ?= 20

deps:
	@bash deploy/install-deps.sh

build: deps
	cmake --preset default
	cmake --build --preset default -j $(JOBS)

build-asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)

# The libFuzzer targets (clang, ASan, UBSan), test/fuzz/.
build-fuzz: deps
	cmake --preset fuzz
	cmake --build --preset fuzz -j $(JOBS)

demo: build
	./build/bin/lost-sim --scenario deploy/scenarios/office.yaml --robots 4 --duration 3h --seed 1 --out $(DEMO_OUT)

test: build build-asan build-fuzz
	ctest --preset default
	ctest --preset asan
	bash test/fuzz/run.sh $(FUZZ_SECONDS)

# Every fuzz target: its corpus and regressions replayed, then FUZZ_SECONDS of fuzzing each.
fuzz: build-fuzz
	bash test/fuzz/run.sh $(FUZZ_SECONDS)

test-quick: build
	ctest --preset default -L unit

bench: build
	./build/bin/bench_trail

package: build
	cd build && cpack -G DEB

clean:
	rm -rf build build-asan build-fuzz
