# The two set-up commands of the README. Each installs what is missing
# (deploy/install-deps.sh, apt-get only) and builds first.
#   make demo   the main job: the paper's experiment in lost-sim, Table I on stdout
#   make test   every test, under the default preset and under asan
JOBS ?= 2
DEMO_OUT ?= lost-out

.PHONY: deps build build-asan demo test test-quick bench package clean

deps:
	@bash deploy/install-deps.sh

build: deps
	cmake --preset default
	cmake --build --preset default -j $(JOBS)

build-asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)

demo: build
	./build/bin/lost-sim --scenario deploy/scenarios/office.yaml --robots 4 --duration 3h --seed 1 --out $(DEMO_OUT)

test: build build-asan
	ctest --preset default
	ctest --preset asan

test-quick: build
	ctest --preset default -L unit

bench: build
	./build/bin/bench_trail

package: build
	cd build && cpack -G DEB

clean:
	rm -rf build build-asan
